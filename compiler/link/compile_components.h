#pragma once

// Each component's model analysed for its SolverType and compiled to native
// code, once per (model, SolverType), with Jacobians only when the algorithm
// of its form uses them.

#include <memory>
#include <optional>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/algorithm_choice.h"
#include "compiler/link/run_target.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::link {

struct ComponentCode {
  std::shared_ptr<const runtime::CompiledModel> model;
};

// One entry per component of the target, in order; nothing after reporting
// the errors of every component, or as soon as an algorithm's dense matrices
// would not fit in memory (a usage error, known before compiling).
std::optional<std::vector<ComponentCode>> CompileComponents(const ir::Program& program, const RunTarget& target,
                                                            const Algorithms& algorithms, DiagnosticEngine& diagnostics);

}  // namespace cdpm::link
