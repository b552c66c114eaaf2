// Jacobians through algebraic loops solved inside EvaluateDiffEquations
// (SolverType ODE), by implicit differentiation: against central differences
// of the generated ode_rhs at random points, against Jacobians worked out by
// hand, with the fill that the loops bring into the sparsity pattern, and
// with a singular loop matrix reported as the loop solve reports it.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "compiler/analysis/analyse.h"
#include "compiler/codegen/dense_solve.h"
#include "tests/unit/codegen/jacobian_check.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"

namespace cdpm::testing {
namespace {

using analysis::LoopSolve;
using ir::ExprId;
using ir::Op;

analysis::AnalysedModel AnalyseForOde(const ModelBuilder& builder) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(builder.model(), ir::SolverType::Ode, diagnostics);
  if (!analysed) {
    ADD_FAILURE() << "the model does not analyse";
    return {};
  }
  EXPECT_EQ(analysed->form, analysis::EvaluationForm::Ode);
  return std::move(*analysed);
}

// The analysis's plan for each loop block, in evaluation order.
std::vector<LoopSolve> LoopPlans(const analysis::AnalysedModel& analysed) {
  std::vector<LoopSolve> plans;
  for (const analysis::EvaluationBlock& block : analysed.blocks)
    if (block.is_loop) plans.push_back(block.solve);
  return plans;
}

// A compiled model with its parameters and inputs at their defaults.
struct Instance {
  runtime::CompiledModel compiled;
  std::vector<double> p, u, work;

  explicit Instance(const analysis::AnalysedModel& analysed, const jit::CompileOptions& options = {})
      : compiled(CompileOrFail(analysed, options)) {
    p.resize(compiled.parameter_storage);
    u.resize(compiled.input_count);
    work.resize(compiled.work_size);
    std::vector<double> y(compiled.unknown_count), yp(compiled.unknown_count);
    EXPECT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  }
  std::size_t n() const { return compiled.unknown_count; }

  std::vector<double> Rhs(const std::vector<double>& y) {
    std::vector<double> ydot(n()), out(compiled.output_count);
    EXPECT_EQ(compiled.ode_rhs(0.0, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()),
              runtime::kModelOk);
    return ydot;
  }
  // Dense, column-major; the sparse form is checked against it on the way.
  // Each call solves the loops again, and Newton starts from the previous
  // call's solution, so after a Newton loop the two agree to rounding only.
  std::vector<double> Jacobian(const std::vector<double>& y) {
    std::vector<double> dense(n() * n()), sparse(compiled.jacobian_pattern.nonzeros());
    EXPECT_EQ(compiled.ode_jacobian(0.0, y.data(), p.data(), u.data(), dense.data(), work.data()), runtime::kModelOk);
    EXPECT_EQ(compiled.ode_sparse_jacobian(0.0, y.data(), p.data(), u.data(), sparse.data(), work.data()),
              runtime::kModelOk);
    ExpectSparseMatchesDense(compiled, sparse, dense, 1e-12);
    return dense;
  }
};

// The generated Jacobian (dense and sparse) against central differences of
// the generated ode_rhs, loop solves included, at `trials` random points.
void ExpectMatchesRhsDifferences(Instance& model, double low, double high, unsigned seed, int trials = 20) {
  ASSERT_NE(model.compiled.ode_jacobian, nullptr);
  ASSERT_NE(model.compiled.ode_sparse_jacobian, nullptr);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(low, high);
  const std::size_t n = model.n();
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> y(n);
    for (double& entry : y) entry = value(random);
    std::vector<double> jacobian = model.Jacobian(y);
    std::vector<double> expected = FiniteDifferenceJacobian([&](const std::vector<double>& at) { return model.Rhs(at); }, y);
    for (std::size_t k = 0; k < n * n; ++k)
      EXPECT_NEAR(jacobian[k], expected[k], 1e-6 * (1 + std::fabs(expected[k])))
          << "row " << k % n << ", column " << k / n << ", trial " << trial;
  }
}

// (row, column) of every entry of the sparsity pattern.
std::set<std::pair<int, int>> PatternEntries(const runtime::CompiledModel& compiled) {
  const runtime::SparsityPattern& pattern = compiled.jacobian_pattern;
  std::set<std::pair<int, int>> entries;
  for (std::size_t j = 0; j + 1 < pattern.column_starts.size(); ++j)
    for (auto k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k)
      entries.emplace(static_cast<int>(pattern.row_indices[static_cast<std::size_t>(k)]), static_cast<int>(j));
  return entries;
}

// Every (row, column) with row and column drawn from `rows` x `columns`.
std::set<std::pair<int, int>> Block(const std::vector<int>& rows, const std::vector<int>& columns) {
  std::set<std::pair<int, int>> entries;
  for (int row : rows)
    for (int column : columns) entries.emplace(row, column);
  return entries;
}

// a = k b + sin(x0), b = a/4 + x1^2: linear in (a, b), eliminated.
// By hand: a = (k x1^2 + sin x0) / (1 - k/4), b = x1^2 + a/4.
ModelBuilder EliminatedLoop() {
  ModelBuilder builder("EliminatedLoop");
  ExprId k = builder.Parameter("k", builder.Number(0.5));
  ExprId x0 = builder.State("x0", 0.1), x1 = builder.State("x1", 0.2);
  ExprId a = builder.Output("a"), b = builder.Output("b");
  builder.Define(a, builder.Op(Op::Add, builder.Op(Op::Mul, k, b), builder.Op(Op::Sin, x0)));
  builder.Define(b, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.25), a), builder.Op(Op::Mul, x1, x1)));
  builder.SetDdt(x0, builder.Op(Op::Sub, x1, a));
  builder.SetDdt(x1, builder.Op(Op::Mul, b, x0));
  return builder;
}

TEST(LoopJacobian, EliminatedLoopMatchesTheHandWorkedJacobian) {
  analysis::AnalysedModel analysed = AnalyseForOde(EliminatedLoop());
  EXPECT_EQ(LoopPlans(analysed), std::vector<LoopSolve>{LoopSolve::SymbolicElimination});
  Instance model(analysed);
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 11);
  const double k = 0.5, scale = 1 - k / 4;
  for (auto [x0, x1] : {std::pair{0.3, -0.7}, std::pair{-1.2, 2.0}}) {
    double a = (k * x1 * x1 + std::sin(x0)) / scale, b = x1 * x1 + a / 4;
    double da_dx0 = std::cos(x0) / scale, da_dx1 = 2 * k * x1 / scale;
    double db_dx0 = da_dx0 / 4, db_dx1 = 2 * x1 + da_dx1 / 4;
    std::vector<double> expected{-da_dx0, db_dx0 * x0 + b, 1 - da_dx1, db_dx1 * x0};
    std::vector<double> jacobian = model.Jacobian({x0, x1});
    for (std::size_t e = 0; e < 4; ++e) EXPECT_NEAR(jacobian[e], expected[e], 1e-14 * (1 + std::fabs(expected[e]))) << e;
  }
}

// A ring of five members m[i] = c[i] m[i+1] + f[i](x0, x1, x2), linear, too
// large to eliminate: a dense LU. x3 stays out of the loop.
ModelBuilder LuLoop() {
  ModelBuilder builder("LuLoop");
  std::vector<ExprId> x;
  for (const char* name : {"x0", "x1", "x2", "x3"}) x.push_back(builder.State(name, 0.5));
  std::vector<ExprId> m;
  for (const char* name : {"m0", "m1", "m2", "m3", "m4"}) m.push_back(builder.Var(name));
  std::vector<ExprId> forcing{builder.Op(Op::Mul, x[0], x[1]), builder.Op(Op::Sin, x[1]), x[2],
                              builder.Op(Op::Exp, builder.Op(Op::Mul, builder.Number(0.1), x[0])),
                              builder.Op(Op::Cos, x[2])};
  const double coupling[5] = {0.3, -0.4, 0.5, 0.2, -0.6};
  for (std::size_t i = 0; i < 5; ++i)
    builder.Define(m[i], builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(coupling[i]), m[(i + 1) % 5]), forcing[i]));
  builder.SetDdt(x[0], builder.Op(Op::Sub, m[0], x[0]));
  builder.SetDdt(x[1], builder.Op(Op::Mul, m[2], x[1]));
  builder.SetDdt(x[2], builder.Op(Op::Add, m[4], x[3]));
  builder.SetDdt(x[3], builder.Op(Op::Neg, x[3]));
  return builder;
}

TEST(LoopJacobian, DenseLuLoopMatchesRhsDifferencesWithItsFill) {
  analysis::AnalysedModel analysed = AnalyseForOde(LuLoop());
  EXPECT_EQ(LoopPlans(analysed), std::vector<LoopSolve>{LoopSolve::DenseLu});
  Instance model(analysed);
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 12);
  // Every member depends on x0, x1 and x2 through the ring; x3 only feeds x2's derivative.
  std::set<std::pair<int, int>> expected = Block({0, 1, 2}, {0, 1, 2});
  expected.emplace(2, 3);
  expected.emplace(3, 3);
  EXPECT_EQ(PatternEntries(model.compiled), expected);
}

// c = cos(c)/2 + x0 + d/10, d = sin(d)/3 + x1 c: nonlinear, Newton.
ModelBuilder NewtonLoop() {
  ModelBuilder builder("NewtonLoop");
  ExprId x0 = builder.State("x0", 0.0), x1 = builder.State("x1", 0.0);
  ExprId c = builder.Output("c"), d = builder.Output("d");
  builder.Define(c, builder.Op(Op::Add,
                               builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.5), builder.Op(Op::Cos, c)), x0),
                               builder.Op(Op::Mul, builder.Number(0.1), d)));
  builder.Define(d, builder.Op(Op::Add, builder.Op(Op::Div, builder.Op(Op::Sin, d), builder.Number(3)),
                               builder.Op(Op::Mul, x1, c)));
  builder.SetDdt(x0, builder.Op(Op::Sub, c, x0));
  builder.SetDdt(x1, builder.Op(Op::Sub, builder.Op(Op::Mul, d, x0), c));
  return builder;
}

TEST(LoopJacobian, NewtonLoopMatchesRhsDifferences) {
  analysis::AnalysedModel analysed = AnalyseForOde(NewtonLoop());
  EXPECT_EQ(LoopPlans(analysed), std::vector<LoopSolve>{LoopSolve::Newton});
  Instance model(analysed);
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 13);
}

TEST(LoopJacobian, NewtonLoopMatchesImplicitDifferentiationByHand) {
  Instance model(AnalyseForOde(NewtonLoop()));
  const double x0 = 0.4, x1 = -0.3;
  std::vector<double> y{x0, x1}, ydot = model.Rhs(y);
  const double c = ydot[0] + x0;  // x0' = c - x0
  const double d = (ydot[1] + c) / x0;
  EXPECT_NEAR(c, 0.5 * std::cos(c) + x0 + 0.1 * d, 1e-14);
  EXPECT_NEAR(d, std::sin(d) / 3 + x1 * c, 1e-14);
  // (I - dh/dz) dz/dx = dh/dx with z = (c, d), solved by Cramer's rule.
  const double a11 = 1 + 0.5 * std::sin(c), a12 = -0.1, a21 = -x1, a22 = 1 - std::cos(d) / 3;
  const double det = a11 * a22 - a12 * a21;
  auto solve = [&](double r1, double r2) { return std::pair{(r1 * a22 - a12 * r2) / det, (a11 * r2 - a21 * r1) / det}; };
  auto [dc_dx0, dd_dx0] = solve(1.0, 0.0);
  auto [dc_dx1, dd_dx1] = solve(0.0, c);
  std::vector<double> expected{dc_dx0 - 1, dd_dx0 * x0 + d - dc_dx0, dc_dx1, dd_dx1 * x0 - dc_dx1};
  std::vector<double> jacobian = model.Jacobian(y);
  for (std::size_t e = 0; e < 4; ++e) EXPECT_NEAR(jacobian[e], expected[e], 1e-12 * (1 + std::fabs(expected[e]))) << e;
}

// Loop one (a, b) is linear in the states x0, x1; loop two (c, d) is
// nonlinear and reads loop one, so its sensitivities chain through a and b.
ModelBuilder ChainedLoops() {
  ModelBuilder builder("ChainedLoops");
  ExprId x0 = builder.State("x0", 0.2), x1 = builder.State("x1", 0.1), x2 = builder.State("x2", -0.3);
  ExprId a = builder.Var("a"), b = builder.Var("b"), c = builder.Output("c"), d = builder.Output("d");
  builder.Define(a, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.5), b), x0));
  builder.Define(b, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.2), a), builder.Op(Op::Mul, x1, x1)));
  builder.Define(c, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.4), builder.Op(Op::Sin, d)),
                               builder.Op(Op::Mul, a, x2)));
  builder.Define(d, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.2), builder.Op(Op::Cos, c)), b));
  builder.SetDdt(x0, c);
  builder.SetDdt(x1, builder.Op(Op::Sub, d, x1));
  builder.SetDdt(x2, builder.Op(Op::Mul, a, d));
  return builder;
}

TEST(LoopJacobian, ChainedLoopsMatchRhsDifferences) {
  analysis::AnalysedModel analysed = AnalyseForOde(ChainedLoops());
  EXPECT_EQ(LoopPlans(analysed), (std::vector<LoopSolve>{LoopSolve::SymbolicElimination, LoopSolve::Newton}));
  Instance model(analysed);
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 14);
  // x0' = c and x1' = d reach x0 and x1 only through loop one, and x2 through loop two.
  EXPECT_EQ(PatternEntries(model.compiled), Block({0, 1, 2}, {0, 1, 2}));
}

TEST(LoopJacobian, ChainedLoopsGiveTheSameJacobianInSmallChunks) {
  analysis::AnalysedModel analysed = AnalyseForOde(ChainedLoops());
  jit::CompileOptions tiny;
  tiny.chunk_budget = 8;  // sensitivities and the entries that read them in separate functions and modules
  Instance whole(analysed), chunked(analysed, tiny);
  ExpectMatchesRhsDifferences(chunked, -1.0, 1.0, 17, 5);
  std::vector<double> y{0.3, -0.6, 0.9};
  std::vector<double> expected = whole.Jacobian(y), jacobian = chunked.Jacobian(y);
  for (std::size_t e = 0; e < expected.size(); ++e) EXPECT_NEAR(jacobian[e], expected[e], 1e-12 * (1 + std::fabs(expected[e]))) << e;
}

// x0.ddt and w read each other, and every derivative reads the loop.
ModelBuilder SharedLoop() {
  ModelBuilder builder("SharedLoop");
  std::vector<ExprId> x;
  for (const char* name : {"x0", "x1", "x2", "x3", "x4", "x5"}) x.push_back(builder.State(name, 0.5));
  ExprId w = builder.Output("w");
  ExprId x0_ddt = builder.Ddt(x[0]);
  builder.Define(w, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.3), x0_ddt), x[1]));
  builder.SetDdt(x[0], builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(-0.5), w), builder.Op(Op::Mul, x[0], x[2])));
  builder.SetDdt(x[1], builder.Op(Op::Sub, w, x[1]));
  builder.SetDdt(x[2], builder.Op(Op::Mul, w, x[2]));
  builder.SetDdt(x[3], builder.Op(Op::Add, builder.Op(Op::Sin, w), x[3]));
  builder.SetDdt(x[4], builder.Op(Op::Mul, x0_ddt, x[4]));
  builder.SetDdt(x[5], builder.Op(Op::Sub, builder.Op(Op::Mul, w, w), x[5]));
  return builder;
}

TEST(LoopJacobian, LoopFeedingEveryDerivativeBringsItsFill) {
  analysis::AnalysedModel analysed = AnalyseForOde(SharedLoop());
  EXPECT_EQ(LoopPlans(analysed), std::vector<LoopSolve>{LoopSolve::SymbolicElimination});
  Instance model(analysed);
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 15);
  std::set<std::pair<int, int>> expected = Block({0, 1, 2, 3, 4, 5}, {0, 1, 2});
  for (int k : {3, 4, 5}) expected.emplace(k, k);
  EXPECT_EQ(PatternEntries(model.compiled), expected);
  // By hand: x0' = (-0.5 x1 + x0 x2) / 1.15, w = 0.3 x0' + x1.
  const double x0 = 0.5, x1 = -0.25, x2 = 0.75;
  std::vector<double> y{x0, x1, x2, 0.1, 0.2, 0.3};
  std::vector<double> jacobian = model.Jacobian(y);
  const double dv_dx0 = x2 / 1.15, dv_dx1 = -0.5 / 1.15, dv_dx2 = x0 / 1.15;
  const std::size_t n = 6;
  EXPECT_NEAR(jacobian[0 * n + 0], dv_dx0, 1e-15);
  EXPECT_NEAR(jacobian[1 * n + 0], dv_dx1, 1e-15);
  EXPECT_NEAR(jacobian[2 * n + 0], dv_dx2, 1e-15);
  EXPECT_NEAR(jacobian[1 * n + 1], 0.3 * dv_dx1 + 1 - 1, 1e-15);  // x1' = w - x1
  EXPECT_NEAR(jacobian[0 * n + 4], dv_dx0 * y[4], 1e-15);        // x4' = x0' x4
}

// A loop that reads 66 states: its sensitivities take more than one
// factorisation's worth of right-hand sides (64). Every 16th derivative reads it.
ModelBuilder WideLoop(int states) {
  ModelBuilder builder("WideLoop");
  std::vector<ExprId> x;
  for (int i = 0; i < states; ++i) x.push_back(builder.State(fmt::format("x{}", i), 0.1));
  ExprId a = builder.Var("a"), b = builder.Var("b");
  std::vector<ExprId> terms{builder.Op(Op::Mul, builder.Number(0.5), b)};
  for (int i = 0; i < states; ++i) terms.push_back(builder.Op(Op::Mul, builder.Number(0.01 * (i + 1)), builder.Op(Op::Sin, x[i])));
  builder.Define(a, builder.g().Balanced(Op::Add, terms));
  builder.Define(b, builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.25), a), builder.Op(Op::Mul, x[0], x[0])));
  for (int i = 0; i < states; ++i)
    builder.SetDdt(x[i], i % 16 == 1 ? builder.Op(Op::Sub, builder.Op(Op::Mul, builder.Number(0.1 * i), a), x[i])
                                     : builder.Op(Op::Neg, x[i]));
  return builder;
}

TEST(LoopJacobian, LoopReadingManyStatesSolvesItsColumnsInGroups) {
  constexpr int kStates = 66;
  Instance model(AnalyseForOde(WideLoop(kStates)));
  ExpectMatchesRhsDifferences(model, -1.0, 1.0, 16, 2);
  std::set<std::pair<int, int>> expected;
  for (int row = 0; row < kStates; ++row) {
    expected.emplace(row, row);
    if (row % 16 == 1)
      for (int column = 0; column < kStates; ++column) expected.emplace(row, column);
  }
  EXPECT_EQ(PatternEntries(model.compiled), expected);
}

// The loop a = b + x, b = a - x has a singular (I - dh/dz) everywhere, but
// a plan that claims a solution (a = x, b = 0) lets the evaluation succeed:
// the Jacobian must then fail as the loop solve does, not return numbers.
TEST(LoopJacobian, SingularLoopMatrixFailsLikeTheLoopSolve) {
  ModelBuilder builder("SingularSensitivity");
  ExprId x = builder.State("x", 0.0);
  ExprId a = builder.Output("a"), b = builder.Output("b");
  builder.SetDdt(x, builder.Op(Op::Neg, a));
  builder.Define(a, builder.Op(Op::Add, b, x));
  builder.Define(b, builder.Op(Op::Sub, a, x));
  analysis::AnalysedModel analysed = builder.OdeInOrder();
  analysed.model_class = analysis::ModelClass::OdeWithLoop;
  analysed.solver_type = ir::SolverType::Ode;
  analysis::EvaluationBlock loop;
  loop.is_loop = true;
  loop.linear = true;
  loop.solve = LoopSolve::SymbolicElimination;
  for (std::size_t k : {1, 2}) {
    loop.members.push_back(analysed.blocks[k].members[0]);
    loop.rhs.push_back(analysed.blocks[k].rhs[0]);
  }
  ir::ExprGraph& graph = analysed.model.graph;
  loop.matrix = {{0, 0, graph.Constant(1)}, {1, 1, graph.Constant(1)}};
  loop.vector = {x, graph.Constant(0)};
  loop.solution = {x, graph.Constant(0)};
  loop.determinant = graph.Constant(1);
  analysis::EvaluationBlock derivative = analysed.blocks[0];
  analysed.blocks = {loop, derivative};

  Instance model(analysed);
  ASSERT_NE(model.compiled.ode_jacobian, nullptr);
  std::vector<double> y{0.7};
  EXPECT_EQ(model.Rhs(y), std::vector<double>{-0.7});
  std::vector<double> dense(1), sparse(model.compiled.jacobian_pattern.nonzeros());
  EXPECT_EQ(model.compiled.ode_jacobian(0.0, y.data(), model.p.data(), model.u.data(), dense.data(), model.work.data()),
            runtime::kModelSingularLoop);
  EXPECT_EQ(model.compiled.ode_sparse_jacobian(0.0, y.data(), model.p.data(), model.u.data(), sparse.data(),
                                               model.work.data()),
            runtime::kModelSingularLoop);
}

TEST(LoopJacobian, SingularLinearLoopFailsInTheJacobianToo) {
  // a = b + x, b = a - 1 has no solution: the analysis's own plan sees a zero determinant.
  ModelBuilder builder("SingularLoop");
  ExprId x = builder.State("x", 0.0);
  ExprId a = builder.Output("a"), b = builder.Output("b");
  builder.SetDdt(x, a);
  builder.Define(a, builder.Op(Op::Add, b, x));
  builder.Define(b, builder.Op(Op::Sub, a, builder.Number(1)));
  Instance model(AnalyseForOde(builder));
  ASSERT_NE(model.compiled.ode_jacobian, nullptr);
  std::vector<double> y{0.5}, dense(1);
  EXPECT_EQ(model.compiled.ode_jacobian(0.0, y.data(), model.p.data(), model.u.data(), dense.data(), model.work.data()),
            runtime::kModelSingularLoop);
}

TEST(DenseSolve, SolvesSeveralRightHandSidesWithOneFactorisation) {
  // The columns of the right-hand side are A times (1, 2, 3) and A times (-1, 0, 4).
  std::vector<double> a{0, 2, 1, 1, 1, 0, 3, 0, 2};  // row-major; the zero first pivot needs a row swap
  auto times = [&](std::vector<double> x) {
    std::vector<double> b(3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b[i] += a[i * 3 + j] * x[j];
    return b;
  };
  std::vector<double> b = times({1, 2, 3}), second = times({-1, 0, 4});
  b.insert(b.end(), second.begin(), second.end());
  ASSERT_EQ(cdpm_solve_dense(3, 2, a.data(), b.data()), runtime::kModelOk);
  std::vector<double> expected{1, 2, 3, -1, 0, 4};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(b[k], expected[k], 1e-14) << k;
}

TEST(DenseSolve, SingularMatrixIsReported) {
  std::vector<double> a{1, 2, 2, 4}, b{1, 1, 0, 0};
  EXPECT_EQ(cdpm_solve_dense(2, 2, a.data(), b.data()), runtime::kModelSingularLoop);
}

}  // namespace
}  // namespace cdpm::testing
