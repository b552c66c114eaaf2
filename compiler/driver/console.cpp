#include "compiler/driver/console.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "compiler/diagnostics/render.h"
#include "compiler/link/refusal_diagnostic.h"

namespace cdpm::driver {

void PrintLine(Severity severity, std::string_view message) {
  std::cerr << "cdpm: " << SeverityName(severity) << ": " << EscapeControlCharacters(message) << '\n';
}

void ReportRefusal(const runtime::Refusal& refusal) {
  const link::WordedRefusal worded = link::WordRefusal(refusal);
  PrintLine(KindOf(worded.id).severity, worded.message);
}

bool WriteStandardOutput(std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = write(STDOUT_FILENO, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      Report(DiagnosticId::CannotWriteStandardOutput, std::strerror(errno));
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

bool StderrWantsColor() { return isatty(STDERR_FILENO) == 1 && std::getenv("NO_COLOR") == nullptr; }

void RenderDiagnostics(const DiagnosticEngine& diagnostics) {
  RenderConsole(diagnostics, std::cerr, ConsoleStyle{StderrWantsColor()});
}

}  // namespace cdpm::driver
