#include "compiler/analysis/dummy_derivatives.h"

#include <algorithm>
#include <numeric>


namespace cdpm::analysis {

bool DummySelection::Integrated(const DerivativeGraph& graph, std::uint32_t variable) const {
  std::uint32_t derivative = graph.derivative_of_variable[variable];
  return derivative != kNoDerivative && !dummy[derivative] && set_of[derivative] == kNotInSet;
}

namespace {

// Groups of a level: the connected parts of the bipartite graph between the
// level's equations and the candidates they involve.
std::vector<DerivativeSet> Groups(const DerivativeGraph& graph, const std::vector<std::uint32_t>& equations,
                                  const std::vector<bool>& is_candidate) {
  // Union-find over equations, joined through shared candidates.
  std::vector<std::uint32_t> parent(equations.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::uint32_t> first_equation_of(graph.variable_count(), UINT32_MAX);
  for (std::uint32_t k = 0; k < equations.size(); ++k) {
    for (std::uint32_t v : graph.incidence[equations[k]]) {
      if (!is_candidate[v]) continue;
      if (first_equation_of[v] == UINT32_MAX) {
        first_equation_of[v] = k;
      } else {
        parent[find(k)] = find(first_equation_of[v]);
      }
    }
  }
  std::vector<std::uint32_t> group_of_root(equations.size(), UINT32_MAX);
  std::vector<DerivativeSet> groups;
  for (std::uint32_t k = 0; k < equations.size(); ++k) {
    std::uint32_t root = find(k);
    if (group_of_root[root] == UINT32_MAX) {
      group_of_root[root] = static_cast<std::uint32_t>(groups.size());
      groups.push_back({});
    }
    DerivativeSet& group = groups[group_of_root[root]];
    group.equations.push_back(equations[k]);
    group.level = std::max(group.level, graph.Level(equations[k]));
  }
  for (std::uint32_t v = 0; v < graph.variable_count(); ++v) {
    if (first_equation_of[v] == UINT32_MAX) continue;
    groups[group_of_root[find(first_equation_of[v])]].candidates.push_back(v);
  }
  return groups;
}

}  // namespace

std::optional<DummySelection> SelectDummyDerivatives(const DerivativeGraph& graph) {
  DummySelection selection;
  selection.dummy.assign(graph.variable_count(), false);
  selection.set_of.assign(graph.variable_count(), kNotInSet);

  // The highest form of every differentiated equation, and the highest derivatives.
  std::vector<std::uint32_t> equations;
  for (std::uint32_t e = 0; e < graph.equation_count(); ++e) {
    if (graph.derivative_of_equation[e] != kNoDerivative || graph.integral_of_equation[e] == kNoDerivative) continue;
    equations.push_back(e);
  }
  std::vector<bool> is_candidate(graph.variable_count(), false);
  for (std::uint32_t v = 0; v < graph.variable_count(); ++v) {
    is_candidate[v] = graph.highest(v) && graph.order_of_variable[v] >= 1;
  }
  while (!equations.empty()) {
    for (DerivativeSet& group : Groups(graph, equations, is_candidate)) {
      if (group.candidates.size() < group.equations.size()) return std::nullopt;
      if (group.candidates.size() == group.equations.size()) {
        for (std::uint32_t v : group.candidates) selection.dummy[v] = true;
        selection.fixed.push_back(std::move(group));
      } else {
        for (std::uint32_t v : group.candidates) selection.set_of[v] = static_cast<std::uint32_t>(selection.sets.size());
        selection.sets.push_back(std::move(group));
      }
    }
    // One level down: the equations these were differentiated from, where they
    // are derivatives themselves, and the integrals of this level's candidates.
    std::vector<bool> next_candidate(graph.variable_count(), false);
    for (std::uint32_t v = 0; v < graph.variable_count(); ++v) {
      if (!is_candidate[v] || (!selection.dummy[v] && selection.set_of[v] == kNotInSet)) continue;
      std::uint32_t integral = graph.integral_of_variable[v];
      if (integral != kNoDerivative && graph.order_of_variable[integral] >= 1) next_candidate[integral] = true;
    }
    std::vector<std::uint32_t> next;
    for (std::uint32_t e : equations) {
      std::uint32_t integral = graph.integral_of_equation[e];
      if (integral != kNoDerivative && graph.integral_of_equation[integral] != kNoDerivative) next.push_back(integral);
    }
    equations = std::move(next);
    is_candidate = std::move(next_candidate);
  }
  return selection;
}

}  // namespace cdpm::analysis
