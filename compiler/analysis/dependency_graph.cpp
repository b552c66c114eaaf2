#include "compiler/analysis/dependency_graph.h"

#include <algorithm>

#include "compiler/ir/expression_walk.h"

namespace cdpm::analysis {

bool DependencyGraph::Reads(std::uint32_t from, std::uint32_t to) const {
  auto begin = targets.begin() + offsets[from];
  auto end = targets.begin() + offsets[from + 1];
  return std::binary_search(begin, end, to);
}

std::uint32_t NodeOfLeaf(const DependencyGraph& graph, const ir::Node& leaf) {
  if (leaf.op == ir::Op::Derivative) return leaf.index;
  if (leaf.op == ir::Op::Defined) return graph.state_count + leaf.index;
  return UINT32_MAX;
}

namespace {

bool DefinesNode(const ir::Equation& equation, bool derivatives_are_nodes) {
  if (equation.form == ir::EquationForm::Definition) return true;
  return derivatives_are_nodes && equation.form == ir::EquationForm::Derivative;
}

}  // namespace

DependencyGraph BuildDependencyGraph(const ir::ResolvedModel& model, bool derivatives_are_nodes) {
  DependencyGraph graph;
  graph.state_count = static_cast<std::uint32_t>(model.states.size());
  graph.node_count = graph.state_count + static_cast<std::uint32_t>(model.defined.size());
  graph.equation.assign(graph.node_count, kNoEquation);
  for (std::uint32_t e = 0; e < model.equations.size(); ++e) {
    const ir::Equation& equation = model.equations[e];
    if (!DefinesNode(equation, derivatives_are_nodes)) continue;
    NodeRef ref{equation.form == ir::EquationForm::Derivative ? NodeRef::Kind::Derivative : NodeRef::Kind::Defined,
                equation.target};
    graph.equation[graph.NodeOf(ref)] = e;
  }

  graph.offsets.assign(graph.node_count + 1, 0);
  ir::ExprVisitedSet visited;
  std::vector<ir::ExprId> reachable;
  for (std::uint32_t node = 0; node < graph.node_count; ++node) {
    graph.offsets[node] = static_cast<std::uint32_t>(graph.targets.size());
    if (graph.equation[node] == kNoEquation) continue;
    ir::ReachableNodes(model.graph, model.equations[graph.equation[node]].rhs, visited, reachable);
    for (ir::ExprId id : reachable) {
      const ir::Node& leaf = model.graph.node(id);
      std::uint32_t target = NodeOfLeaf(graph, leaf);
      if (target == UINT32_MAX || graph.equation[target] == kNoEquation) continue;
      graph.targets.push_back(target);
    }
    std::sort(graph.targets.begin() + graph.offsets[node], graph.targets.end());
  }
  graph.offsets[graph.node_count] = static_cast<std::uint32_t>(graph.targets.size());
  return graph;
}

}  // namespace cdpm::analysis
