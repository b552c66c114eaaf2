#pragma once

// The front end's entry point: parse a file and everything it imports, then
// resolve, check and flatten it into an ir::Program. An import names a .cdpm
// file of UTF-8 text inside the main file's folder tree, an -I folder or the
// stdlib (docs/language.md, "Imports").

#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/resolved_model.h"

namespace cdpm::sema {

struct LoadOptions {
  std::string stdlib_dir;  // where "std/..." imports resolve; empty: the built-in default
  // Folders (-I) searched for imports, in order, after the importing file's
  // folder, and from which imports may read besides the main file's folder.
  std::vector<std::string> import_dirs;
};

// Diagnostics go to `diagnostics`; returns no program when any error was found.
std::optional<ir::Program> LoadProgram(const std::string& path, SourceManager& sources,
                                       DiagnosticEngine& diagnostics, const LoadOptions& options = {});

}  // namespace cdpm::sema
