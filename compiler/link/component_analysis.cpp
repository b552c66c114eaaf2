#include "compiler/link/component_analysis.h"

namespace cdpm::link {

std::optional<analysis::AnalysedModel> AnalyseComponent(const ir::ResolvedModel& model, ir::SolverType solver_type,
                                                        SourceSpan solver_type_span, PassOn pass_on,
                                                        DiagnosticEngine& diagnostics) {
  DiagnosticEngine analysis_diagnostics(diagnostics.sources());
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, solver_type, analysis_diagnostics);
  for (const Diagnostic& diagnostic : analysis_diagnostics.diagnostics()) {
    const bool error = diagnostic.severity == Severity::Error;
    if (!error && pass_on == PassOn::ErrorsOnly) continue;
    DiagnosticBuilder passed = diagnostics.PassOn(diagnostic);
    if (error && solver_type_span.valid()) {
      passed.Note(solver_type_span, DiagnosticId::NoteComponentSolverType, analysis::SolverTypeName(solver_type));
    }
  }
  return analysed;
}

}  // namespace cdpm::link
