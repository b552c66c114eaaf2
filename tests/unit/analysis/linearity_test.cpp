// The affinity test behind each loop's `linear` flag.

#include <gtest/gtest.h>

#include "compiler/analysis/linearity.h"

namespace cdpm::analysis {
namespace {

using ir::ExprId;
using ir::Op;

class Affinity : public ::testing::Test {
 protected:
  bool IsAffine(ExprId root) {
    return test_.IsAffine(graph_, root, [](const ir::Node& leaf) { return leaf.op == Op::Derivative; });
  }
  ExprId make(Op op, ExprId a, ExprId b = ir::kNoExpr, ExprId c = ir::kNoExpr) { return graph_.Make(op, a, b, c); }

  ir::ExprGraph graph_;
  AffinityTest test_;
  ExprId m0_ = graph_.Leaf(Op::Derivative, 0), m1_ = graph_.Leaf(Op::Derivative, 1);
  ExprId s_ = graph_.Leaf(Op::State, 0), k_ = graph_.Leaf(Op::Parameter, 0);
};

TEST_F(Affinity, AffinePositionsKeepALoopLinear) {
  ExprId coefficient = make(Op::Sin, make(Op::Mul, s_, k_));  // nonlinear, but free of members
  EXPECT_TRUE(IsAffine(make(Op::Add, make(Op::Mul, coefficient, m0_), make(Op::Neg, m1_))));
  EXPECT_TRUE(IsAffine(make(Op::Div, make(Op::Sub, m0_, m1_), make(Op::Cos, s_))));
  EXPECT_TRUE(IsAffine(make(Op::Select, make(Op::Less, s_, k_), m0_, make(Op::Mul, k_, m1_))));
  EXPECT_TRUE(IsAffine(make(Op::Exp, s_)));
}

TEST_F(Affinity, NonlinearPositionsMakeItNonlinear) {
  EXPECT_FALSE(IsAffine(make(Op::Mul, m0_, m1_)));
  EXPECT_FALSE(IsAffine(make(Op::Mul, m0_, m0_)));
  EXPECT_FALSE(IsAffine(make(Op::Sin, m0_)));
  EXPECT_FALSE(IsAffine(make(Op::Div, s_, m0_)));
  EXPECT_FALSE(IsAffine(make(Op::Pow, m0_, graph_.Constant(2))));
  EXPECT_FALSE(IsAffine(make(Op::Select, make(Op::Less, m0_, k_), s_, k_)));
  EXPECT_FALSE(IsAffine(make(Op::Abs, m1_)));
  EXPECT_FALSE(IsAffine(make(Op::Max, m0_, s_)));
}

}  // namespace
}  // namespace cdpm::analysis
