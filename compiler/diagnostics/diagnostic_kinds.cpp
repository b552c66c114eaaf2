#include "compiler/diagnostics/diagnostic_kinds.h"

namespace cdpm {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define CDPM_DIAGNOSTIC(id, severity, text) {#id, Severity::severity, text},
#include "compiler/diagnostics/kinds/all.def"
#undef CDPM_DIAGNOSTIC
};

}  // namespace

const DiagnosticKind& KindOf(DiagnosticId id) { return kKinds[static_cast<std::size_t>(id)]; }

bool IsUsageError(DiagnosticId id) {
  switch (id) {
#define CDPM_DIAGNOSTIC(id, severity, text) case DiagnosticId::id:
#include "compiler/diagnostics/kinds/usage.def"
#undef CDPM_DIAGNOSTIC
      return true;
    default: return false;
  }
}

std::string_view SeverityName(Severity severity) {
  switch (severity) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

}  // namespace cdpm
