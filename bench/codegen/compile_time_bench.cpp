// Source to first call for flat generated models of 1,000 to 100,000 scalar
// equations, uniform (Flat) and all different (Distinct), with the time of each stage as a counter (seconds). Arguments:
// equations, threads, optimisation level (-1: chosen by size, 0, 1, 2: O0, O1, O2),
// Jacobians (1: compiled too, as for implicit algorithms; 0: left out).
// cpu_s is the process CPU time of all threads; the plan/emit/native
// counters split codegen_s, and ir_instructions counts the emitted IR.

#include <benchmark/benchmark.h>

#include "bench/codegen/bench_models.h"

namespace cdpm::bench {
namespace {

void Compile(benchmark::State& state, const std::string& source) {
  const auto threads = static_cast<unsigned>(state.range(1));
  const auto level = static_cast<int>(state.range(2));
  const bool jacobians = state.range(3) != 0;
  StageSeconds seconds;
  for (auto _ : state) {
    runtime::CompiledModel model = CompileSource(source, &seconds, threads, level, jacobians);
    benchmark::DoNotOptimize(model.ode_rhs);
    state.SetIterationTime(seconds.total());
  }
  state.counters["front_end_s"] = seconds.front_end;
  state.counters["analysis_s"] = seconds.analysis;
  state.counters["codegen_s"] = seconds.codegen;
  state.counters["first_call_s"] = seconds.first_call;
  state.counters["cpu_s"] = seconds.cpu;
  state.counters["plan_s"] = seconds.compile.plan_seconds;
  state.counters["emit_s"] = seconds.compile.emit_seconds;
  state.counters["native_s"] = seconds.compile.native_seconds;
  state.counters["chunks"] = static_cast<double>(seconds.compile.chunks);
  state.counters["modules"] = static_cast<double>(seconds.compile.modules);
  state.counters["nodes"] = static_cast<double>(seconds.compile.expression_nodes);
  state.counters["ir_instructions"] = static_cast<double>(seconds.compile.ir_instructions);
  state.counters["level"] = static_cast<double>(seconds.compile.level);
}

// Uniform equations, folded into loops.
void BM_CompileFlat(benchmark::State& state) { Compile(state, FlatSource(static_cast<int>(state.range(0)))); }
// No two equations alike: every one is compiled on its own.
void BM_CompileDistinct(benchmark::State& state) { Compile(state, DistinctFlatSource(static_cast<int>(state.range(0)))); }

BENCHMARK(BM_CompileFlat)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}, {-1, 0, 1, 2}, {0, 1}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileDistinct)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}, {-1, 0, 1, 2}, {0, 1}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdpm::bench

BENCHMARK_MAIN();
