#include <algorithm>
#include <iostream>

#include "compiler/driver/command.h"
#include "compiler/driver/usage_suggestions.h"

namespace cdpm::driver {

std::vector<CommandEntry>& CommandTable() {
  static std::vector<CommandEntry> table;
  return table;
}

}  // namespace cdpm::driver

int main(int argc, char** argv) {
  using namespace cdpm::driver;
  CLI::App app{"cdpm: compile, analyse and simulate .cdpm models", "cdpm"};
  app.set_version_flag("--version", std::string("cdpm ") + CDPM_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  int exit_code = kExitSuccess;
  std::vector<CommandEntry> commands = CommandTable();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const CommandEntry& command : commands) command.install(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() != 0) {
      if (std::optional<std::string> message = UnknownWordMessage(app, argc, argv)) {
        std::cerr << "cdpm: error: " << *message << '\n';
        return kExitUsage;
      }
    }
    int code = app.exit(error, std::cout, std::cerr);
    return code == 0 ? kExitSuccess : kExitUsage;
  }
  return exit_code;
}
