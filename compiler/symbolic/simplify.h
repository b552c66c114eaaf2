#pragma once

// Constructors that drop structural zeros and ones. The one contract for
// every expression the symbolic library builds:
//
// They are used for derivative expressions and for the algebraic
// reformulations built from them (a loop's matrix, its right-hand side with
// the members at zero, Cramer's rule, a residual `x - rhs`), never to rewrite
// the model's own equations, whose IEEE results stay exactly as written.
//
// Documented deviations: x*0, 0*x and 0/x give 0 even when x is NaN or
// infinite (a zero partial means "does not depend", not "multiply by zero"),
// and x+0 and -0 give x and 0, so a -0 result may come out as +0 or the
// reverse. Every other rule (a + -b as a - b, -1 * a as -a, - -a as a,
// c ? a : a as a) is exact.

#include "compiler/ir/expr_graph.h"

namespace cdpm::symbolic {

class Simplifier {
 public:
  explicit Simplifier(ir::ExprGraph& graph) : graph_(graph) {}

  ir::ExprId Zero() { return graph_.Constant(0.0); }
  ir::ExprId One() { return graph_.Constant(1.0); }
  ir::ExprId Number(double value) { return graph_.Constant(value); }
  bool IsZero(ir::ExprId id) const { return IsValue(id, 0.0); }
  bool IsOne(ir::ExprId id) const { return IsValue(id, 1.0); }

  ir::ExprId Add(ir::ExprId a, ir::ExprId b);
  ir::ExprId Sub(ir::ExprId a, ir::ExprId b);
  ir::ExprId Mul(ir::ExprId a, ir::ExprId b);
  ir::ExprId Div(ir::ExprId a, ir::ExprId b);
  ir::ExprId Neg(ir::ExprId a);
  ir::ExprId Select(ir::ExprId condition, ir::ExprId if_true, ir::ExprId if_false);
  // Any operation, with the rules above for those that have them.
  ir::ExprId Make(ir::Op op, ir::ExprId a, ir::ExprId b = ir::kNoExpr, ir::ExprId c = ir::kNoExpr);

  ir::ExprGraph& graph() { return graph_; }
  const ir::ExprGraph& graph() const { return graph_; }

 private:
  bool IsValue(ir::ExprId id, double value) const {
    const ir::Node& node = graph_.node(id);
    return node.op == ir::Op::Constant && node.value == value;
  }
  ir::ExprGraph& graph_;
};

}  // namespace cdpm::symbolic
