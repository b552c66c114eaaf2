// Algebraic loops solved inside EvaluateDiffEquations (SolverType ODE): the
// analysis's plans, the plan code generation derives itself, and failures.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "compiler/analysis/analyse.h"
#include "compiler/analysis/loop_plan.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

// x.ddt = -a; a = 1 + 0.5 b + x; b = 2 + 0.25 a: by hand, a = (2 + x) / 0.875, b = 2 + a / 4.
ModelBuilder LinearLoop() {
  ModelBuilder builder("LinearLoop");
  ExprId x = builder.State("x", 0.5);
  ExprId a = builder.Output("a"), b = builder.Output("b");
  builder.SetDdt(x, builder.Op(Op::Neg, a));
  builder.Define(a, builder.Op(Op::Add, builder.Op(Op::Add, builder.Number(1), builder.Op(Op::Mul, builder.Number(0.5), b)), x));
  builder.Define(b, builder.Op(Op::Add, builder.Number(2), builder.Op(Op::Mul, builder.Number(0.25), a)));
  return builder;
}

// c = cos(c) + x; at x = 0 the fixed point is the Dottie number 0.739085133215160641655...
ModelBuilder CosineLoop() {
  ModelBuilder builder("CosineLoop");
  ExprId x = builder.State("x", 0.0);
  ExprId c = builder.Output("c");
  builder.SetDdt(x, c);
  builder.Define(c, builder.Op(Op::Add, builder.Op(Op::Cos, c), x));
  return builder;
}

// Members listed in `members` (block positions) form one loop block, planned
// as the analysis plans loops; the others stay single.
analysis::AnalysedModel WithLoop(const ModelBuilder& builder, std::vector<std::size_t> members, bool linear) {
  analysis::AnalysedModel single = builder.OdeInOrder();
  analysis::AnalysedModel analysed = single;
  analysed.model_class = analysis::ModelClass::OdeWithLoop;
  analysed.solver_type = ir::SolverType::Ode;
  analysed.blocks.clear();
  analysis::EvaluationBlock loop;
  loop.is_loop = true;
  loop.linear = linear;
  for (std::size_t k : members) {
    loop.members.push_back(single.blocks[k].members[0]);
    loop.rhs.push_back(single.blocks[k].rhs[0]);
  }
  symbolic::Engine engine(analysed.model.graph);
  analysis::PlanLoop(engine, loop);
  analysed.blocks.push_back(loop);
  for (std::size_t k = 0; k < single.blocks.size(); ++k)
    if (std::find(members.begin(), members.end(), k) == members.end()) analysed.blocks.push_back(single.blocks[k]);
  return analysed;
}

struct Evaluation {
  int status = -1;
  std::vector<double> ydot, out;
};

Evaluation Evaluate(const runtime::CompiledModel& compiled, std::vector<double> y) {
  std::vector<double> p(compiled.parameter_storage), start(compiled.unknown_count), yp(compiled.unknown_count);
  std::vector<double> u(compiled.input_count), work(compiled.work_size);
  Evaluation result;
  if (compiled.initialize(p.data(), start.data(), yp.data(), u.data(), nullptr, work.data()) != runtime::kModelOk)
    return result;
  result.ydot.resize(compiled.unknown_count);
  result.out.resize(compiled.output_count);
  result.status =
      compiled.ode_rhs(0.0, y.data(), p.data(), u.data(), result.ydot.data(), result.out.data(), work.data());
  return result;
}

std::optional<analysis::AnalysedModel> AnalyseForOde(const ModelBuilder& builder) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  return analysis::Analyse(builder.model(), ir::SolverType::Ode, diagnostics);
}

TEST(Loops, HandBuiltLinearLoopIsSolvedExactly) {
  runtime::CompiledModel compiled = CompileOrFail(WithLoop(LinearLoop(), {1, 2}, true));
  for (double x : {0.5, -3.0, 10.0}) {
    Evaluation result = Evaluate(compiled, {x});
    ASSERT_EQ(result.status, runtime::kModelOk);
    double a = (2 + x) / 0.875;
    EXPECT_NEAR(result.out[0], a, 1e-14 * std::fabs(a));
    EXPECT_NEAR(result.out[1], 2 + a / 4, 1e-14 * std::fabs(2 + a / 4));
    EXPECT_NEAR(result.ydot[0], -a, 1e-14 * std::fabs(a));
  }
  // x' = -(2 + x) / 0.875 by hand, through the loop's sensitivity.
  ASSERT_NE(compiled.ode_jacobian, nullptr);
  std::vector<double> y{0.5}, yp(1), p(compiled.parameter_storage), u(compiled.input_count), jacobian(1);
  std::vector<double> work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  ASSERT_EQ(compiled.ode_jacobian(0.0, y.data(), p.data(), u.data(), jacobian.data(), work.data()), runtime::kModelOk);
  EXPECT_NEAR(jacobian[0], -1 / 0.875, 1e-15);
}

TEST(Loops, LinearLoopFollowsTheAnalysisPlan) {
  std::optional<analysis::AnalysedModel> analysed = AnalyseForOde(LinearLoop());
  ASSERT_TRUE(analysed);
  ASSERT_EQ(analysed->form, analysis::EvaluationForm::Ode);
  runtime::CompiledModel compiled = CompileOrFail(*analysed);
  Evaluation result = Evaluate(compiled, {1.5});
  ASSERT_EQ(result.status, runtime::kModelOk);
  EXPECT_NEAR(result.out[0], 3.5 / 0.875, 1e-14);
  EXPECT_NEAR(result.out[1], 2 + 3.5 / 0.875 / 4, 1e-14);
}

TEST(Loops, NonlinearLoopIsSolvedByNewton) {
  runtime::CompiledModel derived = CompileOrFail(WithLoop(CosineLoop(), {1}, false));
  std::optional<analysis::AnalysedModel> analysed = AnalyseForOde(CosineLoop());
  ASSERT_TRUE(analysed);
  runtime::CompiledModel planned = CompileOrFail(*analysed);
  for (const runtime::CompiledModel* compiled : {&derived, &planned}) {
    Evaluation at_zero = Evaluate(*compiled, {0.0});
    ASSERT_EQ(at_zero.status, runtime::kModelOk);
    EXPECT_NEAR(at_zero.out[0], 0.7390851332151607, 1e-13);
    // Elsewhere the answer satisfies c = cos(c) + x.
    Evaluation elsewhere = Evaluate(*compiled, {2.0});
    ASSERT_EQ(elsewhere.status, runtime::kModelOk);
    EXPECT_NEAR(elsewhere.out[0], std::cos(elsewhere.out[0]) + 2.0, 1e-13);
  }
}

TEST(Loops, SingularLinearLoopIsReported) {
  // a = b + x, b = a - 1: (I - A) is singular.
  ModelBuilder builder("SingularLoop");
  ExprId x = builder.State("x", 0.0);
  ExprId a = builder.Output("a"), b = builder.Output("b");
  builder.SetDdt(x, a);
  builder.Define(a, builder.Op(Op::Add, b, x));
  builder.Define(b, builder.Op(Op::Sub, a, builder.Number(1)));
  EXPECT_EQ(Evaluate(CompileOrFail(WithLoop(builder, {1, 2}, true)), {0.0}).status, runtime::kModelSingularLoop);
  std::optional<analysis::AnalysedModel> analysed = AnalyseForOde(builder);
  ASSERT_TRUE(analysed);
  EXPECT_EQ(Evaluate(CompileOrFail(*analysed), {0.0}).status, runtime::kModelSingularLoop);
}

TEST(Loops, NewtonWithoutARootFails) {
  // c = c^2 + 1 has no real solution.
  ModelBuilder builder("NoRoot");
  ExprId x = builder.State("x", 0.0);
  ExprId c = builder.Output("c");
  builder.SetDdt(x, c);
  builder.Define(c, builder.Op(Op::Add, builder.Op(Op::Mul, c, c), builder.Number(1)));
  int status = Evaluate(CompileOrFail(WithLoop(builder, {1}, false)), {0.0}).status;
  EXPECT_TRUE(status == runtime::kModelLoopSolveFailed || status == runtime::kModelSingularLoop) << status;
}

}  // namespace
}  // namespace cdpm::testing
