#include "compiler/analysis/linearity.h"

#include <algorithm>

#include "cdpm/check.h"

namespace cdpm::analysis {

AffinityTest::Degree AffinityTest::Combine(const ir::Node& node) const {
  auto degree = [&](int i) { return degree_[node.operands[i]]; };
  switch (node.op) {
    case ir::Op::Add:
    case ir::Op::Sub:
      return std::max(degree(0), degree(1));
    case ir::Op::Neg:
    case ir::Op::NoEvent:
      return degree(0);
    case ir::Op::Mul:
      if (degree(0) == Degree::Free) return degree(1);
      if (degree(1) == Degree::Free) return degree(0);
      return Degree::Nonlinear;
    case ir::Op::Div:
      return degree(1) == Degree::Free ? degree(0) : Degree::Nonlinear;
    case ir::Op::Select:
      return degree(0) == Degree::Free ? std::max(degree(1), degree(2)) : Degree::Nonlinear;
    // Affine only where no operand depends on the unknowns.
    case ir::Op::Pow: case ir::Op::Less: case ir::Op::LessEqual: case ir::Op::Greater: case ir::Op::GreaterEqual:
    case ir::Op::Equal: case ir::Op::NotEqual: case ir::Op::And: case ir::Op::Or: case ir::Op::Not:
    case ir::Op::Sin: case ir::Op::Cos: case ir::Op::Tan: case ir::Op::Asin: case ir::Op::Acos: case ir::Op::Atan:
    case ir::Op::Sinh: case ir::Op::Cosh: case ir::Op::Tanh: case ir::Op::Exp: case ir::Op::Log: case ir::Op::Log10:
    case ir::Op::Log2: case ir::Op::Sqrt: case ir::Op::Cbrt: case ir::Op::Abs: case ir::Op::Sign: case ir::Op::Floor:
    case ir::Op::Ceil: case ir::Op::Atan2: case ir::Op::Hypot: case ir::Op::Min: case ir::Op::Max: case ir::Op::Fmod: {
      for (int i = 0; i < ir::Arity(node.op); ++i) {
        if (degree(i) != Degree::Free) return Degree::Nonlinear;
      }
      return Degree::Free;
    }
    case ir::Op::Constant: case ir::Op::Time: case ir::Op::Parameter: case ir::Op::Input: case ir::Op::State:
    case ir::Op::Algebraic: case ir::Op::Derivative: case ir::Op::Defined:
      CDPM_UNREACHABLE("IsAffine gives leaves their degree itself");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

}  // namespace cdpm::analysis
