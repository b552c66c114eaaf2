// Two instances of one compiled model, with different parameters, advanced
// at once on two threads, end bit for bit where the same instances end when
// advanced one after the other: generated code keeps nothing between calls
// but the instance's own work memory (docs/abi.md). scripts/tsan.sh runs this
// under ThreadSanitizer, which must report nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <latch>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "compiler/analysis/analyse.h"
#include "runtime/integrators/integration_base.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

// c = b (s - c^2) with s = 1 + x^2, x' = 0.1 c - x: a loop nonlinear in its
// member with two roots, c^2 + c/b - s = 0. SolverType ODE solves it by Newton
// from the instance's start guess, which picks the root: from zero the first
// step goes to b s, so b = 1 tracks the positive root and b = -1 the negative
// one, and an instance that started from the other's guess would switch
// branches.
ModelBuilder TwoRootLoop() {
  ModelBuilder builder("TwoRootLoop");
  ExprId b = builder.Parameter("b", builder.Number(1));
  ExprId x = builder.State("x", 0.5);
  ExprId c = builder.Output("c");
  ExprId s = builder.Op(Op::Add, builder.Number(1), builder.Op(Op::Mul, x, x));
  builder.Define(c, builder.Op(Op::Mul, b, builder.Op(Op::Sub, s, builder.Op(Op::Mul, c, c))));
  builder.SetDdt(x, builder.Op(Op::Sub, builder.Op(Op::Mul, builder.Number(0.1), c), x));
  return builder;
}

// v[i] = k sin(x[i-1]) for 17,000 vars, x[0]' = -k x[0] and
// x[i]' = v[n-i] - x[i]: each var has a scratch slot, more than a stack buffer
// may hold, so ode_rhs keeps its scratch in the instance's work memory. All
// vars are computed in one pass before the next reads them, so an instance
// whose scratch another overwrote in between would read the other's vars.
constexpr int kChainLength = 17000;
ModelBuilder LongChain() {
  ModelBuilder builder("LongChain");
  ExprId k = builder.Parameter("k", builder.Number(0.5));
  std::vector<ExprId> x, v(kChainLength);
  for (int i = 0; i < kChainLength; ++i) x.push_back(builder.State("x" + std::to_string(i), 1.0));
  for (int i = 1; i < kChainLength; ++i) {
    v[i] = builder.Var("v" + std::to_string(i));
    builder.Define(v[i], builder.Op(Op::Mul, k, builder.Op(Op::Sin, x[i - 1])));
  }
  builder.SetDdt(x[0], builder.Op(Op::Neg, builder.Op(Op::Mul, k, x[0])));
  for (int i = 1; i < kChainLength; ++i) builder.SetDdt(x[i], builder.Op(Op::Sub, v[kChainLength - i], x[i]));
  return builder;
}

analysis::AnalysedModel AnalyseForOde(const ModelBuilder& builder) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  auto analysed = analysis::Analyse(builder.model(), ir::SolverType::Ode, diagnostics);
  if (!analysed) ADD_FAILURE() << "the model does not analyse";
  return analysed ? *analysed : analysis::AnalysedModel{};
}

struct Run {
  const char* algorithm;
  double stop_time;
  double parameters[2];  // p[0] of instance A and of instance B
};

// One instance, its parameter preset before `initialize` (so that derived
// slots follow it), advanced in sync steps of 0.01 as the SimulatorManager
// advances a component; `start` holds it back until the other thread is
// ready too. Returns its unknowns at the end.
std::vector<double> Advance(const runtime::CompiledModel& compiled, const Run& run, double parameter,
                            std::latch* start = nullptr) {
  runtime::ModelInstance instance(compiled);
  std::vector<unsigned char> preset(compiled.parameter_count + compiled.unknown_count + compiled.input_count, 0);
  instance.p[0] = parameter;
  preset[0] = 1;
  std::unique_ptr<runtime::IntegrationBase> integrator = runtime::AlgorithmRegistry::Instance().Create(run.algorithm);
  if (start != nullptr) start->arrive_and_wait();
  EXPECT_EQ(instance.Initialize(preset.data()), runtime::kModelOk);
  runtime::StepLimits limits;
  limits.time_step = limits.manager_max_step = 0.01;
  runtime::Status status = integrator->Initialize(instance, 0, runtime::Properties{}, limits);
  double reached = 0;
  for (int step = 1; status.ok() && reached < run.stop_time; ++step) {
    runtime::AdvanceReport report;
    status = integrator->Advance(std::min(run.stop_time, step * limits.time_step), false, report);
    reached = report.time_reached;
  }
  EXPECT_TRUE(status.ok()) << run.algorithm << ": " << status.failure().reason;
  EXPECT_EQ(reached, run.stop_time);
  return instance.y;
}

// Advances both instances, first one after the other, then at once on two
// threads, and compares.
void ExpectThreadsChangeNothing(const runtime::CompiledModel& compiled, const Run& run) {
  std::vector<double> alone[2], together[2];
  for (int k = 0; k < 2; ++k) alone[k] = Advance(compiled, run, run.parameters[k]);
  std::latch start(2);
  std::thread other([&] { together[1] = Advance(compiled, run, run.parameters[1], &start); });
  together[0] = Advance(compiled, run, run.parameters[0], &start);
  other.join();
  for (int k = 0; k < 2; ++k)
    EXPECT_EQ(together[k], alone[k]) << run.algorithm << ": instance " << k << " differs when another runs beside it";
  EXPECT_NE(alone[0], alone[1]) << "the two parameters should give different results";
}

TEST(TwoInstances, NewtonLoopAdvancedOnTwoThreadsAgreesBitForBit) {
  runtime::CompiledModel compiled = CompileOrFail(AnalyseForOde(TwoRootLoop()));
  ASSERT_EQ(compiled.work_size, 1u + runtime::kLoopReportHeader + 2)
      << "one Newton start guess for the loop's one member, and the report of its failure (header, value, residual)";
  // CvodeBDF calls the generated Jacobian too, which runs the Newton solve again.
  ExpectThreadsChangeNothing(compiled, {"CvodeBDF", 500.0, {1.0, -1.0}});
  ExpectThreadsChangeNothing(compiled, {"RungeKutta4", 500.0, {1.0, -1.0}});
}

TEST(TwoInstances, ModelWithLargeBuffersAdvancedOnTwoThreadsAgreesBitForBit) {
  jit::CompileOptions options;
  options.jacobians = false;  // an explicit algorithm needs none
  // In the order written (the analysis would compute each var just before its use).
  runtime::CompiledModel compiled = CompileOrFail(LongChain().OdeInOrder(), options);
  ASSERT_GE(compiled.work_size, static_cast<std::size_t>(kChainLength - 1)) << "the vars' scratch is in work memory";
  ExpectThreadsChangeNothing(compiled, {"RungeKutta4", 0.5, {0.5, 0.9}});
}

}  // namespace
}  // namespace cdpm::testing
