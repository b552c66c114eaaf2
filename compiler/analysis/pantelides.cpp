#include "compiler/analysis/pantelides.h"

#include <algorithm>

namespace cdpm::analysis {

std::uint32_t DerivativeGraph::AddVariable(std::uint32_t unknown, std::uint32_t order) {
  unknown_of_variable.push_back(unknown);
  order_of_variable.push_back(order);
  derivative_of_variable.push_back(kNoDerivative);
  integral_of_variable.push_back(kNoDerivative);
  return static_cast<std::uint32_t>(unknown_of_variable.size() - 1);
}

std::uint32_t DerivativeGraph::Differentiate(std::uint32_t variable) {
  if (derivative_of_variable[variable] != kNoDerivative) return derivative_of_variable[variable];
  std::uint32_t derivative = AddVariable(unknown_of_variable[variable], order_of_variable[variable] + 1);
  derivative_of_variable[variable] = derivative;
  integral_of_variable[derivative] = variable;
  return derivative;
}

std::uint32_t DerivativeGraph::Level(std::uint32_t e) const {
  std::uint32_t level = 0;
  for (std::uint32_t at = integral_of_equation[e]; at != kNoDerivative; at = integral_of_equation[at]) ++level;
  return level;
}

namespace {

// Depth-first augmenting path over highest derivatives, iterative so that a
// long chain of equations cannot overflow the stack.
class Augmenter {
 public:
  Augmenter(const DerivativeGraph& graph, std::vector<std::uint32_t>& equation_of_variable)
      : graph_(graph), equation_of_variable_(equation_of_variable) {}

  bool Augment(std::uint32_t root) {
    equation_colored_.assign(graph_.equation_count(), false);
    variable_colored_.assign(graph_.variable_count(), false);
    struct Frame {
      std::uint32_t equation;
      std::size_t next;  // position in the equation's incidence
      std::uint32_t via;  // the variable that led here, kNoDerivative at the root
    };
    std::vector<Frame> stack{{root, 0, kNoDerivative}};
    equation_colored_[root] = true;
    while (!stack.empty()) {
      Frame& frame = stack.back();
      const std::vector<std::uint32_t>& row = graph_.incidence[frame.equation];
      // A free highest derivative ends the path.
      for (std::uint32_t v : row) {
        if (graph_.highest(v) && equation_of_variable_[v] == kNoDerivative) {
          equation_of_variable_[v] = frame.equation;
          for (std::size_t k = stack.size() - 1; k > 0; --k) equation_of_variable_[stack[k].via] = stack[k - 1].equation;
          return true;
        }
      }
      bool descended = false;
      while (frame.next < row.size()) {
        std::uint32_t v = row[frame.next++];
        if (!graph_.highest(v) || variable_colored_[v]) continue;
        variable_colored_[v] = true;
        std::uint32_t next = equation_of_variable_[v];
        if (equation_colored_[next]) continue;
        equation_colored_[next] = true;
        stack.push_back({next, 0, v});
        descended = true;
        break;
      }
      if (!descended) stack.pop_back();
    }
    return false;
  }

  std::vector<std::uint32_t> ColoredEquations() const { return Colored(equation_colored_); }
  std::vector<std::uint32_t> ColoredVariables() const { return Colored(variable_colored_); }

 private:
  static std::vector<std::uint32_t> Colored(const std::vector<bool>& colored) {
    std::vector<std::uint32_t> items;
    for (std::uint32_t i = 0; i < colored.size(); ++i) {
      if (colored[i]) items.push_back(i);
    }
    return items;
  }

  const DerivativeGraph& graph_;
  std::vector<std::uint32_t>& equation_of_variable_;
  std::vector<bool> equation_colored_, variable_colored_;
};

// The derivative of equation `e`: it involves each variable of `e` and its derivative.
std::uint32_t DifferentiateEquation(DerivativeGraph& graph, std::uint32_t e) {
  std::vector<std::uint32_t> row;
  for (std::uint32_t v : graph.incidence[e]) {
    row.push_back(v);
    row.push_back(graph.Differentiate(v));
  }
  std::sort(row.begin(), row.end());
  row.erase(std::unique(row.begin(), row.end()), row.end());
  graph.incidence.push_back(std::move(row));
  graph.derivative_of_equation.push_back(kNoDerivative);
  graph.integral_of_equation.push_back(e);
  std::uint32_t derivative = static_cast<std::uint32_t>(graph.incidence.size() - 1);
  graph.derivative_of_equation[e] = derivative;
  return derivative;
}

}  // namespace

PantelidesResult RunPantelides(DerivativeGraph& graph, std::size_t max_differentiations) {
  PantelidesResult result;
  result.equation_of_variable.assign(graph.variable_count(), kNoDerivative);
  std::size_t differentiated = 0;
  const std::uint32_t model_equations = static_cast<std::uint32_t>(graph.equation_count());
  for (std::uint32_t k = 0; k < model_equations; ++k) {
    std::uint32_t e = k;
    while (true) {
      Augmenter augmenter(graph, result.equation_of_variable);
      if (augmenter.Augment(e)) break;
      PantelidesStep step{e, augmenter.ColoredEquations(), augmenter.ColoredVariables()};
      differentiated += step.equations.size();
      if (differentiated > max_differentiations) return result;
      for (std::uint32_t v : step.variables) graph.Differentiate(v);
      result.equation_of_variable.resize(graph.variable_count(), kNoDerivative);
      for (std::uint32_t l : step.equations) DifferentiateEquation(graph, l);
      result.equation_of_variable.resize(graph.variable_count(), kNoDerivative);
      // Each competed-for variable's derivative goes to its equation's derivative.
      for (std::uint32_t v : step.variables) {
        result.equation_of_variable[graph.derivative_of_variable[v]] =
            graph.derivative_of_equation[result.equation_of_variable[v]];
      }
      e = graph.derivative_of_equation[e];
      result.steps.push_back(std::move(step));
    }
  }
  // Variables that gained a derivative keep their old, superseded match.
  for (std::uint32_t v = 0; v < graph.variable_count(); ++v) {
    if (!graph.highest(v)) result.equation_of_variable[v] = kNoDerivative;
  }
  result.converged = true;
  return result;
}

}  // namespace cdpm::analysis
