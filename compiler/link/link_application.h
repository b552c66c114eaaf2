#pragma once

// Links an application to its compiled models: every name the request and
// the application use (parameters, start values, inputs, connection ends,
// algorithm properties) resolved once into indices of the compiled models and
// catalogue entries, every problem a diagnostic. The result is all the SimulatorManager needs.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/compile_components.h"
#include "compiler/link/run_request.h"
#include "compiler/link/run_target.h"
#include "runtime/manager/simulator_manager.h"

namespace cdpm::link {

// What a name set before the run refers to in a compiled model.
struct Settable {
  enum class Kind : std::uint8_t { Parameter, Unknown, Input } kind = Kind::Parameter;
  std::uint32_t index = 0;  // into the compiled model's parameter, unknown or input names, by `kind`
};

// NAME in `model`: a parameter, a state's or algebraic's start value, or an
// input's default; an array's name without an index stands for every element.
std::vector<Settable> FindSettable(const runtime::CompiledModel& model, const std::string& name);

struct RunPlan {
  runtime::ManagerSettings settings;  // the caller adds the interrupt flag and descriptor
  std::vector<runtime::ComponentSetup> components;
  std::vector<runtime::Route> routes;
  // Completes the note that AdaptiveTimeStep changes how often signals are
  // exchanged: how to turn it off ("leave out --adaptive", ...).
  std::string adaptive_off_hint;
};

// An application and its compiled models, one per component.
struct CompiledApplication {
  const ir::Application& application;
  std::span<const ComponentCode> code;
};

// A connection from `from_end` in `from` to `to_end` in `to` (one
// application, or two of a system) as a runtime route; a diagnostic when a
// compiled model lacks an end.
std::optional<runtime::Route> ResolveRoute(std::span<const ir::ResolvedModel> models, CompiledApplication from,
                                           const ir::SignalEnd& from_end, CompiledApplication to,
                                           const ir::SignalEnd& to_end, DiagnosticEngine& diagnostics);

// `code` holds one entry per component of `target`; `models` are the program's.
std::optional<RunPlan> LinkApplication(const RunTarget& target, std::span<const ir::ResolvedModel> models,
                                       std::span<const ComponentCode> code, const RunOverrides& request,
                                       DiagnosticEngine& diagnostics);

// "NAME=VALUE" split and the value read as the language reads a number,
// `true` and `false` standing for 1 and 0; a usage diagnostic naming `option` otherwise.
struct Assignment {
  std::string name;
  double value = 0;
};
std::optional<Assignment> ParseAssignment(const std::string& option, const std::string& text,
                                          DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
