#pragma once

// What a run simulates: a system of applications, one application of the
// program, or one model in a default application of one unnamed component.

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

struct RunChoice {
  const ir::System* system = nullptr;  // a system of the program; else `target`
  std::optional<RunTarget> target;
};

// `cdpm run`'s choice: the system --system names, or the main file's only
// system when neither --app nor --model is given, else ChooseRunTarget's.
// A system named with --app or --model, or an application or model with
// --system, is a usage diagnostic naming the option to use.
std::optional<RunChoice> ChooseRun(const ir::Program& program, const RunOverrides& request,
                                   DiagnosticEngine& diagnostics);

// A system member's application as its own run would take it.
std::optional<RunTarget> MemberTarget(const ir::Program& program, const ir::SystemMember& member,
                                      const RunOverrides& request, DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
