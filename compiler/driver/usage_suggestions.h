#pragma once

// What a mistyped command line meant: CLI11 says "The following arguments
// were not expected"; cdpm names the unknown command or option and the
// nearest one that exists.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace cdpm::driver {

// "unknown command 'chek'; did you mean 'check'? ..." or "unknown option
// '--stpo' of 'cdpm run'; did you mean '--stop'?", for the first word of
// argv that names neither; nothing when every word is known.
std::optional<std::string> UnknownWordMessage(const CLI::App& app, int argc, const char* const* argv);

}  // namespace cdpm::driver
