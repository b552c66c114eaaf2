// The damped Newton of nonlinear loops solved inside EvaluateDiffEquations
// (SolverType ODE): the members' `start` as the first guess, the line search
// that halves overshooting steps, and the report a failure leaves in the work
// memory. Models go through the front end, so `start` comes from the source.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "compiler/analysis/analyse.h"
#include "compiler/sema/load_program.h"
#include "runtime/model/model_instance.h"
#include "tests/unit/codegen/jit_support.h"

namespace cdpm::testing {
namespace {

runtime::CompiledModel CompileOdeForm(const std::string& text) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cdpm_newton_" + std::to_string(getpid()) + ".cdpm");
  std::ofstream(path) << text;
  std::optional<ir::Program> program = sema::LoadProgram(path.string(), sources, diagnostics);
  std::filesystem::remove(path);
  if (!program) {
    ADD_FAILURE() << "the source does not load";
    return {};
  }
  std::optional<analysis::AnalysedModel> analysed =
      analysis::Analyse(program->models.at(0), ir::SolverType::Ode, diagnostics);
  if (!analysed) {
    ADD_FAILURE() << "the model does not analyse";
    return {};
  }
  return CompileOrFail(*analysed);
}

// The first evaluation after initialize, at state `x`; the instance keeps the report.
struct Evaluated {
  int status = -1;
  std::vector<double> out;
};

Evaluated EvaluateOnce(runtime::ModelInstance& instance, double x) {
  Evaluated result;
  if (instance.Initialize(nullptr) != runtime::kModelOk) return result;
  std::vector<double> y{x}, ydot(1);
  result.status = instance.Rhs(0.0, y.data(), ydot.data());
  result.out = instance.out;
  return result;
}

// z = (z^2 + 2)/3 has the roots 1 and 2: Newton finds the one its guess is nearer.
constexpr const char* kTwoRoots = R"(
model TwoRoots {
  parameter guess = 0;
  state x = 0;
  output z(start = guess);
  equations { z = (z^2 + 2)/3 + 0*x; x.ddt = z; }
}
)";

TEST(Newton, StartsFromTheMembersStart) {
  runtime::CompiledModel compiled = CompileOdeForm(kTwoRoots);
  ASSERT_NE(compiled.ode_rhs, nullptr);
  ASSERT_EQ(compiled.newton_loops.size(), 1u);
  for (auto [guess, root] : {std::pair{0.0, 1.0}, std::pair{1.4, 1.0}, std::pair{1.6, 2.0}, std::pair{5.0, 2.0}}) {
    runtime::ModelInstance instance(compiled);
    instance.p[0] = guess;
    const unsigned char preset[3] = {1, 0, 0};  // [parameters | unknowns | inputs]: the guess is given
    ASSERT_EQ(instance.Initialize(preset), runtime::kModelOk);
    std::vector<double> y{0.0}, ydot(1);
    ASSERT_EQ(instance.Rhs(0.0, y.data(), ydot.data()), runtime::kModelOk) << "from " << guess;
    EXPECT_NEAR(instance.out[0], root, 1e-12) << "from " << guess;
  }
}

// The diode loop of examples/circuits/diode_rc.cdpm with the source at V
// volts across an empty capacitor, without a guess.
std::string Diode(double volts) {
  return "model Diode {\n  parameter V = " + std::to_string(volts) +
         ", R = 100, Is = 1e-12, Vt = 0.02585;\n"
         "  state vc = 0;\n  output vd, i;\n"
         "  equations { i = Is*(exp(vd/Vt) - 1); vd = V - vc - R*i; vc.ddt = i/1e-6; }\n}\n";
}

// The root by bisection on the scalar equation g(i) = i - Is (exp((V - R i)/Vt) - 1),
// increasing in i, negative at i = 0 and positive at i = V/R.
double DiodeCurrent(double volts) {
  double low = 0, high = volts / 100;
  for (int k = 0; k < 200; ++k) {
    const double middle = 0.5 * (low + high);
    (middle - 1e-12 * (std::exp((volts - 100 * middle) / 0.02585) - 1) < 0 ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

TEST(Newton, LineSearchFindsTheDiodeRootFromNoGuess) {
  // At 5 V the first full step asks for exp(193) = 1e84, at 40 V for exp(1547),
  // which overflows: plain Newton creeps back by Vt per step and gives up, or
  // stops at the infinity; halving the step finds the root.
  for (double volts : {5.0, 40.0}) {
    runtime::CompiledModel compiled = CompileOdeForm(Diode(volts));
    ASSERT_NE(compiled.ode_rhs, nullptr);
    runtime::ModelInstance instance(compiled);
    Evaluated result = EvaluateOnce(instance, 0.0);
    ASSERT_EQ(result.status, runtime::kModelOk) << volts << " V";
    const double current = DiodeCurrent(volts);
    EXPECT_NEAR(result.out[1], current, 1e-9 * current) << volts << " V";
    EXPECT_NEAR(result.out[0], volts - 100 * current, 1e-9) << volts << " V";
  }
}

TEST(Newton, StalledLineSearchReportsTheLoopAndItsResiduals) {
  // z = z^2 + 1 has no real root; from 0.3 the damped Newton slides to the
  // minimum of |z - z^2 - 1| at z = 1/2, residual -3/4, and no step reduces it.
  runtime::CompiledModel compiled = CompileOdeForm(R"(
model NoRoot {
  state x = 0;
  var z(start = 0.3);
  equations { z = z^2 + 1 + 0*x; x.ddt = z; }
}
)");
  ASSERT_NE(compiled.ode_rhs, nullptr);
  ASSERT_EQ(compiled.newton_loops.size(), 1u);
  EXPECT_EQ(compiled.newton_loops[0].members, std::vector<std::string>{"z"});
  EXPECT_EQ(compiled.newton_loops[0].guesses, std::vector<std::string>{"var z(start = ...)"});
  runtime::ModelInstance instance(compiled);
  Evaluated result = EvaluateOnce(instance, 0.0);
  ASSERT_EQ(result.status, runtime::kModelLoopSolveFailed);
  ASSERT_TRUE(instance.loop_failure().has_value());
  const runtime::LoopFailure& failure = *instance.loop_failure();
  EXPECT_EQ(failure.loop, 0u);
  EXPECT_TRUE(failure.stalled);
  EXPECT_LT(failure.iterations, 50u);
  ASSERT_EQ(failure.values.size(), 1u);
  EXPECT_NEAR(failure.values[0], 0.5, 1e-3);
  EXPECT_NEAR(failure.residuals[0], -0.75, 1e-6);
}

TEST(Newton, ConvergedLoopLeavesNoReport) {
  runtime::CompiledModel compiled = CompileOdeForm(Diode(5.0));
  runtime::ModelInstance instance(compiled);
  ASSERT_EQ(EvaluateOnce(instance, 0.0).status, runtime::kModelOk);
  EXPECT_FALSE(instance.loop_failure().has_value());
}

}  // namespace
}  // namespace cdpm::testing
