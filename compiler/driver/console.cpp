#include "compiler/driver/console.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

namespace cdpm::driver {

namespace {

void PrintLine(std::string_view severity, std::string_view message) {
  std::cerr << "cdpm: " << severity << ": " << message << '\n';
}

}  // namespace

void PrintError(std::string_view message) { PrintLine("error", message); }
void PrintWarning(std::string_view message) { PrintLine("warning", message); }
void PrintNote(std::string_view message) { PrintLine("note", message); }

bool WriteStandardOutput(std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = write(STDOUT_FILENO, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      PrintError(std::string("cannot write to standard output: ") + std::strerror(errno));
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

}  // namespace cdpm::driver
