// One EvaluateDiffEquations call: generated code against the same equations
// written by hand (-O2). Compare the pairs' times within one run.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "bench/codegen/bench_models.h"
#include "bench/codegen/handwritten_models.h"

namespace cdpm::bench {
namespace {

constexpr int kChainStates = 1000;

std::vector<double> RandomPoint(std::size_t n) {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> value(0.0, 1e-2);
  std::vector<double> point(n);
  for (double& entry : point) entry = value(random);
  return point;
}

void RunGenerated(benchmark::State& state, const runtime::CompiledModel& model) {
  std::vector<double> p(model.parameter_storage), start(model.unknown_count), yp(model.unknown_count);
  std::vector<double> u(model.input_count), out(model.output_count), ydot(model.unknown_count);
  std::vector<double> work(model.work_size);
  model.initialize(p.data(), start.data(), yp.data(), u.data(), nullptr, work.data());
  std::vector<double> y = RandomPoint(model.unknown_count);
  for (auto _ : state) {
    model.ode_rhs(0.0, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}

const runtime::CompiledModel& Hires() {
  static const runtime::CompiledModel model = CompileSource(HiresSource());
  return model;
}
const runtime::CompiledModel& Pollu() {
  static const runtime::CompiledModel model = CompileSource(PolluSource());
  return model;
}
const runtime::CompiledModel& Chain() {
  static const runtime::CompiledModel model = CompileSource(ChainSource(kChainStates));
  return model;
}

// `rhs(y, ydot)` evaluates a hand-written right-hand side of `n` unknowns.
template <typename Rhs>
void RunHandwritten(benchmark::State& state, std::size_t n, Rhs rhs) {
  std::vector<double> y = RandomPoint(n), ydot(n);
  for (auto _ : state) {
    rhs(y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}

void BM_Hires_Generated(benchmark::State& state) { RunGenerated(state, Hires()); }
void BM_Hires_Handwritten(benchmark::State& state) { RunHandwritten(state, 8, HiresRhs); }
void BM_Pollu_Generated(benchmark::State& state) { RunGenerated(state, Pollu()); }
void BM_Pollu_Handwritten(benchmark::State& state) { RunHandwritten(state, 20, PolluRhs); }
void BM_Chain1000_Generated(benchmark::State& state) { RunGenerated(state, Chain()); }
void BM_Chain1000_Handwritten(benchmark::State& state) {
  RunHandwritten(state, kChainStates,
                 [](const double* x, double* ydot) { ChainRhs(kChainStates, 1.0, 0.1, x, ydot); });
}

// Each optimisation level's cost per call (arguments: model 0 = the distinct
// flat model of the compile-time benchmark, sin-heavy, every equation its own
// code; 1 = the chain, arithmetic only, folded into a loop; size; level 0, 1
// or 2), for choosing the level by model size.
void BM_AtLevel_Generated(benchmark::State& state) {
  static std::map<std::vector<std::int64_t>, runtime::CompiledModel> models;
  std::vector<std::int64_t> key{state.range(0), state.range(1), state.range(2)};
  auto found = models.find(key);
  if (found == models.end()) {
    const int size = static_cast<int>(key[1]);
    const std::string source = key[0] == 0 ? DistinctFlatSource(size) : ChainSource(size);
    found = models.emplace(key, CompileSource(source, nullptr, 2, static_cast<int>(key[2]), false)).first;
  }
  RunGenerated(state, found->second);
}

BENCHMARK(BM_AtLevel_Generated)->ArgsProduct({{0, 1}, {1000, 10000}, {0, 1, 2}});
BENCHMARK(BM_Hires_Generated);
BENCHMARK(BM_Hires_Handwritten);
BENCHMARK(BM_Pollu_Generated);
BENCHMARK(BM_Pollu_Handwritten);
BENCHMARK(BM_Chain1000_Generated);
BENCHMARK(BM_Chain1000_Handwritten);

}  // namespace
}  // namespace cdpm::bench

BENCHMARK_MAIN();
