#pragma once

// The run's two algorithms, one per kind: the application's integrators
// (RungeKutta4 and IDA when unnamed) or the request's --solver for its kind,
// each with the properties of the application's integrator block that it has.

#include <optional>
#include <span>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/run_request.h"
#include "runtime/catalogue/algorithm_catalogue.h"
#include "runtime/catalogue/property_settings.h"

namespace cdpm::link {

struct AlgorithmChoice {
  const runtime::AlgorithmInfo* info = nullptr;  // an entry of AlgorithmCatalogue::Instance()
  runtime::Properties properties;
};

struct Algorithms {
  AlgorithmChoice ode, dae;
  const AlgorithmChoice& For(bool dae_model) const { return dae_model ? dae : ode; }
  AlgorithmChoice& For(bool dae_model) { return dae_model ? dae : ode; }
};

// The catalogue's entry for `name`, or a usage diagnostic that lists the algorithms.
const runtime::AlgorithmInfo* FindAlgorithm(const std::string& name, DiagnosticEngine& diagnostics);

// SolverType Auto is the route that works with the algorithm the user chose:
// a single model run with --solver naming an ODE algorithm is solved as an
// ODE (an algebraic loop, or the algebraic part of an index-1 DAE, inside the
// evaluation) instead of being refused. An application keeps §6's Auto: its
// integrator blocks configure each kind of algorithm, and a component that
// wants an ODE algorithm for its DAE says SolverType = ODE.
// A note says so when that changes what Auto would have done (a model with a
// loop or in DAE form).
void ResolveAutoSolverType(const RunOverrides& request, bool single_model, std::span<const ir::ResolvedModel> models,
                           std::vector<ir::Component>& components, DiagnosticEngine& diagnostics);

std::optional<Algorithms> ChooseAlgorithms(const ir::Application& app, const RunOverrides& request,
                                           DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
