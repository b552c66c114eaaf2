#pragma once

// `start` on an output or var is the guess where the value is solved for: in
// an algebraic loop (Newton under SolverType ODE, IDA's initialisation in
// residual form). Elsewhere it has no effect, and saying so is better than silence.

#include <span>
#include <vector>

#include "compiler/analysis/analysed_model.h"
#include "compiler/diagnostics/diagnostics.h"

namespace cdpm::analysis {

// Warns once per declaration about an output or var with a `start` that is a
// member of none of the loops: the ODE form's, or the loops of defined values
// promoted to unknowns of the residual form.
void WarnUnusedStartGuesses(const ir::ResolvedModel& model, std::span<const AlgebraicLoop> loops,
                            DiagnosticEngine& diagnostics);
void WarnUnusedStartGuesses(const ir::ResolvedModel& model, std::span<const std::vector<NodeRef>> promoted_loops,
                            DiagnosticEngine& diagnostics);

}  // namespace cdpm::analysis
