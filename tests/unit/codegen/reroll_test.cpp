// Uniform runs of equations folded into loops: which runs fold (from the
// structure each model is built with), and that the folded code computes
// exactly what the unrolled code computes and what the reference evaluator
// computes, Jacobians included.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
#include <vector>

#include "compiler/codegen/model_plan.h"
#include "compiler/codegen/reroll.h"
#include "tests/unit/codegen/jacobian_check.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"
#include "tests/unit/codegen/reference_evaluator.h"

namespace cdpm::testing {
namespace {

using codegen::Step;
using ir::ExprId;
using ir::Op;

std::vector<Step::Kind> Kinds(const std::vector<Step>& steps) {
  std::vector<Step::Kind> kinds;
  for (const Step& step : steps) kinds.push_back(step.kind);
  return kinds;
}

struct Folded {
  std::vector<Step> evaluate, jacobian;
};

Folded FoldPlan(const analysis::AnalysedModel& analysed) {
  codegen::ModelPlan plan = codegen::PlanModel(analysed);
  return {codegen::RerollUniformRuns(plan, plan.evaluate), codegen::RerollUniformRuns(plan, plan.jacobian)};
}

jit::CompileOptions Unrolled() {
  jit::CompileOptions options;
  options.reroll = false;
  return options;
}

// x0' = -a x0; xi' = -a xi + b sin(x(i-1)) for i = 1 .. n-1.
struct Chain {
  ModelBuilder builder{"Chain"};
  std::vector<ExprId> x;

  explicit Chain(int n) {
    ExprId a = builder.Parameter("a", builder.Number(0.5));
    ExprId b = builder.Parameter("b", builder.Number(0.25));
    for (int i = 0; i < n; ++i) x.push_back(builder.State(fmt::format("x{}", i), 1.0));
    builder.SetDdt(x[0], builder.Op(Op::Neg, builder.Op(Op::Mul, a, x[0])));
    for (int i = 1; i < n; ++i)
      builder.SetDdt(x[i], builder.Op(Op::Add, builder.Op(Op::Mul, builder.Op(Op::Neg, a), x[i]),
                                      builder.Op(Op::Mul, b, builder.Op(Op::Sin, x[i - 1]))));
  }
};

// ode_rhs and both Jacobians of `folded` equal those of `unrolled` bit for
// bit (the same operations in the same order), and ode_rhs equals the
// reference evaluator's derivatives.
void ExpectSameAsUnrolled(const analysis::AnalysedModel& analysed) {
  runtime::CompiledModel folded = CompileOrFail(analysed);
  runtime::CompiledModel unrolled = CompileOrFail(analysed, Unrolled());
  ASSERT_NE(folded.ode_rhs, nullptr);
  ASSERT_NE(unrolled.ode_rhs, nullptr);
  std::size_t n = folded.unknown_count;
  std::vector<double> p(folded.parameter_storage), y(n), yp(n), u(folded.input_count);
  std::vector<double> work(folded.work_size), work_unrolled(unrolled.work_size);
  ASSERT_EQ(folded.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& entry : y) entry = value(random);
    std::vector<double> ydot(n), ydot_unrolled(n), out(folded.output_count), out_unrolled(folded.output_count);
    ASSERT_EQ(folded.ode_rhs(0.5, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
              runtime::kModelOk);
    ASSERT_EQ(unrolled.ode_rhs(0.5, y.data(), p.data(), u.data(), ydot_unrolled.data(), out_unrolled.data(),
                               work_unrolled.data()),
              runtime::kModelOk);
    EXPECT_EQ(ydot, ydot_unrolled);
    EXPECT_EQ(out, out_unrolled);
    EvaluationPoint point;
    point.t = 0.5;
    point.states = y;
    point.parameters.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(folded.parameter_count));
    ReferenceEvaluator reference(analysed.model, point);
    for (std::uint32_t i = 0; i < n; ++i) EXPECT_TRUE(WithinOneUlp(ydot[i], reference.Derivative(i))) << "x" << i;

    std::vector<double> dense(n * n), dense_unrolled(n * n);
    std::vector<double> sparse(folded.jacobian_pattern.nonzeros()), sparse_unrolled(sparse.size());
    ASSERT_EQ(folded.ode_jacobian(0.5, y.data(), p.data(), u.data(), dense.data(), work.data()), runtime::kModelOk);
    ASSERT_EQ(unrolled.ode_jacobian(0.5, y.data(), p.data(), u.data(), dense_unrolled.data(), work_unrolled.data()),
              runtime::kModelOk);
    ASSERT_EQ(folded.ode_sparse_jacobian(0.5, y.data(), p.data(), u.data(), sparse.data(), work.data()),
              runtime::kModelOk);
    ASSERT_EQ(
        unrolled.ode_sparse_jacobian(0.5, y.data(), p.data(), u.data(), sparse_unrolled.data(), work_unrolled.data()),
        runtime::kModelOk);
    EXPECT_EQ(dense, dense_unrolled);
    EXPECT_EQ(sparse, sparse_unrolled);
  }
}

TEST(Reroll, FoldsAUniformChainIntoOneLoopPerGroup) {
  Chain chain(40);
  Folded folded = FoldPlan(chain.builder.OdeInOrder());
  // x0' stands alone; x1' .. x39' are one computation, one state further on each time.
  ASSERT_EQ(Kinds(folded.evaluate), (std::vector{Step::Kind::Assign, Step::Kind::Repeat}));
  const codegen::Repetition& rhs = *folded.evaluate[1].repeat;
  EXPECT_EQ(rhs.count, 39u);
  EXPECT_EQ(rhs.target_strides, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(rhs.body.at(0).target.index, 1u);
  EXPECT_EQ(rhs.moving.size(), 2u);  // x(i) and x(i-1); the parameters stay
  // Column j of the sparse Jacobian holds -a (row j) and b cos(xj) (row j+1);
  // the last column only -a.
  ASSERT_EQ(Kinds(folded.jacobian), (std::vector{Step::Kind::Repeat, Step::Kind::Assign}));
  const codegen::Repetition& columns = *folded.jacobian[0].repeat;
  EXPECT_EQ(columns.count, 39u);
  EXPECT_EQ(columns.target_strides, (std::vector<std::int64_t>{2, 2}));
  EXPECT_EQ(columns.moving.size(), 1u);  // xj in cos(xj)
}

TEST(Reroll, FoldedChainComputesWhatTheUnrolledOneDoes) { ExpectSameAsUnrolled(Chain(40).builder.OdeInOrder()); }

TEST(Reroll, LeavesShortRunsUnrolled) {
  Chain chain(static_cast<int>(codegen::kMinimumRepetitions));  // one equation short of a run
  Folded folded = FoldPlan(chain.builder.OdeInOrder());
  for (const Step& step : folded.evaluate) EXPECT_NE(step.kind, Step::Kind::Repeat);
  for (const Step& step : folded.jacobian) EXPECT_NE(step.kind, Step::Kind::Repeat);
}

// xi' = (x(i-1) - xi) - (xi - x(i+1)): equation i+1 reuses the difference
// equation i computes, which the unrolled code computes once.
TEST(Reroll, KeepsEquationsThatShareWorkWithTheirNeighboursApart) {
  ModelBuilder builder("Diffusion");
  std::vector<ExprId> x;
  const int n = 30;
  for (int i = 0; i < n; ++i) x.push_back(builder.State(fmt::format("x{}", i), 0.1 * i));
  builder.SetDdt(x[0], builder.Op(Op::Sub, x[1], x[0]));
  for (int i = 1; i + 1 < n; ++i)
    builder.SetDdt(x[i], builder.Op(Op::Sub, builder.Op(Op::Sub, x[i - 1], x[i]), builder.Op(Op::Sub, x[i], x[i + 1])));
  builder.SetDdt(x[n - 1], builder.Op(Op::Sub, x[n - 2], x[n - 1]));
  Folded folded = FoldPlan(builder.OdeInOrder());
  for (const Step& step : folded.evaluate) EXPECT_NE(step.kind, Step::Kind::Repeat);
  ExpectSameAsUnrolled(builder.OdeInOrder());
}

// s0 = x0^2, si = s(i-1) + xi^2, xi' = -si: each iteration reads what the one
// before stored.
TEST(Reroll, ARecurrenceThroughVarsRunsInOrder) {
  ModelBuilder builder("RunningSum");
  const int n = 25;
  std::vector<ExprId> x, s;
  for (int i = 0; i < n; ++i) x.push_back(builder.State(fmt::format("x{}", i), 0.5));
  for (int i = 0; i < n; ++i) {
    s.push_back(builder.Var(fmt::format("s{}", i)));
    ExprId square = builder.Op(Op::Mul, x[i], x[i]);
    builder.Define(s[i], i == 0 ? square : builder.Op(Op::Add, s[i - 1], square));
  }
  for (int i = 0; i < n; ++i) builder.SetDdt(x[i], builder.Op(Op::Neg, s[i]));
  Folded folded = FoldPlan(builder.OdeInOrder());
  ASSERT_EQ(Kinds(folded.evaluate), (std::vector{Step::Kind::Assign, Step::Kind::Repeat, Step::Kind::Repeat}));
  EXPECT_EQ(folded.evaluate[1].repeat->count, static_cast<std::uint32_t>(n - 1));
  EXPECT_EQ(folded.evaluate[2].repeat->count, static_cast<std::uint32_t>(n));
  ExpectSameAsUnrolled(builder.OdeInOrder());
}

// ai = 2 xi and bi = a0 xi, interleaved: a run from a0 on would read a0
// before its own first iteration wrote it, so the run starts after a0.
TEST(Reroll, NeverReadsBeforeTheLoopWhatTheLoopWrites) {
  ModelBuilder builder("Interleaved");
  const int n = 20;
  std::vector<ExprId> x, a, b;
  for (int i = 0; i < n; ++i) x.push_back(builder.State(fmt::format("x{}", i), 0.5));
  for (int i = 0; i < n; ++i) {
    a.push_back(builder.Var(fmt::format("a{}", i)));
    builder.Define(a[i], builder.Op(Op::Mul, builder.Number(2.0), x[i]));
    b.push_back(builder.Var(fmt::format("b{}", i)));
    builder.Define(b[i], builder.Op(Op::Mul, a[0], x[i]));
  }
  for (int i = 0; i < n; ++i) builder.SetDdt(x[i], builder.Op(Op::Sub, b[i], a[i]));
  Folded folded = FoldPlan(builder.OdeInOrder());
  ASSERT_GE(folded.evaluate.size(), 2u);
  EXPECT_EQ(folded.evaluate[0].kind, Step::Kind::Assign);  // a0
  ASSERT_EQ(folded.evaluate[1].kind, Step::Kind::Repeat);   // (b(i-1), ai) for i = 1 .. n-1
  EXPECT_EQ(folded.evaluate[1].repeat->body.size(), 2u);
  EXPECT_EQ(folded.evaluate[1].repeat->count, static_cast<std::uint32_t>(n - 1));
  ExpectSameAsUnrolled(builder.OdeInOrder());
}

// Residuals xi' + a xi - x(i-1)^2 = 0: the DAE Jacobian's cj terms fold too.
TEST(Reroll, DaeResidualsAndTheirCjTermsFold) {
  ModelBuilder builder("DaeChain");
  const int n = 30;
  ExprId a = builder.Parameter("a", builder.Number(0.7));
  std::vector<ExprId> x, residuals;
  for (int i = 0; i < n; ++i) x.push_back(builder.State(fmt::format("x{}", i), 1.0));
  residuals.push_back(builder.Op(Op::Add, builder.Ddt(x[0]), builder.Op(Op::Mul, a, x[0])));
  for (int i = 1; i < n; ++i)
    residuals.push_back(builder.Op(Op::Sub, builder.Op(Op::Add, builder.Ddt(x[i]), builder.Op(Op::Mul, a, x[i])),
                                   builder.Op(Op::Mul, x[i - 1], x[i - 1])));
  analysis::AnalysedModel analysed = builder.Dae(residuals);
  Folded folded = FoldPlan(analysed);
  bool evaluate_folds = false, jacobian_folds = false;
  for (const Step& step : folded.evaluate) evaluate_folds = evaluate_folds || step.kind == Step::Kind::Repeat;
  for (const Step& step : folded.jacobian) jacobian_folds = jacobian_folds || step.kind == Step::Kind::Repeat;
  EXPECT_TRUE(evaluate_folds);
  EXPECT_TRUE(jacobian_folds);

  runtime::CompiledModel compiled = CompileOrFail(analysed);
  runtime::CompiledModel unrolled = CompileOrFail(analysed, Unrolled());
  ASSERT_NE(compiled.dae_jacobian, nullptr);
  std::vector<double> p(compiled.parameter_storage), y(n), yp(n), u;
  std::vector<double> work(compiled.work_size), work_unrolled(unrolled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  std::mt19937 random(13);
  std::uniform_real_distribution<double> value(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    for (double& entry : y) entry = value(random);
    for (double& entry : yp) entry = value(random);
    const double cj = 3.5;
    std::vector<double> res(n), res_unrolled(n), dense(n * n), dense_unrolled(n * n);
    ASSERT_EQ(compiled.dae_residual(0, y.data(), yp.data(), p.data(), u.data(), res.data(), nullptr, work.data()),
              runtime::kModelOk);
    ASSERT_EQ(unrolled.dae_residual(0, y.data(), yp.data(), p.data(), u.data(), res_unrolled.data(), nullptr,
                                    work_unrolled.data()),
              runtime::kModelOk);
    EXPECT_EQ(res, res_unrolled);
    ASSERT_EQ(compiled.dae_jacobian(0, y.data(), yp.data(), p.data(), u.data(), cj, dense.data(), work.data()),
              runtime::kModelOk);
    ASSERT_EQ(unrolled.dae_jacobian(0, y.data(), yp.data(), p.data(), u.data(), cj, dense_unrolled.data(),
                                    work_unrolled.data()),
              runtime::kModelOk);
    EXPECT_EQ(dense, dense_unrolled);
    // By hand: dF0/dx0 = a + cj; dFi/dxi = a + cj, dFi/dx(i-1) = -2 x(i-1).
    for (int i = 0; i < n; ++i) {
      EXPECT_DOUBLE_EQ(dense[static_cast<std::size_t>(i * n + i)], 0.7 + cj);
      if (i > 0) {
        EXPECT_DOUBLE_EQ(dense[static_cast<std::size_t>((i - 1) * n + i)], -2 * y[static_cast<std::size_t>(i - 1)]);
      }
    }
  }
}

TEST(Reroll, FoldedCodeIsAFractionOfTheUnrolledCode) {
  Chain chain(500);
  jit::CompileStatistics folded, unrolled;
  jit::CompileOptions options;
  options.statistics = &folded;
  options.level = jit::OptimizationLevel::O0;  // quicker; the count is of the IR as emitted
  CompileOrFail(chain.builder.OdeInOrder(), options);
  options = Unrolled();
  options.statistics = &unrolled;
  options.level = jit::OptimizationLevel::O0;
  CompileOrFail(chain.builder.OdeInOrder(), options);
  // Unrolled, each of 500 equations and 999 Jacobian entries is its own
  // instructions; folded, each group is one loop body.
  EXPECT_GT(unrolled.ir_instructions, 5000u);
  EXPECT_LT(folded.ir_instructions, 300u);
}

}  // namespace
}  // namespace cdpm::testing
