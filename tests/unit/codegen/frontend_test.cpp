// Source through the whole front end (sema, analysis) to generated code,
// checked against the reference evaluator on the resolved model: arrays,
// loops, reductions, functions, ?: and built-ins as the language writes them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "compiler/analysis/analyse.h"
#include "compiler/sema/load_program.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/reference_evaluator.h"

namespace cdpm::testing {
namespace {

constexpr const char* kSource = R"(
function sat(x, lo, hi) = min(max(x, lo), hi);
function smoothstep(x) = x <= 0 ? 0 : (x >= 1 ? 1 : 3*x^2 - 2*x^3);

model Mixed {
  const N = 6;
  parameter k = 0.8, w = 2*pi*k;
  input drive = 0.25;
  state T[N] = 1, theta = 0.3;
  output total, peak, shaped, angle;
  var flux[N - 1];
  equations {
    for i in 0..N-1 {
      flux[i] = k*(T[i] - T[i+1]);
    }
    T[0].ddt = -flux[0] + drive;
    for i in 1..N-1 {
      T[i].ddt = flux[i-1] - flux[i] + 0.01*sin(w*time);
    }
    T[N-1].ddt = flux[N-2] - sat(T[N-1], -0.5, 0.5);
    theta.ddt = atan2(T[0], T[1]) + hypot(theta, k) - fmod(theta, 0.7) + sign(T[2]) * cbrt(T[3]);
    total = sum(i in 0..N, T[i]);
    peak = max(T[0], T[1], T[2], abs(T[3])) * prod(i in 0..3, 1 + 0.1*T[i]);
    shaped = smoothstep(theta) + (T[0] > T[1] && !(theta < 0) ? exp(-T[0]^2) : log10(1 + T[1]^2));
    angle = floor(theta*10) / 10 + ceil(T[4]) + tanh(T[5]) + sqrt(abs(theta)) + log2(2 + theta) + cosh(0.1*theta);
  }
}
)";

struct Loaded {
  SourceManager sources;
  std::unique_ptr<DiagnosticEngine> diagnostics = std::make_unique<DiagnosticEngine>(sources);
  std::optional<ir::Program> program;
};

std::unique_ptr<Loaded> Load(const std::string& text) {
  auto loaded = std::make_unique<Loaded>();
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("cdpm_codegen_" + std::to_string(getpid()) + ".cdpm");
  std::ofstream(path) << text;
  loaded->program = sema::LoadProgram(path.string(), loaded->sources, *loaded->diagnostics);
  std::filesystem::remove(path);
  return loaded;
}

TEST(FrontEnd, GeneratedCodeMatchesTheReferenceOnTheResolvedModel) {
  std::unique_ptr<Loaded> loaded = Load(kSource);
  ASSERT_TRUE(loaded->program) << "the source does not load";
  const ir::ResolvedModel& model = loaded->program->models.at(0);
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, ir::SolverType::Auto, *loaded->diagnostics);
  ASSERT_TRUE(analysed);
  runtime::CompiledModel compiled = CompileOrFail(*analysed);
  ASSERT_NE(compiled.ode_rhs, nullptr);
  ASSERT_EQ(compiled.unknown_count, 7u);
  // The four outputs, then event lowering's hidden ones: the relations, min,
  // max, abs and sign of states switch while the model runs.
  ASSERT_EQ(compiled.output_names.size(), compiled.output_count);
  ASSERT_GT(compiled.output_count, 4u);
  EXPECT_EQ(compiled.output_names[3], "angle");
  ASSERT_FALSE(compiled.crossings.empty());

  std::vector<double> p(compiled.parameter_storage), y(7), yp(7), u(compiled.input_count), work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  EXPECT_DOUBLE_EQ(p[1], 2 * M_PI * 0.8);
  EXPECT_EQ(u[0], 0.25);

  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-1.2, 1.2);
  for (int trial = 0; trial < 100; ++trial) {
    for (double& entry : y) entry = value(random);
    double t = std::fabs(value(random)) * 10;
    std::vector<double> ydot(7), out(compiled.output_count);
    // Each memory takes its relation's truth at this point, again until none
    // changes (a relation can read another's memory, as min(max(x, lo), hi)
    // does): then the lowered model is the model as written.
    for (bool changed = true; changed;) {
      ASSERT_EQ(compiled.ode_rhs(t, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
                runtime::kModelOk);
      changed = false;
      for (const runtime::ZeroCrossing& crossing : compiled.crossings) {
        const double g = crossing.time_event() ? crossing.time_sign * (t - out[crossing.function_output])
                                               : out[crossing.function_output];
        const double truth = (crossing.strict ? g > 0 : g >= 0) ? 1 : 0;
        changed = changed || u[crossing.memory_input] != truth;
        u[crossing.memory_input] = truth;
      }
    }
    EvaluationPoint point;
    point.t = t;
    point.states = y;
    point.parameters = {p[0], p[1]};
    point.inputs = {u[0]};
    ReferenceEvaluator reference(model, point);
    for (std::uint32_t i = 0; i < 7; ++i)
      EXPECT_TRUE(WithinOneUlp(ydot[i], reference.Derivative(i))) << compiled.unknown_names[i];
    std::uint32_t output = 0;
    for (std::uint32_t k = 0; k < model.defined.size(); ++k) {
      if (model.defined[k].kind != ir::VarKind::Output) continue;
      EXPECT_TRUE(WithinOneUlp(out[output], reference.Defined(k))) << compiled.output_names[output];
      ++output;
    }
  }
}

// With SolverType Auto a loop becomes residual form, solved by the DAE solver.
TEST(FrontEnd, LoopModelInResidualFormMatchesTheReference) {
  std::unique_ptr<Loaded> loaded = Load(R"(
model Coupled {
  parameter m = 2;
  state x = 1, v = 0, a = 0;
  equations {
    x.ddt = v;
    v.ddt = (-x - 0.5*a.ddt) / m;
    a.ddt = v.ddt + 0.1*x;
  }
}
)");
  ASSERT_TRUE(loaded->program);
  const ir::ResolvedModel& model = loaded->program->models.at(0);
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, ir::SolverType::Auto, *loaded->diagnostics);
  ASSERT_TRUE(analysed);
  ASSERT_EQ(analysed->form, analysis::EvaluationForm::Dae);
  runtime::CompiledModel compiled = CompileOrFail(*analysed);
  ASSERT_TRUE(compiled.dae);
  ASSERT_NE(compiled.dae_jacobian, nullptr);
  std::size_t n = compiled.unknown_count;
  std::vector<double> p(compiled.parameter_storage), y(n), yp(n), u, work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& entry : y) entry = value(random);
    for (double& entry : yp) entry = value(random);
    std::vector<double> res(n);
    ASSERT_EQ(compiled.dae_residual(0.0, y.data(), yp.data(), p.data(), u.data(), res.data(), nullptr, work.data()),
              runtime::kModelOk);
    EvaluationPoint point;
    point.states = y;
    point.derivatives = yp;
    point.parameters = {p[0]};
    ReferenceEvaluator reference(analysed->model, point);
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(WithinOneUlp(res[i], reference.Evaluate(analysed->residuals[i])));

    // By hand: v' = -1.05 x / (m + 0.5), a' = v' + 0.1 x; there every residual vanishes.
    ASSERT_EQ(compiled.unknown_names, (std::vector<std::string>{"x", "v", "a"}));
    double v_dot = -1.05 * y[0] / (p[0] + 0.5);
    std::vector<double> exact{y[1], v_dot, v_dot + 0.1 * y[0]};
    ASSERT_EQ(compiled.dae_residual(0.0, y.data(), exact.data(), p.data(), u.data(), res.data(), nullptr, work.data()),
              runtime::kModelOk);
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(res[i], 0.0, 1e-14) << i;
  }
}

// Uniform `for` equations over arrays, as the language writes them, become
// loops; the folded code must still agree with the reference evaluator.
TEST(FrontEnd, UniformForEquationsBecomeLoopsThatMatchTheReference) {
  std::unique_ptr<Loaded> loaded = Load(R"(
model Rod {
  const N = 60;
  parameter k = 0.4, c = 1.5;
  state T[N] = 1;
  var flux[N - 1], heat[N];
  output mean;
  equations {
    for i in 0..N-1 {
      flux[i] = k*(T[i] - T[i+1]) * (1 + 0.1*tanh(T[i]));
    }
    for i in 0..N {
      heat[i] = c*exp(-T[i]^2) - 0.05*T[i];
    }
    T[0].ddt = -flux[0] + heat[0];
    for i in 1..N-1 {
      T[i].ddt = flux[i-1] - flux[i] + heat[i];
    }
    T[N-1].ddt = flux[N-2] + heat[N-1];
    mean = sum(i in 0..N, T[i]) / N;
  }
}
)");
  ASSERT_TRUE(loaded->program) << "the source does not load";
  const ir::ResolvedModel& model = loaded->program->models.at(0);
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, ir::SolverType::Auto, *loaded->diagnostics);
  ASSERT_TRUE(analysed);
  jit::CompileStatistics folded, unrolled;
  jit::CompileOptions options;
  // The Jacobian stays unrolled: d flux[i] / d T[i+1] shares k*(1 + 0.1*tanh(T[i]))
  // with d flux[i] / d T[i], so each column shares work with the next.
  options.jacobians = false;
  options.statistics = &folded;
  runtime::CompiledModel compiled = CompileOrFail(*analysed, options);
  options.reroll = false;
  options.statistics = &unrolled;
  CompileOrFail(*analysed, options);
  ASSERT_NE(compiled.ode_rhs, nullptr);
  // Unrolled, 60 fluxes, heats and derivatives are 180 computations; folded, three loops.
  EXPECT_LT(folded.ir_instructions * 3, unrolled.ir_instructions);

  const std::size_t n = compiled.unknown_count;
  std::vector<double> p(compiled.parameter_storage), y(n), yp(n), u, work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  std::mt19937 random(17);
  std::uniform_real_distribution<double> value(-1.2, 1.2);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& entry : y) entry = value(random);
    std::vector<double> ydot(n), out(1);
    ASSERT_EQ(compiled.ode_rhs(0.0, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
              runtime::kModelOk);
    EvaluationPoint point;
    point.states = y;
    point.parameters = {p[0], p[1]};
    ReferenceEvaluator reference(model, point);
    for (std::uint32_t i = 0; i < n; ++i) EXPECT_TRUE(WithinOneUlp(ydot[i], reference.Derivative(i))) << i;
    EXPECT_TRUE(WithinOneUlp(out[0], reference.Defined(static_cast<std::uint32_t>(model.defined.size() - 1))));
  }
}

}  // namespace
}  // namespace cdpm::testing
