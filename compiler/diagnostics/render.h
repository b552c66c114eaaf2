#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <string_view>

#include "compiler/diagnostics/diagnostics.h"

namespace cdpm {

struct ConsoleStyle {
  bool color = false;
};

// `text` with every control character (C0, DEL, C1) and every byte that is not
// UTF-8 written as a visible escape such as \x1b, so that quoted source cannot
// drive the terminal; a tab stays a tab.
std::string EscapeControlCharacters(std::string_view text);

// Clang's form: `file:line:col: severity: message`, the source line, a caret
// and tildes under the span, then each note the same way. The line is cut to
// a window around the span when it is wide (docs/limits.md).
void RenderConsole(const DiagnosticEngine& engine, std::ostream& out, ConsoleStyle style = {});
void RenderConsole(const SourceManager& sources, const Diagnostic& diagnostic, std::ostream& out,
                   ConsoleStyle style = {});

// The `diagnostics` array of `cdpm check --json`.
nlohmann::json RenderJson(const DiagnosticEngine& engine);

}  // namespace cdpm
