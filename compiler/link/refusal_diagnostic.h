#pragma once

// The runtime's refusals (runtime/refusal/refusal.def) worded as diagnostics
// of the registry (compiler/diagnostics/kinds/usage.def).

#include <string>

#include "compiler/diagnostics/diagnostics.h"
#include "runtime/refusal/refusal.h"

namespace cdpm::link {

struct WordedRefusal {
  DiagnosticId id;
  std::string message;
};

WordedRefusal WordRefusal(const runtime::Refusal& refusal);

// Emits the refusal's diagnostic, without a place in a file.
void EmitRefusal(const runtime::Refusal& refusal, DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
