#pragma once

// Index reduction (docs/language.md, "Index"): a DAE of structural index
// above 1 becomes an index-1 DAE that keeps every equation of the model.
// Pantelides' algorithm says which equations to differentiate and how often;
// the symbolic engine differentiates them; the dummy-derivative method turns
// as many derivatives into algebraic unknowns as equations were added; and
// where no fixed choice of states is regular along every solution, a state
// set lets the run choose (ir::StateSetInfo, runtime::StateSet).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/analysis/residual_form.h"
#include "compiler/diagnostics/diagnostics.h"

namespace cdpm::analysis {

struct DifferentiatedEquation {
  std::uint32_t equation = 0;  // into the model's equations
  std::uint32_t times = 0;
};

struct StateChoice {
  std::vector<std::string> candidates;   // the unknowns the run picks states among
  std::vector<std::string> constraints;  // the equations whose Jacobian it pivots on
  std::size_t states = 0;
};

// What `check` says about a reduction.
struct IndexReport {
  int index = 1;  // the structural index of the model before reduction
  std::vector<DifferentiatedEquation> differentiated;  // in equation order
  std::vector<std::string> dummies;       // derivatives fixed as algebraic unknowns
  std::vector<std::string> fixed_states;  // unknowns integrated as states whatever the run does
  std::vector<StateChoice> choices;       // the state sets
  std::string explanation;                // `--explain-index`: the matching and each step
};

struct IndexReduction {
  ir::ResolvedModel model;  // the index-1 DAE
  IndexReport report;
};

// `working` is the model `system` was built on. No result after an error.
std::optional<IndexReduction> ReduceIndex(const ir::ResolvedModel& working, const ResidualSystem& system,
                                          DiagnosticEngine& diagnostics);

}  // namespace cdpm::analysis
