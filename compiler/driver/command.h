#pragma once

// Each subcommand lives in its own file and registers itself here, so that
// main() knows none of them by name.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cdpm::driver {

// Exit codes of the CLI contract.
enum ExitCode : int {
  kExitSuccess = 0,
  kExitModelErrors = 1,
  kExitUsage = 2,
  kExitSolverFailed = 3,
};

// Adds a subcommand to `app`; its callback stores the command's exit code.
using CommandInstaller = std::function<void(CLI::App& app, int& exit_code)>;

struct CommandEntry {
  int order;  // position in `cdpm --help`
  CommandInstaller install;
};

std::vector<CommandEntry>& CommandTable();

// -I DIR / --import-path DIR, repeatable: folders that imports are searched in
// and may read from, besides the main file's folder (docs/language.md).
inline void AddImportPathOption(CLI::App& command, std::vector<std::string>& folders) {
  command.add_option("-I,--import-path", folders, "a folder to search for imports and allow them from; repeatable")
      ->check(CLI::ExistingDirectory)
      ->allow_extra_args(false);
}

struct CommandRegistrar {
  CommandRegistrar(int order, CommandInstaller install) { CommandTable().push_back({order, std::move(install)}); }
};

}  // namespace cdpm::driver
