#pragma once

// What the driver itself prints: its own lines on standard error, in Clang's
// driver form (`cdpm: error: ...`, `cdpm: warning: ...`, `cdpm: note: ...`;
// diagnostics about a place in a file keep `file:line:col: error:`), every
// one a diagnostic of the registry, and everything it prints on standard
// output, each write checked.

#include <string_view>
#include <utility>

#include "compiler/diagnostics/diagnostics.h"
#include "runtime/refusal/refusal.h"

namespace cdpm::driver {

void PrintLine(Severity severity, std::string_view message);

// One diagnostic of the registry that has no place in a file, printed at once.
template <typename... Args>
void Report(DiagnosticId id, Args&&... args) {
  PrintLine(KindOf(id).severity, DiagnosticEngine::Format(id, std::forward<Args>(args)...));
}

// A refusal of the runtime, worded by the registry (compiler/link/refusal_diagnostic.h), printed at once.
void ReportRefusal(const runtime::Refusal& refusal);

// Writes all of `text` to standard output; false, after printing the error,
// when the system refuses (a full disk, a closed pipe: EPIPE, as SIGPIPE is ignored).
bool WriteStandardOutput(std::string_view text);

// Whether diagnostics on standard error are coloured: a terminal, and NO_COLOR unset.
bool StderrWantsColor();

// Every diagnostic collected so far, on standard error.
void RenderDiagnostics(const DiagnosticEngine& diagnostics);

}  // namespace cdpm::driver
