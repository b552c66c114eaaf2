#pragma once

// Pantelides' algorithm (1988) on the bipartite graph of equations and
// variables, where a variable is an unknown or one of its time derivatives.
// It differentiates the smallest sets of equations that keep the highest
// derivatives from being matched, until every equation is matched to a highest
// derivative. The structural index is the largest number of times an equation
// was differentiated, plus one when a constraint was differentiated.

#include <cstdint>
#include <vector>

namespace cdpm::analysis {

inline constexpr std::uint32_t kNoDerivative = UINT32_MAX;

struct DerivativeGraph {
  // Variables: the unknown each is a derivative of, and how many times.
  std::vector<std::uint32_t> unknown_of_variable;
  std::vector<std::uint32_t> order_of_variable;
  std::vector<std::uint32_t> derivative_of_variable;  // kNoDerivative for a highest derivative
  std::vector<std::uint32_t> integral_of_variable;    // kNoDerivative for order 0
  // Equations: the variables each involves, and which equation is its derivative.
  std::vector<std::vector<std::uint32_t>> incidence;
  std::vector<std::uint32_t> derivative_of_equation;  // kNoDerivative while not differentiated
  std::vector<std::uint32_t> integral_of_equation;    // kNoDerivative for the model's own equations

  std::uint32_t AddVariable(std::uint32_t unknown, std::uint32_t order);
  std::uint32_t Differentiate(std::uint32_t variable);  // its derivative, added when missing
  bool highest(std::uint32_t variable) const { return derivative_of_variable[variable] == kNoDerivative; }
  // How many times equation `e` is a derivative of a model equation.
  std::uint32_t Level(std::uint32_t e) const;
  std::size_t variable_count() const { return unknown_of_variable.size(); }
  std::size_t equation_count() const { return incidence.size(); }
};

// One time the augmenting path from `equation` failed, and what it differentiated.
struct PantelidesStep {
  std::uint32_t equation = 0;
  std::vector<std::uint32_t> equations;  // the equations on the failed paths, each differentiated
  std::vector<std::uint32_t> variables;  // the highest derivatives they competed for, each differentiated
};

struct PantelidesResult {
  bool converged = false;  // false: the differentiation limit was reached (a structurally singular system)
  std::vector<std::uint32_t> equation_of_variable;  // the matching of highest derivatives
  std::vector<PantelidesStep> steps;
};

// Grows `graph` with the differentiated equations and the new derivatives.
// Stops after `max_differentiations` equation differentiations.
PantelidesResult RunPantelides(DerivativeGraph& graph, std::size_t max_differentiations);

}  // namespace cdpm::analysis
