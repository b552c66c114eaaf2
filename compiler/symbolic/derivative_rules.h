#pragma once

// The derivative rule of every operation, used by forward and reverse mode
// alike: ChainRule(node, i, seed) is seed * d node / d operand i, built so
// that the seed comes first in every product. Forward mode sums it over the
// operands with their tangents as seeds; reverse mode pushes the node's
// adjoint through it to each operand. Piecewise operations (abs, min, max,
// fmod, ?:) take the derivative of the branch active at the point; sign,
// floor, ceil and truth values have none (compiler/ir/ops.def: Derivative None).

#include "compiler/symbolic/simplify.h"

namespace cdpm::symbolic {

// Whether d node / d operand i can be non-zero (false for a ?:'s condition,
// every operand of an operation whose Derivative is None, and leaves).
bool CarriesDerivative(ir::Op op, int operand);

// `id` is an operation node and `operand` one for which CarriesDerivative holds.
ir::ExprId ChainRule(Simplifier& s, ir::ExprId id, int operand, ir::ExprId seed);

}  // namespace cdpm::symbolic
