#pragma once

// Links a system of applications: every member's application chosen,
// compiled (once per application, shared by its members) and linked as its
// own run would be, with the system's StopTime and output step, and the
// system's connections resolved into routes between applications. Every
// problem a diagnostic. The result is all the SystemRunner needs.

#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/run_request.h"
#include "runtime/system/system_runner.h"

namespace cdpm::link {

struct SystemPlan {
  runtime::SystemSettings settings;  // the caller adds threads, the interrupt flag and descriptor
  std::vector<runtime::SystemApplicationSetup> applications;
  std::vector<runtime::SystemRoute> routes;
  // Per application: how to turn its AdaptiveTimeStep off, for the start notes.
  std::vector<std::string> adaptive_off_hints;
};

// `request` as the command line gives it: --fs, --stop and --output-step are
// the system's, --param names MEMBER.COMPONENT.NAME, the algorithm options
// apply to every member; --step and --adaptive are refused (they are each
// application's). `split_results`: each member keeps its own output step.
std::optional<SystemPlan> LinkSystem(const ir::Program& program, const ir::System& system, const RunOverrides& request,
                                     bool split_results, DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
