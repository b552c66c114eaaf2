#include "compiler/symbolic/simplify.h"

#include "cdpm/check.h"

namespace cdpm::symbolic {

using ir::ExprId;
using ir::Op;

ExprId Simplifier::Add(ExprId a, ExprId b) {
  if (IsZero(a)) return b;
  if (IsZero(b)) return a;
  if (graph_.node(b).op == Op::Neg) return graph_.Make(Op::Sub, a, graph_.node(b).operands[0]);
  return graph_.Make(Op::Add, a, b);
}

ExprId Simplifier::Sub(ExprId a, ExprId b) {
  if (IsZero(b)) return a;
  if (IsZero(a)) return Neg(b);
  return graph_.Make(Op::Sub, a, b);
}

ExprId Simplifier::Mul(ExprId a, ExprId b) {
  if (IsZero(a) || IsZero(b)) return Zero();
  if (IsOne(a)) return b;
  if (IsOne(b)) return a;
  if (IsValue(a, -1.0)) return Neg(b);
  if (IsValue(b, -1.0)) return Neg(a);
  return graph_.Make(Op::Mul, a, b);
}

ExprId Simplifier::Div(ExprId a, ExprId b) {
  if (IsZero(a)) return Zero();
  if (IsOne(b)) return a;
  return graph_.Make(Op::Div, a, b);
}

ExprId Simplifier::Neg(ExprId a) {
  if (IsZero(a)) return Zero();
  const ir::Node& node = graph_.node(a);
  if (node.op == Op::Neg) return node.operands[0];
  return graph_.Make(Op::Neg, a);
}

ExprId Simplifier::Select(ExprId condition, ExprId if_true, ExprId if_false) {
  if (if_true == if_false) return if_true;
  return graph_.Make(Op::Select, condition, if_true, if_false);
}

ExprId Simplifier::Make(Op op, ExprId a, ExprId b, ExprId c) {
  switch (op) {
    case Op::Add: return Add(a, b);
    case Op::Sub: return Sub(a, b);
    case Op::Mul: return Mul(a, b);
    case Op::Div: return Div(a, b);
    case Op::Neg: return Neg(a);
    case Op::Select: return Select(a, b, c);
    case Op::Pow: case Op::Less: case Op::LessEqual: case Op::Greater: case Op::GreaterEqual: case Op::Equal:
    case Op::NotEqual: case Op::And: case Op::Or: case Op::Not: case Op::Sin: case Op::Cos: case Op::Tan:
    case Op::Asin: case Op::Acos: case Op::Atan: case Op::Sinh: case Op::Cosh: case Op::Tanh: case Op::Exp:
    case Op::Log: case Op::Log10: case Op::Log2: case Op::Sqrt: case Op::Cbrt: case Op::Abs: case Op::Sign:
    case Op::Floor: case Op::Ceil: case Op::Atan2: case Op::Hypot: case Op::Min: case Op::Max: case Op::Fmod:
    case Op::NoEvent:
      return graph_.Make(op, a, b, c);
    case Op::Constant: case Op::Time: case Op::Parameter: case Op::Input: case Op::State: case Op::Algebraic:
    case Op::Derivative: case Op::Defined:
      CDPM_UNREACHABLE("leaves are made by ExprGraph::Constant and ExprGraph::Leaf");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

}  // namespace cdpm::symbolic
