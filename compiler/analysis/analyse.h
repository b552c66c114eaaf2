#pragma once

// Equation analysis's entry points: classify a resolved model and report its
// loops and structural problems (`Check`), or do that and transform it for
// its SolverType (`Analyse`). Each reports its diagnostics once per call.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/analysis/analysed_model.h"
#include "compiler/analysis/index_reduction.h"
#include "compiler/diagnostics/diagnostics.h"

namespace cdpm::analysis {

struct CheckResult {
  ModelClass model_class = ModelClass::Ode;
  std::vector<AlgebraicLoop> loops;  // ODE-form loops; empty for a DAE
  // 0 or 1, the index before reduction, or negative after a structural error was reported.
  int structural_index = 0;
  std::optional<IndexReport> index_report;  // a DAE of index above 1, reduced
  std::vector<ir::CrossingInfo> crossings;  // from event lowering (zero_crossings.h)
  bool ok() const { return structural_index >= 0; }
};

// Event lowering (zero_crossings.h) runs first in both: the memories of the
// relations are constants to everything after it.
//
// Loop warnings, DAE regularity and index errors; no SolverType transformation.
CheckResult Check(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics);

// Check, then the SolverType transformation of §6 with a note saying what was
// done. No result when an error was reported. The result owns the model: move
// it in when it is no longer needed, to save copying a large graph.
std::optional<AnalysedModel> Analyse(ir::ResolvedModel model, ir::SolverType solver_type,
                                     DiagnosticEngine& diagnostics);

// "Auto", "ODE", "DAE".
std::string_view SolverTypeName(ir::SolverType solver_type);

}  // namespace cdpm::analysis
