// The symbolic engine against closed forms and central differences: forward
// and reverse mode for every operation of compiler/ir/ops.def, time
// derivatives, substitution, the simplifier's rules and a loop's matrix.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "compiler/symbolic/differentiate.h"
#include "compiler/symbolic/loop_matrix.h"

namespace cdpm::symbolic {
namespace {

using ir::ExprId;
using ir::Op;

// Leaf values by (kind, index); a leaf without one is an error in the test.
using LeafValues = std::map<std::pair<Op, std::uint32_t>, double>;

double Evaluate(const ir::ExprGraph& graph, ExprId root, const LeafValues& leaves) {
  std::vector<double> value(root + 1, 0.0);
  for (ExprId id = 0; id <= root; ++id) {
    const ir::Node& node = graph.node(id);
    switch (node.op) {
      case Op::Constant: value[id] = node.value; break;
      case Op::Time: case Op::Parameter: case Op::Input: case Op::State: case Op::Algebraic: case Op::Derivative:
      case Op::Defined: {
        auto found = leaves.find({node.op, node.index});
        value[id] = found == leaves.end() ? std::nan("") : found->second;
        break;
      }
#include "compiler/ir/operation_cases.inc"
      {
        double operands[3] = {0, 0, 0};
        for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = value[node.operands[i]];
        value[id] = ir::Apply(node.op, operands[0], operands[1], operands[2]);
      }
    }
  }
  return value[root];
}

// d f / d (leaf at `key`) by Richardson-extrapolated central differences:
// error O(h^4), so a few 1e-10 at these points.
double CentralDifference(const ir::ExprGraph& graph, ExprId f, LeafValues at, std::pair<Op, std::uint32_t> key) {
  const double x = at.at(key);
  auto value = [&](double shifted) {
    at[key] = shifted;
    return Evaluate(graph, f, at);
  };
  auto central = [&](double h) { return (value(x + h) - value(x - h)) / (2 * h); };
  const double h = 1e-3 * std::max(1.0, std::fabs(x));
  return (4 * central(h / 2) - central(h)) / 3;
}

ExprId PartialOf(const std::vector<LeafPartial>& partials, ExprId leaf, Engine& engine) {
  for (const LeafPartial& partial : partials)
    if (partial.leaf == leaf) return partial.value;
  return engine.Zero();
}

class EngineTest : public ::testing::Test {
 protected:
  ExprId make(Op op, ExprId x, ExprId y = ir::kNoExpr, ExprId z = ir::kNoExpr) { return graph_.Make(op, x, y, z); }

  ir::ExprGraph graph_;
  Engine engine_{graph_};
  ExprId a_ = graph_.Leaf(Op::State, 0), b_ = graph_.Leaf(Op::State, 1);
};

// Every number-valued operation declared in ops.def, applied to expressions
// of a and b whose values stay inside every domain (a*b, a*a in (0, 1)).
std::vector<ExprId> EveryOperation(ir::ExprGraph& graph, ExprId a, ExprId b) {
  std::vector<ExprId> functions;
  for (std::size_t k = 0; k < ir::kOpCount; ++k) {
    auto op = static_cast<Op>(k);
    if (ir::IsLeaf(op) || ir::IsTruthValued(op)) continue;
    switch (ir::Arity(op)) {
      case 1: functions.push_back(graph.Make(op, graph.Make(Op::Mul, a, b))); break;
      case 2: functions.push_back(graph.Make(op, graph.Make(Op::Mul, a, a), b)); break;
      case 3:
        // ?: both ways round, so that each branch is taken at some point.
        functions.push_back(graph.Make(op, graph.Make(Op::Less, a, graph.Constant(0.5)), graph.Make(Op::Sin, a),
                                       graph.Make(Op::Mul, a, b)));
        break;
    }
  }
  functions.push_back(graph.Make(Op::Pow, a, graph.Constant(3)));
  functions.push_back(graph.Make(Op::Pow, a, graph.Constant(2)));
  functions.push_back(graph.Make(Op::Pow, a, graph.Constant(1)));
  functions.push_back(graph.Make(Op::Pow, graph.Constant(2), a));
  return functions;
}

TEST_F(EngineTest, ForwardAndReverseMatchCentralDifferencesForEveryOperation) {
  std::vector<ExprId> functions = EveryOperation(graph_, a_, b_);
  for (ExprId f : functions) {
    ExprId forward_a = engine_.Derivative(f, a_), forward_b = engine_.Derivative(f, b_);
    std::vector<LeafPartial> reverse = engine_.LeafPartials(f);
    for (double s0 : {0.3, 0.55, 0.75}) {
      LeafValues at{{{Op::State, 0}, s0}, {{Op::State, 1}, 0.9}};
      for (auto [leaf, forward, index] : {std::tuple{a_, forward_a, 0u}, std::tuple{b_, forward_b, 1u}}) {
        double expected = CentralDifference(graph_, f, at, {Op::State, index});
        double tolerance = 1e-9 * std::max(1.0, std::fabs(expected));
        std::string where = std::string(ir::OpName(graph_.node(f).op)) + " d/ds" + std::to_string(index) + " at " +
                            std::to_string(s0);
        EXPECT_NEAR(Evaluate(graph_, forward, at), expected, tolerance) << "forward " << where;
        EXPECT_NEAR(Evaluate(graph_, PartialOf(reverse, leaf, engine_), at), expected, tolerance) << "reverse " << where;
      }
    }
  }
}

TEST_F(EngineTest, EveryOperationWithARuleHasANonZeroDerivative) {
  // An operation declared Chain in ops.def whose rule were missing would give 0.
  for (ExprId f : EveryOperation(graph_, a_, b_)) {
    Op op = graph_.node(f).op;
    bool piecewise_constant = op == Op::Sign || op == Op::Floor || op == Op::Ceil;
    EXPECT_EQ(engine_.IsZero(engine_.Derivative(f, a_)), piecewise_constant) << ir::OpName(op);
    EXPECT_EQ(engine_.LeafPartials(f).empty(), piecewise_constant) << ir::OpName(op);
  }
}

TEST_F(EngineTest, DerivativeOfSinOfAProductIsItsClosedForm) {
  ExprId f = make(Op::Sin, make(Op::Mul, a_, b_));
  ExprId forward = engine_.Derivative(f, a_);
  ExprId reverse = PartialOf(engine_.LeafPartials(f), a_, engine_);
  for (auto [x, y] : {std::pair{0.0, 1.0}, std::pair{0.7, -2.5}, std::pair{3.0, 0.25}, std::pair{-1.5, 4.0}}) {
    LeafValues at{{{Op::State, 0}, x}, {{Op::State, 1}, y}};
    EXPECT_DOUBLE_EQ(Evaluate(graph_, forward, at), y * std::cos(x * y)) << x << ", " << y;
    EXPECT_DOUBLE_EQ(Evaluate(graph_, reverse, at), y * std::cos(x * y)) << x << ", " << y;
  }
}

TEST_F(EngineTest, ReverseModeGivesEveryLeafPartialInOnePass) {
  ExprId p = graph_.Leaf(Op::Parameter, 0), t = graph_.Time();
  // f = p*a*b + exp(t), df/da = p*b, df/db = p*a, df/dp = a*b, df/dt = exp(t)
  ExprId f = make(Op::Add, make(Op::Mul, make(Op::Mul, p, a_), b_), make(Op::Exp, t));
  std::vector<LeafPartial> partials = engine_.LeafPartials(f);
  ASSERT_EQ(partials.size(), 4u);
  for (std::size_t i = 1; i < partials.size(); ++i) EXPECT_LT(partials[i - 1].leaf, partials[i].leaf);
  LeafValues at{{{Op::State, 0}, 1.5}, {{Op::State, 1}, -2.0}, {{Op::Parameter, 0}, 3.0}, {{Op::Time, 0}, 0.5}};
  EXPECT_DOUBLE_EQ(Evaluate(graph_, PartialOf(partials, a_, engine_), at), 3.0 * -2.0);
  EXPECT_DOUBLE_EQ(Evaluate(graph_, PartialOf(partials, b_, engine_), at), 3.0 * 1.5);
  EXPECT_DOUBLE_EQ(Evaluate(graph_, PartialOf(partials, p, engine_), at), 1.5 * -2.0);
  EXPECT_DOUBLE_EQ(Evaluate(graph_, PartialOf(partials, t, engine_), at), std::exp(0.5));
}

TEST_F(EngineTest, LeavesReadOnlyByConditionsHaveNoPartial) {
  ExprId f = make(Op::Select, make(Op::Less, b_, graph_.Constant(0)), a_, make(Op::Neg, a_));
  std::vector<LeafPartial> partials = engine_.LeafPartials(f);
  ASSERT_EQ(partials.size(), 1u);
  EXPECT_EQ(partials[0].leaf, a_);
  EXPECT_TRUE(engine_.IsZero(engine_.Derivative(f, b_)));
}

TEST_F(EngineTest, DerivativeOfAnExpressionFreeOfTheLeafIsTheConstantZero) {
  EXPECT_TRUE(engine_.IsZero(engine_.Derivative(make(Op::Sin, b_), a_)));
  EXPECT_TRUE(engine_.LeafPartials(graph_.Constant(4)).empty());
}

TEST_F(EngineTest, TimeDerivativeOfThePendulumConstraint) {
  // x^2 + y^2 - L^2 = 0 with x, y states: d/dt = 2 x der(x) + 2 y der(y).
  ExprId length = graph_.Leaf(Op::Parameter, 0);
  ExprId two = graph_.Constant(2);
  ExprId constraint =
      make(Op::Sub, make(Op::Add, make(Op::Pow, a_, two), make(Op::Pow, b_, two)), make(Op::Pow, length, two));
  ExprId derivative = engine_.TimeDerivative(constraint, [](ExprId) { return ir::kNoExpr; });
  for (auto [x, y, dx, dy] : {std::tuple{0.6, -0.8, 1.5, 1.125}, std::tuple{-2.0, 0.5, -0.25, 3.0}}) {
    LeafValues at{{{Op::State, 0}, x},      {{Op::State, 1}, y},      {{Op::Parameter, 0}, 1.0},
                  {{Op::Derivative, 0}, dx}, {{Op::Derivative, 1}, dy}};
    EXPECT_DOUBLE_EQ(Evaluate(graph_, derivative, at), 2 * x * dx + 2 * y * dy);
  }
}

TEST_F(EngineTest, TimeDerivativeFollowsTimeAndTheCallersLeaves) {
  // d/dt (sin(t) * z + der(a)) with z algebraic, dz/dt the defined leaf 7 and
  // d der(a)/dt the defined leaf 8: cos(t) z + sin(t) z' + der(a)'.
  ExprId t = graph_.Time(), z = graph_.Leaf(Op::Algebraic, 0), da = graph_.Leaf(Op::Derivative, 0);
  ExprId z_rate = graph_.Leaf(Op::Defined, 7), da_rate = graph_.Leaf(Op::Defined, 8);
  ExprId f = make(Op::Add, make(Op::Mul, make(Op::Sin, t), z), da);
  std::vector<ExprId> asked;
  ExprId derivative = engine_.TimeDerivative(f, [&](ExprId leaf) {
    asked.push_back(leaf);
    return leaf == z ? z_rate : leaf == da ? da_rate : ir::kNoExpr;
  });
  EXPECT_EQ(asked.size(), 2u);
  LeafValues at{{{Op::Time, 0}, 0.4}, {{Op::Algebraic, 0}, 2.0}, {{Op::Derivative, 0}, 5.0},
                {{Op::Defined, 7}, -3.0}, {{Op::Defined, 8}, 0.75}};
  EXPECT_DOUBLE_EQ(Evaluate(graph_, derivative, at), std::cos(0.4) * 2.0 + std::sin(0.4) * -3.0 + 0.75);
  // Parameters and inputs are constant in time.
  ExprId held = make(Op::Mul, graph_.Leaf(Op::Parameter, 0), graph_.Leaf(Op::Input, 0));
  EXPECT_TRUE(engine_.IsZero(engine_.TimeDerivative(held, [](ExprId) { return ir::kNoExpr; })));
}

TEST_F(EngineTest, TangentIsTheDirectionalDerivative) {
  // f = a^2 b along (a', b') = (3, -1): 2ab a' + a^2 b'.
  ExprId f = make(Op::Mul, make(Op::Mul, a_, a_), b_);
  ExprId three = graph_.Constant(3), minus_one = graph_.Constant(-1);
  ExprId tangent = engine_.Tangent(f, [&](ExprId leaf) { return leaf == a_ ? three : minus_one; });
  LeafValues at{{{Op::State, 0}, 1.25}, {{Op::State, 1}, 0.5}};
  EXPECT_DOUBLE_EQ(Evaluate(graph_, tangent, at), 2 * 1.25 * 0.5 * 3 - 1.25 * 1.25);
}

TEST_F(EngineTest, SubstitutionReplacesLeavesAndFoldsConstants) {
  ExprId f = make(Op::Add, make(Op::Mul, graph_.Constant(3), a_), b_);
  ExprId two = graph_.Constant(2);
  ExprId replaced = engine_.Substitute(f, [&](ExprId leaf) { return leaf == a_ ? two : ir::kNoExpr; });
  EXPECT_DOUBLE_EQ(Evaluate(graph_, replaced, {{{Op::State, 0}, 100}, {{Op::State, 1}, 5}}), 3 * 2 + 5);
  ExprId zero = engine_.Zero();
  EXPECT_EQ(engine_.Substitute(f, [&](ExprId leaf) { return leaf == b_ ? zero : ir::kNoExpr; }),
            make(Op::Mul, graph_.Constant(3), a_));
}

TEST_F(EngineTest, SimplifierDropsStructuralZerosAndOnes) {
  ExprId zero = engine_.Zero(), one = engine_.One(), minus_one = graph_.Constant(-1);
  EXPECT_EQ(engine_.Add(a_, zero), a_);
  EXPECT_EQ(engine_.Mul(zero, a_), zero);
  EXPECT_EQ(engine_.Mul(one, a_), a_);
  EXPECT_EQ(engine_.Mul(minus_one, a_), make(Op::Neg, a_));
  EXPECT_EQ(engine_.Div(zero, a_), zero);
  EXPECT_EQ(engine_.Div(a_, one), a_);
  EXPECT_EQ(engine_.Neg(make(Op::Neg, a_)), a_);
  EXPECT_EQ(engine_.Add(a_, make(Op::Neg, b_)), make(Op::Sub, a_, b_));
  EXPECT_EQ(engine_.Sub(zero, a_), make(Op::Neg, a_));
  EXPECT_EQ(engine_.Select(make(Op::Less, a_, b_), b_, b_), b_);
}

TEST_F(EngineTest, LoopMatrixIsIdentityMinusTheJacobianOverWhatEachRowReads) {
  // z0 = k z1 + 1, z1 = sin(z0), z2 = 4 (reads no member: its diagonal only).
  ExprId k = graph_.Leaf(Op::Parameter, 0);
  ExprId z0 = graph_.Leaf(Op::Defined, 0), z1 = graph_.Leaf(Op::Defined, 1), z2 = graph_.Leaf(Op::Derivative, 0);
  std::vector<ExprId> rhs{make(Op::Add, make(Op::Mul, k, z1), graph_.Constant(1)), make(Op::Sin, z0),
                          graph_.Constant(4)};
  std::vector<ExprId> members{z0, z1, z2};
  std::vector<MatrixEntry> entries = IdentityMinusJacobian(engine_, rhs, members);
  LeafValues at{{{Op::Parameter, 0}, 2.5}, {{Op::Defined, 0}, 0.3}, {{Op::Defined, 1}, -0.4}};
  std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> expected{
      {0, 0, 1.0}, {0, 1, -2.5}, {1, 0, -std::cos(0.3)}, {1, 1, 1.0}, {2, 2, 1.0}};
  ASSERT_EQ(entries.size(), expected.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].row, std::get<0>(expected[i])) << i;
    EXPECT_EQ(entries[i].col, std::get<1>(expected[i])) << i;
    EXPECT_DOUBLE_EQ(Evaluate(graph_, entries[i].value, at), std::get<2>(expected[i])) << i;
  }
}

}  // namespace
}  // namespace cdpm::symbolic
