#pragma once

#include <cstdint>
#include <string_view>

namespace cdpm {

enum class Severity : std::uint8_t { Note, Warning, Error };

// The one registry of diagnostics. Each stage declares its own in kinds/*.def as
// CDPM_DIAGNOSTIC(Id, Severity, "fmt-style message template").
enum class DiagnosticId : std::uint16_t {
#define CDPM_DIAGNOSTIC(id, severity, text) id,
#include "compiler/diagnostics/kinds/all.def"
#undef CDPM_DIAGNOSTIC
};

struct DiagnosticKind {
  std::string_view name;
  Severity severity;
  std::string_view text;
};

const DiagnosticKind& KindOf(DiagnosticId id);
std::string_view SeverityName(Severity severity);

// Declared in kinds/usage.def: a command line the driver cannot carry out (exit 2).
bool IsUsageError(DiagnosticId id);

}  // namespace cdpm
