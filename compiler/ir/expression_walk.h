#pragma once

// Visiting the part of an expression DAG reachable from a root, each shared
// subexpression once, without recursion.

#include <cstdint>
#include <vector>

#include "compiler/ir/expr_graph.h"

namespace cdpm::ir {

// A visited set over ExprIds that is cleared in O(1) between walks, so that
// many small walks over one large graph cost what they visit.
class ExprVisitedSet {
 public:
  void Reset(std::size_t graph_size);
  // True the first time `id` is seen since the last Reset.
  bool Insert(ExprId id);

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t epoch_ = 0;
};

// Every node reachable from `root`, in ascending id order. Hash-consing gives
// operands smaller ids than their users, so this is an evaluation order.
void ReachableNodes(const ExprGraph& graph, ExprId root, ExprVisitedSet& visited,
                    std::vector<ExprId>& out);

}  // namespace cdpm::ir
