#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "compiler/driver/command.h"
#include "compiler/driver/usage_suggestions.h"
#include "compiler/driver/console.h"

namespace cdpm::driver {

std::vector<CommandEntry>& CommandTable() {
  static std::vector<CommandEntry> table;
  return table;
}

}  // namespace cdpm::driver

namespace {

// A closed standard descriptor would be taken by the next file opened (the
// results file as fd 2 would receive the error lines), so each closed one is
// opened on /dev/null before anything else is opened: read-only, so that a
// write to a closed standard output still fails (EBADF) and is reported.
void OpenClosedStandardDescriptors() {
  for (int fd = STDIN_FILENO; fd <= STDERR_FILENO; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (open("/dev/null", O_RDONLY) != fd) _exit(cdpm::driver::kExitUsage);  // nothing could be reported
  }
}

}  // namespace

int main(int argc, char** argv) {
  OpenClosedStandardDescriptors();
  // A reader that goes away (`cdpm emit --llvm | head`) turns into EPIPE,
  // reported as a write error, instead of killing cdpm.
  std::signal(SIGPIPE, SIG_IGN);

  using namespace cdpm::driver;
  CLI::App app{"cdpm: compile, analyse and simulate .cdpm models", "cdpm"};
  app.set_version_flag("--version", std::string("cdpm ") + CDPM_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  app.failure_message([](const CLI::App*, const CLI::Error& error) {
    return "cdpm: error: " + std::string(error.what()) + "\ncdpm: note: run with --help for more information\n";
  });

  int exit_code = kExitSuccess;
  std::vector<CommandEntry> commands = CommandTable();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const CommandEntry& command : commands) command.install(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() != 0) {
      if (std::optional<std::string> message = UnknownWordMessage(app, argc, argv)) {
        Report(cdpm::DiagnosticId::UnknownCommandWord, *message);
        return kExitUsage;
      }
    }
    const int code = app.exit(error, std::cout, std::cerr);
    exit_code = code == 0 ? kExitSuccess : kExitUsage;
  }
  // --help and --version print through std::cout: their last write is checked here.
  if (!std::cout.flush() || std::fflush(stdout) != 0) {
    Report(cdpm::DiagnosticId::CannotWriteStandardOutput, std::strerror(errno));
    return kExitUsage;
  }
  return exit_code;
}
