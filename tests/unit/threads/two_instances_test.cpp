// Two instances of one compiled model, with different parameters, advanced
// at once on two threads, end bit for bit where the same instances end when
// advanced one after the other: generated code keeps nothing between calls
// but the instance's own work memory (docs/abi.md). scripts/tsan.sh runs this
// under ThreadSanitizer, which must report nothing.

#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "compiler/analysis/analyse.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"
#include "tests/unit/integrators/integrator_harness.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

// c = a cos(c) + x0 + 0.1 d, d = sin(d) / 3 + x1 c: nonlinear in both
// members, so SolverType ODE solves the loop by Newton from the instance's
// start guesses. `a` only ever multiplies a member, so no derived parameter
// slot holds it and the harness may set it after `initialize`.
ModelBuilder NewtonLoop() {
  ModelBuilder builder("NewtonLoop");
  ExprId a = builder.Parameter("a", builder.Number(0.5));
  ExprId x0 = builder.State("x0", 0.2), x1 = builder.State("x1", -0.1);
  ExprId c = builder.Output("c"), d = builder.Output("d");
  builder.Define(c, builder.Op(Op::Add, builder.Op(Op::Add, builder.Op(Op::Mul, a, builder.Op(Op::Cos, c)), x0),
                               builder.Op(Op::Mul, builder.Number(0.1), d)));
  builder.Define(d, builder.Op(Op::Add, builder.Op(Op::Div, builder.Op(Op::Sin, d), builder.Number(3)),
                               builder.Op(Op::Mul, x1, c)));
  builder.SetDdt(x0, builder.Op(Op::Sub, c, x0));
  builder.SetDdt(x1, builder.Op(Op::Sub, builder.Op(Op::Mul, d, x0), c));
  return builder;
}

// x[0]' = -k x[0], v[i] = k sin(x[i-1]), x[i]' = v[i] - x[i]: 17,000 vars,
// each in a scratch slot, more than a stack buffer may hold, so ode_rhs keeps
// its scratch in the instance's work memory.
constexpr int kChainLength = 17000;
ModelBuilder LongChain() {
  ModelBuilder builder("LongChain");
  ExprId k = builder.Parameter("k", builder.Number(0.5));
  ExprId previous = builder.State("x0", 1.0);
  builder.SetDdt(previous, builder.Op(Op::Neg, builder.Op(Op::Mul, k, previous)));
  for (int i = 1; i < kChainLength; ++i) {
    ExprId v = builder.Var("v" + std::to_string(i));
    builder.Define(v, builder.Op(Op::Mul, k, builder.Op(Op::Sin, previous)));
    ExprId x = builder.State("x" + std::to_string(i), 1.0);
    builder.SetDdt(x, builder.Op(Op::Sub, v, x));
    previous = x;
  }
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
  double parameters[2];  // of instance A and instance B
};

// Advances both instances, first one after the other, then at once on two
// threads, and compares.
void ExpectThreadsChangeNothing(const runtime::CompiledModel& compiled, const Run& run) {
  test::RunSettings settings[2];
  for (int k = 0; k < 2; ++k) {
    settings[k].stop_time = run.stop_time;
    settings[k].time_step = 0.01;
    settings[k].parameters = {run.parameters[k]};
  }
  test::RunResult alone[2], together[2];
  for (int k = 0; k < 2; ++k) alone[k] = test::RunAlgorithm(run.algorithm, compiled, settings[k]);
  std::thread other([&] { together[1] = test::RunAlgorithm(run.algorithm, compiled, settings[1]); });
  together[0] = test::RunAlgorithm(run.algorithm, compiled, settings[0]);
  other.join();
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(alone[k].status.ok()) << alone[k].status.failure().reason;
    ASSERT_TRUE(together[k].status.ok()) << together[k].status.failure().reason;
    EXPECT_EQ(together[k].time, run.stop_time);
    EXPECT_EQ(together[k].y, alone[k].y) << "instance " << k << " differs when another runs beside it";
  }
  EXPECT_NE(alone[0].y, alone[1].y) << "the two parameters should give different results";
}

TEST(TwoInstances, NewtonLoopAdvancedOnTwoThreadsAgreesBitForBit) {
  runtime::CompiledModel compiled = CompileOrFail(AnalyseForOde(NewtonLoop()));
  ASSERT_EQ(compiled.parameter_storage, compiled.parameter_count);
  ASSERT_EQ(compiled.work_size, 2u) << "one Newton start guess per loop member";
  // CvodeBDF calls the generated Jacobian too, which re-runs the Newton solve.
  ExpectThreadsChangeNothing(compiled, {"CvodeBDF", 20.0, {0.5, 0.8}});
  ExpectThreadsChangeNothing(compiled, {"RungeKutta4", 20.0, {0.5, 0.8}});
}

TEST(TwoInstances, ModelWithLargeBuffersAdvancedOnTwoThreadsAgreesBitForBit) {
  jit::CompileOptions options;
  options.jacobians = false;  // an explicit algorithm needs none
  runtime::CompiledModel compiled = CompileOrFail(AnalyseForOde(LongChain()), options);
  ASSERT_EQ(compiled.parameter_storage, compiled.parameter_count);
  ASSERT_GE(compiled.work_size, static_cast<std::size_t>(kChainLength - 1)) << "the vars' scratch is in work memory";
  ExpectThreadsChangeNothing(compiled, {"RungeKutta4", 1.0, {0.5, 0.9}});
}

}  // namespace
}  // namespace cdpm::testing
