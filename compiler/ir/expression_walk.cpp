#include "compiler/ir/expression_walk.h"

#include <algorithm>

namespace cdpm::ir {

void ExprVisitedSet::Reset(std::size_t graph_size) {
  if (stamp_.size() < graph_size) stamp_.resize(graph_size, 0);
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 1;
  }
}

bool ExprVisitedSet::Insert(ExprId id) {
  if (stamp_[id] == epoch_) return false;
  stamp_[id] = epoch_;
  return true;
}

void ReachableNodes(const ExprGraph& graph, ExprId root, ExprVisitedSet& visited,
                    std::vector<ExprId>& out) {
  out.clear();
  visited.Reset(graph.size());
  if (root == kNoExpr) return;
  std::vector<ExprId> pending{root};
  visited.Insert(root);
  while (!pending.empty()) {
    ExprId id = pending.back();
    pending.pop_back();
    out.push_back(id);
    const Node& node = graph.node(id);
    for (int i = 0; i < Arity(node.op); ++i) {
      ExprId operand = node.operands[i];
      if (visited.Insert(operand)) pending.push_back(operand);
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace cdpm::ir
