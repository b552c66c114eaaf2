#include "compiler/symbolic/differentiate.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "compiler/symbolic/derivative_rules.h"

namespace cdpm::symbolic {

using ir::ExprId;
using ir::Node;
using ir::Op;

template <typename TangentOf>
ExprId Engine::Forward(ExprId root, TangentOf tangent_of) {
  ir::ReachableNodes(graph(), root, visited_, order_);
  if (root == ir::kNoExpr) return Zero();
  // Indexed by the walked ids only, each written before it is read; ids the
  // derivatives create are never looked up.
  if (memo_.size() < graph().size()) memo_.resize(graph().size(), ir::kNoExpr);
  std::vector<ExprId>& tangent = memo_;
  for (ExprId id : order_) {
    const Node node = graph().node(id);
    if (ir::IsLeaf(node.op)) {
      ExprId value = node.op == Op::Constant ? ir::kNoExpr : tangent_of(id);
      tangent[id] = value == ir::kNoExpr ? Zero() : value;
      continue;
    }
    ExprId sum = Zero();
    for (int i = 0; i < ir::Arity(node.op); ++i) {
      ExprId operand_tangent = tangent[node.operands[i]];
      if (CarriesDerivative(node.op, i) && !IsZero(operand_tangent))
        sum = Add(sum, ChainRule(*this, id, i, operand_tangent));
    }
    tangent[id] = sum;
  }
  return tangent[root];
}

ExprId Engine::Derivative(ExprId root, ExprId leaf) {
  ExprId one = One();
  return Forward(root, [&](ExprId id) { return id == leaf ? one : ir::kNoExpr; });
}

ExprId Engine::Tangent(ExprId root, const std::function<ExprId(ExprId leaf)>& tangent_of) {
  return Forward(root, tangent_of);
}

namespace {

// The nodes whose values can carry a derivative, users before their
// operands: conditions are skipped.
std::vector<ExprId> DifferentiableNodes(const ir::ExprGraph& graph, ExprId root) {
  std::vector<ExprId> found;
  std::unordered_set<ExprId> seen;
  std::vector<ExprId> pending{root};
  while (!pending.empty()) {
    ExprId id = pending.back();
    pending.pop_back();
    const Node& node = graph.node(id);
    if (ir::IsTruthValued(node.op) || !seen.insert(id).second) continue;
    found.push_back(id);
    for (int i = 0; i < ir::Arity(node.op); ++i)
      if (CarriesDerivative(node.op, i)) pending.push_back(node.operands[i]);
  }
  std::sort(found.begin(), found.end(), std::greater<>());  // operands have smaller ids than their users
  return found;
}

}  // namespace

std::vector<LeafPartial> Engine::LeafPartials(ExprId root) {
  std::unordered_map<ExprId, ExprId> adjoint;
  auto accumulate = [&](ExprId id, ExprId contribution) {
    if (IsZero(contribution)) return;
    auto [it, inserted] = adjoint.try_emplace(id, contribution);
    if (!inserted) it->second = Add(it->second, contribution);
  };
  adjoint[root] = One();
  std::vector<LeafPartial> partials;
  for (ExprId id : DifferentiableNodes(graph(), root)) {
    auto found = adjoint.find(id);
    if (found == adjoint.end()) continue;
    const ExprId value = found->second;
    const Node node = graph().node(id);
    if (node.op == Op::Constant) continue;
    if (ir::IsLeaf(node.op)) {
      if (!IsZero(value)) partials.push_back({id, value});
      continue;
    }
    for (int i = 0; i < ir::Arity(node.op); ++i) {
      ExprId operand = node.operands[i];
      if (CarriesDerivative(node.op, i) && !graph().IsConstant(operand)) accumulate(operand, ChainRule(*this, id, i, value));
    }
  }
  std::sort(partials.begin(), partials.end(), [](const LeafPartial& a, const LeafPartial& b) { return a.leaf < b.leaf; });
  return partials;
}

}  // namespace cdpm::symbolic
