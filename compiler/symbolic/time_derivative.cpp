#include "compiler/symbolic/differentiate.h"

#include "cdpm/check.h"

namespace cdpm::symbolic {

using ir::ExprId;
using ir::Op;

ExprId Engine::TimeDerivative(ExprId root, const std::function<ExprId(ExprId leaf)>& derivative_of) {
  ExprId one = One();
  return Tangent(root, [&](ExprId id) -> ExprId {
    const ir::Node& leaf = graph().node(id);
    switch (leaf.op) {
      case Op::Time: return one;
      case Op::State: return graph().Leaf(Op::Derivative, leaf.index);
      case Op::Derivative: case Op::Algebraic: case Op::Defined: {
        ExprId derivative = derivative_of(id);
        CDPM_CHECK(derivative != ir::kNoExpr, "every derivative, algebraic and defined leaf has a time derivative");
        return derivative;
      }
      case Op::Constant: case Op::Parameter: case Op::Input: return ir::kNoExpr;
#include "compiler/ir/operation_cases.inc"
        CDPM_UNREACHABLE("a forward walk asks for the tangents of leaves only");
    }
    CDPM_UNREACHABLE("an ir::Op out of range");
  });
}

}  // namespace cdpm::symbolic
