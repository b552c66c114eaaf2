#pragma once

// `--solver-type Auto|ODE|DAE`, as `run` and `emit` take it: the SolverType
// of the language (docs/solvers.md) for every component on the command line.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "compiler/ir/resolved_model.h"

namespace cdpm::driver {

void AddSolverTypeOption(CLI::App& command, std::string& solver_type);

// The SolverType `text` names, or nothing when it names none.
std::optional<ir::SolverType> ParseSolverType(const std::string& text);

}  // namespace cdpm::driver
