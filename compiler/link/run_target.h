#pragma once

// What a run simulates: one application of the program, or one model in a
// default application of one unnamed component.

#include <optional>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/run_request.h"

namespace cdpm::link {

struct RunTarget {
  ir::Application application;  // its components' SolverType already replaced by the request's
  bool single_model = false;    // a model in the default application: names take no COMPONENT. prefix
};

// The application or model the request names, or the file's only one;
// a usage diagnostic naming the choices otherwise.
std::optional<RunTarget> ChooseRunTarget(const ir::Program& program, const RunOverrides& request,
                                         DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
