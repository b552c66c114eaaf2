#pragma once

// What the driver itself prints: its own lines on standard error, in Clang's
// driver form (`cdpm: error: ...`, `cdpm: warning: ...`, `cdpm: note: ...`;
// diagnostics about a place in a file keep `file:line:col: error:`), and
// everything it prints on standard output, each write checked.

#include <string_view>

namespace cdpm::driver {

void PrintError(std::string_view message);
void PrintWarning(std::string_view message);
void PrintNote(std::string_view message);

// Writes all of `text` to standard output; false, after printing the error,
// when the system refuses (a full disk, a closed pipe: EPIPE, as SIGPIPE is ignored).
bool WriteStandardOutput(std::string_view text);

}  // namespace cdpm::driver
