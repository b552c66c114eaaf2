#pragma once

// One way to analyse a component's model for its SolverType, shared by `run`
// (before compiling) and `check` (so that it refuses what run would).

#include <optional>

#include "compiler/analysis/analyse.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"

namespace cdpm::link {

enum class PassOn : bool { Everything, ErrorsOnly };

// analysis::Analyse on `model` for `solver_type`; each error gets a note at
// `solver_type_span`, where the component chose that SolverType (invalid: it
// did not). `pass_on` picks which of the analysis's diagnostics are reported:
// `check` has already reported the model's own warnings.
std::optional<analysis::AnalysedModel> AnalyseComponent(const ir::ResolvedModel& model, ir::SolverType solver_type,
                                                        SourceSpan solver_type_span, PassOn pass_on,
                                                        DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
