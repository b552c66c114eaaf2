#include "compiler/symbolic/derivative_rules.h"

#include <numbers>
#include <string_view>

#include "cdpm/check.h"

namespace cdpm::symbolic {

using ir::ExprId;
using ir::Op;

namespace {

enum class Derivative : bool { None, Chain };

constexpr Derivative kDerivative[] = {
#define CDPM_IR_LEAF(name, spelling) Derivative::None,
#define CDPM_IR_OP(name, arity, spelling, result, derivative, builtin, min_arguments, max_arguments) \
  Derivative::derivative,
#include "compiler/ir/ops.def"
#undef CDPM_IR_LEAF
#undef CDPM_IR_OP
};

}  // namespace

bool CarriesDerivative(Op op, int operand) {
  if (kDerivative[static_cast<std::size_t>(op)] == Derivative::None) return false;
  return !(op == Op::Select && operand == 0);
}

ExprId ChainRule(Simplifier& s, ExprId id, int operand, ExprId seed) {
  const ir::Node node = s.graph().node(id);
  const ExprId x = node.operands[0], y = node.operands[1];
  const bool first = operand == 0;
  auto times = [&](ExprId partial) { return s.Mul(seed, partial); };
  auto square = [&](ExprId value) { return s.Mul(value, value); };
  switch (node.op) {
    case Op::Add: return seed;
    case Op::Sub: return first ? seed : s.Neg(seed);
    case Op::Mul: return times(first ? y : x);
    case Op::Div: return first ? s.Div(seed, y) : s.Neg(s.Div(times(id), y));
    case Op::Neg: return s.Neg(seed);
    case Op::NoEvent: return seed;
    case Op::Pow: {
      const ir::Node& exponent = s.graph().node(y);
      if (!first) return times(s.Mul(id, s.Make(Op::Log, x)));
      if (exponent.op != Op::Constant) return times(s.Mul(y, s.Make(Op::Pow, x, s.Sub(y, s.One()))));
      double b = exponent.value;
      if (b == 1.0) return seed;
      ExprId power = b == 2.0 ? x : s.Make(Op::Pow, x, s.Number(b - 1.0));
      return times(s.Mul(s.Number(b), power));
    }
    case Op::Select:
      return operand == 1 ? s.Select(x, seed, s.Zero()) : s.Select(x, s.Zero(), seed);
    case Op::Sin: return times(s.Make(Op::Cos, x));
    case Op::Cos: return s.Neg(times(s.Make(Op::Sin, x)));
    case Op::Tan: return times(s.Add(s.One(), square(id)));
    case Op::Asin: return s.Div(seed, s.Make(Op::Sqrt, s.Sub(s.One(), square(x))));
    case Op::Acos: return s.Neg(s.Div(seed, s.Make(Op::Sqrt, s.Sub(s.One(), square(x)))));
    case Op::Atan: return s.Div(seed, s.Add(s.One(), square(x)));
    case Op::Sinh: return times(s.Make(Op::Cosh, x));
    case Op::Cosh: return times(s.Make(Op::Sinh, x));
    case Op::Tanh: return times(s.Sub(s.One(), square(id)));
    case Op::Exp: return times(id);
    case Op::Log: return s.Div(seed, x);
    case Op::Log10: return s.Div(seed, s.Mul(x, s.Number(std::numbers::ln10)));
    case Op::Log2: return s.Div(seed, s.Mul(x, s.Number(std::numbers::ln2)));
    case Op::Sqrt: return s.Div(seed, s.Mul(s.Number(2.0), id));
    case Op::Cbrt: return s.Div(seed, s.Mul(s.Number(3.0), square(id)));
    case Op::Abs: return times(s.Make(Op::Sign, x));
    case Op::Atan2: {
      ExprId norm = s.Add(square(x), square(y));
      return first ? s.Div(times(y), norm) : s.Neg(s.Div(times(x), norm));
    }
    case Op::Hypot: return s.Div(times(first ? x : y), id);
    case Op::Min: case Op::Max: {
      // Apply() picks y when (y < x) for min and (y > x) for max.
      ExprId picks_y = s.Make(node.op == Op::Min ? Op::Less : Op::Greater, y, x);
      return first ? s.Select(picks_y, s.Zero(), seed) : s.Select(picks_y, seed, s.Zero());
    }
    // fmod(x, y) = x - trunc(x / y) * y, and trunc(x / y) = (x - fmod(x, y)) / y.
    case Op::Fmod: return first ? seed : s.Neg(times(s.Div(s.Sub(x, id), y)));
    case Op::Less: case Op::LessEqual: case Op::Greater: case Op::GreaterEqual: case Op::Equal: case Op::NotEqual:
    case Op::And: case Op::Or: case Op::Not: case Op::Sign: case Op::Floor: case Op::Ceil:
      CDPM_UNREACHABLE("operations without a derivative (ops.def: None) never reach ChainRule");
    case Op::Constant: case Op::Time: case Op::Parameter: case Op::Input: case Op::State: case Op::Algebraic:
    case Op::Derivative: case Op::Defined:
      CDPM_UNREACHABLE("leaves are the end of a derivative walk, never an operation in it");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

}  // namespace cdpm::symbolic
