#include "compiler/analysis/dae_ode_form.h"

#include <algorithm>

#include "cdpm/check.h"
#include "compiler/analysis/dependency_graph.h"
#include "compiler/analysis/linearity.h"
#include "compiler/analysis/matching.h"
#include "compiler/analysis/strongly_connected.h"
#include "compiler/ir/expression_walk.h"
#include "compiler/symbolic/simplify.h"

namespace cdpm::analysis {
namespace {

// The leading unknowns, numbered: the states' derivatives, then the
// algebraics, then the defined values.
class LeadingUnknowns {
 public:
  explicit LeadingUnknowns(const ir::ResolvedModel& model)
      : states_(static_cast<std::uint32_t>(model.states.size())),
        algebraics_(static_cast<std::uint32_t>(model.algebraics.size())),
        defined_(static_cast<std::uint32_t>(model.defined.size())) {}

  std::uint32_t count() const { return states_ + algebraics_ + defined_; }

  // The unknown a leaf reads, or UINT32_MAX for a known value.
  std::uint32_t OfLeaf(const ir::Node& leaf) const {
    switch (leaf.op) {
      case ir::Op::Derivative: return leaf.index;
      case ir::Op::Algebraic: return states_ + leaf.index;
      case ir::Op::Defined: return states_ + algebraics_ + leaf.index;
      case ir::Op::Constant: case ir::Op::Time: case ir::Op::Parameter: case ir::Op::Input: case ir::Op::State:
#include "compiler/ir/operation_cases.inc"
        return UINT32_MAX;
    }
    return UINT32_MAX;
  }

  // The unknown an explicit equation defines, or UINT32_MAX for a residual equation.
  std::uint32_t TargetOf(const ir::Equation& equation) const {
    switch (equation.form) {
      case ir::EquationForm::Derivative: return equation.target;
      case ir::EquationForm::Definition: return states_ + algebraics_ + equation.target;
      case ir::EquationForm::Residual: return UINT32_MAX;
    }
    return UINT32_MAX;
  }

  NodeRef RefOf(std::uint32_t unknown) const {
    if (unknown < states_) return {NodeRef::Kind::Derivative, unknown};
    if (unknown < states_ + algebraics_) return {NodeRef::Kind::Algebraic, unknown - states_};
    return {NodeRef::Kind::Defined, unknown - states_ - algebraics_};
  }

 private:
  std::uint32_t states_, algebraics_, defined_;
};

// The equation as F = 0.
ir::ExprId ResidualOf(symbolic::Simplifier& simplify, const ir::Equation& equation) {
  ir::ExprGraph& graph = simplify.graph();
  switch (equation.form) {
    case ir::EquationForm::Derivative: return simplify.Sub(graph.Leaf(ir::Op::Derivative, equation.target), equation.rhs);
    case ir::EquationForm::Definition: return simplify.Sub(graph.Leaf(ir::Op::Defined, equation.target), equation.rhs);
    case ir::EquationForm::Residual: return equation.rhs;
  }
  return equation.rhs;
}

}  // namespace

std::vector<EvaluationBlock> DaeOdeBlocks(ir::ResolvedModel& model) {
  const LeadingUnknowns unknowns(model);
  const auto equation_count = static_cast<std::uint32_t>(model.equations.size());
  CDPM_CHECK(equation_count == unknowns.count(), "a regular DAE has one equation per leading unknown");

  // Which leading unknowns each equation involves (an explicit one its target
  // and what its right-hand side reads): the bipartite graph.
  symbolic::Simplifier simplify(model.graph);
  std::vector<ir::ExprId> residuals(equation_count);
  std::vector<bool> reads_own_target(equation_count, false);
  BipartiteGraph bipartite;
  bipartite.left_count = equation_count;
  bipartite.right_count = unknowns.count();
  ir::ExprVisitedSet visited;
  std::vector<ir::ExprId> reachable;
  for (std::uint32_t e = 0; e < equation_count; ++e) {
    const ir::Equation& equation = model.equations[e];
    residuals[e] = ResidualOf(simplify, equation);
    const std::uint32_t target = unknowns.TargetOf(equation);
    const auto first = static_cast<std::ptrdiff_t>(bipartite.adjacent.size());
    if (target != UINT32_MAX) bipartite.adjacent.push_back(target);
    ir::ReachableNodes(model.graph, equation.rhs, visited, reachable);
    for (ir::ExprId id : reachable) {
      std::uint32_t unknown = unknowns.OfLeaf(model.graph.node(id));
      if (unknown == UINT32_MAX) continue;
      reads_own_target[e] = reads_own_target[e] || unknown == target;
      bipartite.adjacent.push_back(unknown);
    }
    std::sort(bipartite.adjacent.begin() + first, bipartite.adjacent.end());
    bipartite.adjacent.erase(std::unique(bipartite.adjacent.begin() + first, bipartite.adjacent.end()),
                             bipartite.adjacent.end());
    bipartite.offsets.push_back(static_cast<std::uint32_t>(bipartite.adjacent.size()));
  }
  const Matching matching = MaximumMatching(bipartite);
  CDPM_CHECK(matching.perfect(), "an index-1 DAE matches every equation to a leading unknown (CheckDaeStructure)");

  // Unknown u depends on the other unknowns its matched equation involves.
  // The graph's nodes are the leading unknowns here, numbered as above, not
  // the ODE-form nodes; whether a block of one needs solving is decided below.
  DependencyGraph graph;
  graph.node_count = unknowns.count();
  graph.offsets.push_back(0);
  for (std::uint32_t u = 0; u < graph.node_count; ++u) {
    const std::uint32_t e = matching.left_of_right[u];
    for (std::uint32_t k = bipartite.offsets[e]; k < bipartite.offsets[e + 1]; ++k)
      if (bipartite.adjacent[k] != u) graph.targets.push_back(bipartite.adjacent[k]);
    graph.offsets.push_back(static_cast<std::uint32_t>(graph.targets.size()));
  }
  const Components components = StronglyConnectedComponents(graph);

  std::vector<EvaluationBlock> blocks;
  blocks.reserve(components.count());
  AffinityTest affinity;
  for (std::size_t c = 0; c < components.count(); ++c) {
    EvaluationBlock block;
    const std::uint32_t first = components.nodes[components.offsets[c]];
    const std::uint32_t first_equation_index = matching.left_of_right[first];
    const ir::Equation& first_equation = model.equations[first_equation_index];
    if (components.size(c) == 1 && unknowns.TargetOf(first_equation) == first &&
        !reads_own_target[first_equation_index]) {
      block.members.push_back(unknowns.RefOf(first));
      block.rhs.push_back(first_equation.rhs);
      blocks.push_back(std::move(block));
      continue;
    }
    auto is_member = [&](const ir::Node& leaf) {
      std::uint32_t unknown = unknowns.OfLeaf(leaf);
      return unknown != UINT32_MAX && components.component_of[unknown] == c;
    };
    block.is_loop = true;
    block.linear = true;
    for (std::uint32_t k = components.offsets[c]; k < components.offsets[c + 1]; ++k) {
      const std::uint32_t unknown = components.nodes[k];
      const ir::ExprId residual = residuals[matching.left_of_right[unknown]];
      block.members.push_back(unknowns.RefOf(unknown));
      block.residuals.push_back(residual);
      block.linear = block.linear && affinity.IsAffine(model.graph, residual, is_member);
    }
    blocks.push_back(std::move(block));
  }
  return blocks;
}

}  // namespace cdpm::analysis
