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
// long chain of equations cannot overflow the stack. Colours are stamps of
// the current search, so a search costs what it visits, not the graph's size.
class Augmenter {
 public:
  Augmenter(const DerivativeGraph& graph, std::vector<std::uint32_t>& equation_of_variable)
      : graph_(graph), equation_of_variable_(equation_of_variable) {}

  bool Augment(std::uint32_t root) {
    ++search_;
    equation_stamp_.resize(graph_.equation_count(), 0);
    variable_stamp_.resize(graph_.variable_count(), 0);
    colored_equations_.clear();
    colored_variables_.clear();
    struct Frame {
      std::uint32_t equation;
      std::size_t next;  // position in the equation's incidence
      std::uint32_t via;  // the variable that led here, kNoDerivative at the root
    };
    std::vector<Frame> stack{{root, 0, kNoDerivative}};
    ColorEquation(root);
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
        if (!graph_.highest(v) || variable_stamp_[v] == search_) continue;
        variable_stamp_[v] = search_;
        colored_variables_.push_back(v);
        std::uint32_t next = equation_of_variable_[v];
        if (equation_stamp_[next] == search_) continue;
        ColorEquation(next);
        stack.push_back({next, 0, v});
        descended = true;
        break;
      }
      if (!descended) stack.pop_back();
    }
    return false;
  }

  // The equations and variables the last failed search visited, ascending.
  std::vector<std::uint32_t> ColoredEquations() const { return Sorted(colored_equations_); }
  std::vector<std::uint32_t> ColoredVariables() const { return Sorted(colored_variables_); }

 private:
  void ColorEquation(std::uint32_t e) {
    equation_stamp_[e] = search_;
    colored_equations_.push_back(e);
  }
  static std::vector<std::uint32_t> Sorted(std::vector<std::uint32_t> items) {
    std::sort(items.begin(), items.end());
    return items;
  }

  const DerivativeGraph& graph_;
  std::vector<std::uint32_t>& equation_of_variable_;
  std::uint32_t search_ = 0;
  std::vector<std::uint32_t> equation_stamp_, variable_stamp_;
  std::vector<std::uint32_t> colored_equations_, colored_variables_;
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
  Augmenter augmenter(graph, result.equation_of_variable);
  for (std::uint32_t k = 0; k < model_equations; ++k) {
    std::uint32_t e = k;
    while (true) {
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
