#include "compiler/symbolic/differentiate.h"

namespace cdpm::symbolic {

using ir::ExprId;

ExprId Engine::Substitute(ExprId root, const std::function<ExprId(ExprId leaf)>& replacement) {
  ir::ReachableNodes(graph(), root, visited_, order_);
  if (root == ir::kNoExpr) return root;
  if (memo_.size() < graph().size()) memo_.resize(graph().size(), ir::kNoExpr);
  std::vector<ExprId>& image = memo_;
  for (ExprId id : order_) {
    const ir::Node node = graph().node(id);
    if (ir::IsLeaf(node.op)) {
      ExprId replaced = replacement(id);
      image[id] = replaced == ir::kNoExpr ? id : replaced;
      continue;
    }
    ExprId operands[3] = {ir::kNoExpr, ir::kNoExpr, ir::kNoExpr};
    bool changed = false;
    for (int i = 0; i < ir::Arity(node.op); ++i) {
      operands[i] = image[node.operands[i]];
      changed = changed || operands[i] != node.operands[i];
    }
    image[id] = changed ? Make(node.op, operands[0], operands[1], operands[2]) : id;
  }
  return image[root];
}

}  // namespace cdpm::symbolic
