// Stiff solvers on a model whose derivatives read a nonlinear algebraic loop
// solved by Newton inside ode_rhs (SolverType ODE): the generated Jacobian,
// by implicit differentiation through the loop, against the runtime's
// finite differences on the same compiled code, in the same run. The
// difference-quotient side is the same model with its Jacobians removed, so
// each of its Jacobians costs n loop solves. Each benchmark reports its
// internal steps and the two sides' final states must agree.
//
// Run: codegen_loop_jacobian_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true. Measured on the 2-core development
// machine (median CPU time, generated over finite differences): Rosenbrock4
// 0.43 (21.8 ms against 50.8 ms; it forms a Jacobian every step), CvodeBDF
// 0.85 (5.5 ms against 6.5 ms; it reuses its Jacobian over many steps).

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "compiler/analysis/analyse.h"
#include "compiler/jit/compile_model.h"
#include "compiler/sema/load_program.h"
#include "tests/unit/integrators/integrator_harness.h"

namespace cdpm::bench {
namespace {

constexpr int kStates = 20;

// x[i]' = -k[i] x[i] + w[i-1]/2 + 1 with k from 1 to 1e4 (stiff), and the
// ring w[i] = tanh(w[i+1])/2 + x[i] (every w reads every other one).
std::string LoopChainSource(int states) {
  std::string text = "model LoopChain {\n  parameter c = 0.5;\n";
  for (int i = 0; i < states; ++i) text += fmt::format("  state x{} = 0;\n  var w{};\n", i, i);
  text += "  equations {\n";
  for (int i = 0; i < states; ++i) {
    double k = std::pow(10.0, 4.0 * i / (states - 1));
    text += fmt::format("    w{} = c*tanh(w{}) + x{};\n", i, (i + 1) % states, i);
    text += fmt::format("    x{}.ddt = -{:.17g}*x{} + c*w{} + 1;\n", i, k, i, (i + states - 1) % states);
  }
  text += "  }\n}\n";
  return text;
}

runtime::CompiledModel CompileForOde(const std::string& source) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / fmt::format("cdpm_loop_bench_{}.cdpm", getpid());
  std::ofstream(path) << source;
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> program = sema::LoadProgram(path.string(), sources, diagnostics);
  std::filesystem::remove(path);
  if (!program || program->models.size() != 1) throw std::runtime_error("the benchmark model does not load");
  std::optional<analysis::AnalysedModel> analysed =
      analysis::Analyse(program->models.front(), ir::SolverType::Ode, diagnostics);
  if (!analysed || analysed->model_class != analysis::ModelClass::OdeWithLoop)
    throw std::runtime_error("the benchmark model is not an ODE with an algebraic loop");
  auto compiled = jit::CompileModel(*analysed);
  if (!compiled) throw std::runtime_error(llvm::toString(compiled.takeError()));
  if (compiled->ode_jacobian == nullptr) throw std::runtime_error("no Jacobian was generated through the loop");
  return std::move(*compiled);
}

const runtime::CompiledModel& Generated() {
  static const runtime::CompiledModel model = CompileForOde(LoopChainSource(kStates));
  return model;
}

// The same code without its Jacobians: the runtime differences ode_rhs.
const runtime::CompiledModel& Differenced() {
  static const runtime::CompiledModel model = [] {
    runtime::CompiledModel copy = Generated();
    copy.ode_jacobian = nullptr;
    copy.ode_sparse_jacobian = nullptr;
    return copy;
  }();
  return model;
}

test::RunSettings Settings() {
  test::RunSettings settings;
  settings.stop_time = 10;
  settings.time_step = 0.1;
  settings.properties.relative_tolerance = 1e-8;
  settings.properties.absolute_tolerance = 1e-10;
  return settings;
}

void Solve(benchmark::State& state, const char* algorithm, const runtime::CompiledModel& (*model_of)()) {
  const runtime::CompiledModel& model = model_of();
  const test::RunSettings settings = Settings();
  const test::RunResult reference = test::RunAlgorithm(algorithm, Generated(), settings);
  std::size_t steps = 0;
  for (auto _ : state) {
    test::RunResult result = test::RunAlgorithm(algorithm, model, settings);
    if (!result.status.ok()) {
      state.SkipWithError(result.status.failure().reason.c_str());
      break;
    }
    for (std::size_t i = 0; i < result.y.size(); ++i)
      if (std::fabs(result.y[i] - reference.y[i]) > 1e-6 * (1 + std::fabs(reference.y[i]))) {
        state.SkipWithError("the finite-difference run ends elsewhere than the generated-Jacobian run");
        break;
      }
    steps = result.internal_steps;
    benchmark::DoNotOptimize(result.y.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}

BENCHMARK_CAPTURE(Solve, Rosenbrock4_FiniteDifferences, "Rosenbrock4", Differenced)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Solve, Rosenbrock4_Generated, "Rosenbrock4", Generated)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Solve, CvodeBDF_FiniteDifferences, "CvodeBDF", Differenced)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Solve, CvodeBDF_Generated, "CvodeBDF", Generated)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdpm::bench

BENCHMARK_MAIN();
