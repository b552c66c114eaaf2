// Symbolic Jacobians against central finite differences of the reference
// evaluator, at random points, for every differentiable construct.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <functional>
#include <random>
#include <vector>

#include "tests/unit/codegen/jacobian_check.h"
#include "tests/unit/codegen/jit_support.h"
#include "tests/unit/codegen/model_builder.h"
#include "tests/unit/codegen/reference_evaluator.h"

namespace cdpm::testing {
namespace {

using ir::ExprId;
using ir::Op;

// ddt of state k exercises one construct on s[k] and s[k+1]; states stay in
// (0.2, 0.8) where every built-in is differentiable.
struct EveryDerivative {
  ModelBuilder builder{"EveryDerivative"};
  std::vector<ExprId> s;
  ExprId a;

  EveryDerivative() {
    a = builder.Parameter("a", builder.Number(1.3));
    std::vector<std::function<ExprId(ExprId, ExprId)>> constructs;
    for (Op op : {Op::Neg, Op::Sin, Op::Cos, Op::Tan, Op::Asin, Op::Acos, Op::Atan, Op::Sinh, Op::Cosh, Op::Tanh,
                  Op::Exp, Op::Log, Op::Log10, Op::Log2, Op::Sqrt, Op::Cbrt, Op::Abs, Op::Sign, Op::Floor, Op::Ceil})
      constructs.push_back([this, op](ExprId x, ExprId y) {
        ExprId mix = builder.Op(Op::Add, builder.Op(Op::Mul, builder.Number(0.6), x), builder.Op(Op::Mul, builder.Number(0.3), y));
        return builder.Op(op, mix);  // in (0.18, 0.72)
      });
    for (Op op : {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Pow, Op::Atan2, Op::Hypot, Op::Min, Op::Max, Op::Fmod})
      constructs.push_back([this, op](ExprId x, ExprId y) { return builder.Op(op, x, builder.Op(Op::Mul, a, y)); });
    for (double exponent : {1.0, 2.0, 3.0, 0.5, -1.5})
      constructs.push_back([this, exponent](ExprId x, ExprId y) {
        return builder.Op(Op::Pow, builder.Op(Op::Add, x, y), builder.Number(exponent));
      });
    constructs.push_back([this](ExprId x, ExprId y) {
      return builder.Op(Op::Select, builder.Op(Op::Less, x, y), builder.Op(Op::Mul, x, y), builder.Op(Op::Exp, x));
    });
    std::size_t n = constructs.size() + 1;
    for (std::size_t k = 0; k < n; ++k) s.push_back(builder.State(fmt::format("s{}", k), 0.5));
    // A var chain and a `.ddt` read by a later `.ddt` test the chain rule through computed values.
    ExprId shared = builder.Var("shared");
    builder.Define(shared, builder.Op(Op::Mul, s[0], builder.Op(Op::Sin, s[1])));
    for (std::size_t k = 0; k + 1 < n; ++k) builder.SetDdt(s[k], builder.Op(Op::Add, constructs[k](s[k], s[k + 1]), shared));
    builder.SetDdt(s[n - 1], builder.Op(Op::Mul, builder.Ddt(s[0]), builder.Ddt(s[1])));
  }
};

TEST(Jacobian, MatchesFiniteDifferencesForEveryConstruct) {
  EveryDerivative model;
  runtime::CompiledModel compiled = CompileOrFail(model.builder.OdeInOrder());
  ASSERT_NE(compiled.ode_jacobian, nullptr);
  ASSERT_NE(compiled.ode_sparse_jacobian, nullptr);
  std::size_t n = compiled.unknown_count;
  std::vector<double> p(compiled.parameter_storage), y(n), yp(n), u, work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  for (double start : y) EXPECT_EQ(start, 0.5);  // filled from a table: more than a few constant starts
  std::vector<unsigned char> preset(compiled.parameter_count + n, 0);
  preset[compiled.parameter_count + 3] = 1;
  y[3] = -7;
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), preset.data(), work.data()),
            runtime::kModelOk);
  EXPECT_EQ(y[3], -7);
  EXPECT_EQ(y[4], 0.5);

  std::mt19937 random(42);
  std::uniform_real_distribution<double> value(0.2, 0.8);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& entry : y) entry = value(random);
    std::vector<double> dense(n * n), sparse(compiled.jacobian_pattern.nonzeros());
    ASSERT_EQ(compiled.ode_jacobian(0.0, y.data(), p.data(), u.data(), dense.data(), work.data()), runtime::kModelOk);
    ASSERT_EQ(compiled.ode_sparse_jacobian(0.0, y.data(), p.data(), u.data(), sparse.data(), work.data()),
              runtime::kModelOk);
    ExpectSparseMatchesDense(compiled, sparse, dense);

    auto rhs = [&](const std::vector<double>& states) {
      EvaluationPoint point;
      point.states = states;
      point.parameters = {p[0]};
      ReferenceEvaluator reference(model.builder.model(), point);
      std::vector<double> ydot(n);
      for (std::uint32_t i = 0; i < n; ++i) ydot[i] = reference.Derivative(i);
      return ydot;
    };
    std::vector<double> expected = FiniteDifferenceJacobian(rhs, y);
    for (std::size_t k = 0; k < n * n; ++k)
      EXPECT_NEAR(dense[k], expected[k], 1e-6 * (1 + std::fabs(expected[k])))
          << "row " << k % n << ", column " << k / n;
  }
}

TEST(Jacobian, DaeCombinesBothPartsWithCj) {
  ModelBuilder builder("SmallDae");
  ExprId k = builder.Parameter("k", builder.Number(0.7));
  ExprId x = builder.State("x", 1.0), v = builder.State("v", 0.0);
  ExprId z = builder.Algebraic("z", 0.5);
  ExprId force = builder.Var("force");
  builder.Define(force, builder.Op(Op::Mul, k, builder.Op(Op::Sin, x)));
  std::vector<ExprId> residuals{
      builder.Op(Op::Sub, builder.Ddt(x), v),
      builder.Op(Op::Add, builder.Op(Op::Mul, builder.Ddt(v), builder.Op(Op::Add, z, builder.Number(2.0))), force),
      builder.Op(Op::Sub, builder.Op(Op::Exp, z), builder.Op(Op::Mul, x, builder.Ddt(x))),
  };
  runtime::CompiledModel compiled = CompileOrFail(builder.Dae(residuals));
  ASSERT_TRUE(compiled.dae);
  ASSERT_NE(compiled.dae_residual, nullptr);
  ASSERT_NE(compiled.dae_jacobian, nullptr);
  EXPECT_EQ(compiled.differential_ids, (std::vector<double>{1, 1, 0}));
  std::vector<double> p(compiled.parameter_storage), y(3), yp(3), u, work(compiled.work_size);
  ASSERT_EQ(compiled.initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()), runtime::kModelOk);
  EXPECT_EQ(y, (std::vector<double>{1.0, 0.0, 0.5}));

  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& entry : y) entry = value(random);
    for (double& entry : yp) entry = value(random);
    double cj = std::fabs(value(random)) * 100;
    auto residual_at = [&](const std::vector<double>& y_now, const std::vector<double>& yp_now) {
      EvaluationPoint point;
      point.states = {y_now[0], y_now[1]};
      point.algebraics = {y_now[2]};
      point.derivatives = {yp_now[0], yp_now[1]};
      point.parameters = {p[0]};
      ReferenceEvaluator reference(builder.model(), point);
      std::vector<double> values;
      for (ExprId residual : residuals) values.push_back(reference.Evaluate(residual));
      return values;
    };
    std::vector<double> res(3);
    ASSERT_EQ(compiled.dae_residual(0.0, y.data(), yp.data(), p.data(), u.data(), res.data(), nullptr, work.data()),
              runtime::kModelOk);
    std::vector<double> expected_res = residual_at(y, yp);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(WithinOneUlp(res[i], expected_res[i]));

    std::vector<double> by_y = FiniteDifferenceJacobian([&](const std::vector<double>& at) { return residual_at(at, yp); }, y);
    std::vector<double> by_yp = FiniteDifferenceJacobian([&](const std::vector<double>& at) { return residual_at(y, at); }, yp);
    std::vector<double> dense(9), sparse(compiled.jacobian_pattern.nonzeros());
    ASSERT_EQ(compiled.dae_jacobian(0.0, y.data(), yp.data(), p.data(), u.data(), cj, dense.data(), work.data()),
              runtime::kModelOk);
    ASSERT_EQ(
        compiled.dae_sparse_jacobian(0.0, y.data(), yp.data(), p.data(), u.data(), cj, sparse.data(), work.data()),
        runtime::kModelOk);
    ExpectSparseMatchesDense(compiled, sparse, dense);
    for (std::size_t e = 0; e < 9; ++e) {
      double expected = by_y[e] + cj * by_yp[e];
      EXPECT_NEAR(dense[e], expected, 1e-6 * (1 + std::fabs(expected))) << "entry " << e;
    }
  }
}

}  // namespace
}  // namespace cdpm::testing
