#pragma once

// Resolves one system: its settings (fs, StopTime), its members (an
// application each, with an optional MPI rank) and the connects between
// members, with the rule that the system period is a whole number of every
// member's cycle.

#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/sema/global_scope.h"
#include "compiler/sema/model_resolver.h"

namespace cdpm::sema {

// `applications` are the program's resolved applications, in the order of
// `globals.applications()`; `models` and `model_index` as for ResolveApplication.
ir::System ResolveSystem(const SystemEntry& entry, const std::vector<ir::Application>& applications,
                         const std::vector<ModelResolution>& models,
                         const std::unordered_map<std::string, std::uint32_t>& model_index, GlobalScope& globals,
                         DiagnosticEngine& diagnostics);

}  // namespace cdpm::sema
