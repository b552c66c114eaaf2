#pragma once

// Whether an expression is affine in a set of unknowns, decided on the
// expression graph: the unknowns may be added, subtracted, negated, multiplied
// by or divided by factors free of them, and chosen between by `?:` whose
// condition is free of them; nothing else.

#include <vector>

#include "compiler/ir/expression_walk.h"
#include "compiler/ir/expr_graph.h"

namespace cdpm::analysis {

class AffinityTest {
 public:
  // `is_unknown(leaf)` says whether a leaf node is one of the unknowns.
  template <typename IsUnknown>
  bool IsAffine(const ir::ExprGraph& graph, ir::ExprId root, IsUnknown is_unknown);

 private:
  enum class Degree : std::uint8_t { Free, Affine, Nonlinear };
  Degree Combine(const ir::Node& node) const;

  ir::ExprVisitedSet visited_;
  std::vector<ir::ExprId> order_;
  std::vector<Degree> degree_;  // by ExprId, valid for the ids of the current walk
};

template <typename IsUnknown>
bool AffinityTest::IsAffine(const ir::ExprGraph& graph, ir::ExprId root, IsUnknown is_unknown) {
  if (root == ir::kNoExpr) return true;
  ir::ReachableNodes(graph, root, visited_, order_);
  if (degree_.size() < graph.size()) degree_.resize(graph.size(), Degree::Free);
  for (ir::ExprId id : order_) {
    const ir::Node& node = graph.node(id);
    if (ir::IsLeaf(node.op)) {
      degree_[id] = is_unknown(node) ? Degree::Affine : Degree::Free;
    } else {
      degree_[id] = Combine(node);
    }
  }
  return degree_[root] != Degree::Nonlinear;
}

}  // namespace cdpm::analysis
