#include "compiler/diagnostics/diagnostics.h"

namespace cdpm {

DiagnosticBuilder& DiagnosticBuilder::NoteText(SourceSpan span, std::string message) {
  if (index_ != kDropped) diagnostics_[index_].notes.push_back({span, std::move(message)});
  return *this;
}

DiagnosticBuilder DiagnosticEngine::EmitText(SourceSpan span, DiagnosticId id, std::string message) {
  if (limit_reached_) return DiagnosticBuilder(diagnostics_, DiagnosticBuilder::kDropped);
  Severity severity = KindOf(id).severity;
  if (severity == Severity::Error && error_count_ == error_limit_) {
    limit_reached_ = true;
    diagnostics_.push_back({DiagnosticId::TooManyErrors, Severity::Error, {},
                            std::string(KindOf(DiagnosticId::TooManyErrors).text), {}});
    ++error_count_;
    return DiagnosticBuilder(diagnostics_, DiagnosticBuilder::kDropped);
  }
  if (severity == Severity::Error) ++error_count_;
  if (severity == Severity::Warning) ++warning_count_;
  diagnostics_.push_back({id, severity, span, std::move(message), {}});
  return DiagnosticBuilder(diagnostics_, diagnostics_.size() - 1);
}

DiagnosticBuilder DiagnosticEngine::PassOn(const Diagnostic& diagnostic) {
  DiagnosticBuilder passed = EmitText(diagnostic.span, diagnostic.id, diagnostic.message);
  for (const DiagnosticNote& note : diagnostic.notes) passed.NoteText(note.span, note.message);
  return passed;
}

}  // namespace cdpm
