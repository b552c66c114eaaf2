#include "compiler/driver/run_support.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "compiler/sema/suggest.h"
#include "runtime/output/csv_writer.h"
#include "runtime/output/selected_columns.h"

namespace cdpm::driver {
namespace {

int g_interrupt_pipe[2] = {-1, -1};

extern "C" void OnInterrupt(int signal) {
  g_interrupted = signal;
  if (g_interrupt_pipe[1] >= 0) {
    const int saved_errno = errno;
    [[maybe_unused]] const ssize_t written = write(g_interrupt_pipe[1], "!", 1);
    errno = saved_errno;
  }
}

constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// What a path names, to tell whether two paths name one file: the device and
// inode of an existing file (a symbolic or hard link, `./m.cdpm` and `m.cdpm`
// are one file), else its canonical path.
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string canonical;

  explicit FileIdentity(const std::string& path) {
    struct stat info{};
    if (stat(path.c_str(), &info) == 0) {
      exists = true;
      device = info.st_dev;
      inode = info.st_ino;
      return;
    }
    std::error_code error;
    canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error).string();
    if (error) canonical = path;
  }
  bool operator==(const FileIdentity& other) const {
    return exists == other.exists && (exists ? device == other.device && inode == other.inode : canonical == other.canonical);
  }
};

}  // namespace

volatile std::sig_atomic_t g_interrupted = 0;

int InterruptDescriptor() { return g_interrupt_pipe[0]; }

SignalHandlers::SignalHandlers() {
  static_assert(std::size(kInterruptSignals) == std::size(decltype(previous_){}));
  g_interrupted = 0;
  if (pipe2(g_interrupt_pipe, O_CLOEXEC | O_NONBLOCK) != 0) g_interrupt_pipe[0] = g_interrupt_pipe[1] = -1;
  struct sigaction action{};
  action.sa_handler = OnInterrupt;  // no SA_RESTART: a blocking call returns EINTR
  sigemptyset(&action.sa_mask);
  for (int signal : kInterruptSignals) sigaddset(&action.sa_mask, signal);
  for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i) {
    sigaction(kInterruptSignals[i], &action, &previous_[i]);
  }
}

SignalHandlers::~SignalHandlers() {
  for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i) sigaction(kInterruptSignals[i], &previous_[i], nullptr);
  for (int& fd : g_interrupt_pipe) {
    if (fd >= 0) close(fd);
    fd = -1;
  }
}

namespace {

// The entries of a comma-separated option, empty ones left out.
std::vector<std::string> ListEntries(const std::string& list) {
  std::vector<std::string> entries;
  std::size_t start = 0;
  while (start < list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    if (comma > start) entries.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return entries;
}

}  // namespace

std::optional<std::vector<std::size_t>> PlotColumns(const std::string& list, const runtime::ResultLayout& layout) {
  std::vector<std::size_t> columns;
  for (const std::string& name : ListEntries(list)) {
    auto found = std::find(layout.names.begin(), layout.names.end(), name);
    if (found == layout.names.end()) {
      Report(DiagnosticId::PlotVarsUnknown, name, sema::SuggestionSuffix(name, layout.names));
      return std::nullopt;
    }
    columns.push_back(static_cast<std::size_t>(found - layout.names.begin()));
  }
  return columns;
}

std::optional<std::vector<std::size_t>> SelectedVars(const std::string& list, const runtime::ResultLayout& layout) {
  std::vector<std::size_t> columns;
  std::vector<bool> taken(layout.names.size(), false);
  for (const std::string& entry : ListEntries(list)) {
    const bool pattern = entry.find('*') != std::string::npos;
    bool matched = false;
    for (std::size_t i = 0; i < layout.names.size(); ++i) {
      if (pattern ? !runtime::MatchesColumnPattern(entry, layout.names[i]) : layout.names[i] != entry) continue;
      matched = true;
      if (!taken[i]) columns.push_back(i);
      taken[i] = true;
    }
    if (matched) continue;
    if (pattern) {
      Report(DiagnosticId::VarsPatternUnmatched, entry);
    } else {
      Report(DiagnosticId::VarsUnknown, entry, sema::SuggestionSuffix(entry, layout.names));
    }
    return std::nullopt;
  }
  return columns;
}

int ReportRunEnd(const runtime::RunOutcome& outcome, const std::string& culprit, bool speaks, bool signal_fails) {
  switch (outcome.end) {
    case runtime::RunEnd::Completed:
      if (speaks && outcome.terminated) {
        Report(DiagnosticId::RunTerminated, culprit + runtime::TerminationText(*outcome.terminated));
      }
      return kExitSuccess;
    case runtime::RunEnd::SolverFailed:
      if (speaks) {
        Report(DiagnosticId::SolverFailed, culprit + runtime::FailureMessage(outcome.failure));
        if (!outcome.failure.remedy.empty()) Report(DiagnosticId::SolverFailureRemedy, outcome.failure.remedy);
      }
      return kExitSolverFailed;
    case runtime::RunEnd::Interrupted:
    {
      const int signal = outcome.signal > 0 ? outcome.signal : SIGINT;
      if (!signal_fails) {
        if (speaks) Report(DiagnosticId::RunInterrupted, sigabbrev_np(signal), outcome.time_reached);
        return kExitSignalBase + signal;
      }
      if (speaks) {
        Report(DiagnosticId::SolverFailed,
               fmt::format("{}interrupted by SIG{} at t = {:.10g}", culprit, sigabbrev_np(signal), outcome.time_reached));
      }
      return kExitSolverFailed;
    }
    case runtime::RunEnd::OutputFailed:
      if (speaks) Report(DiagnosticId::OutputRefused, outcome.output_error);
      return kExitUsage;
  }
  return kExitUsage;
}

bool CheckOutputsAreNotInputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                              DiagnosticEngine& diagnostics) {
  const SourceManager& sources = diagnostics.sources();
  for (const auto& [option, path] : outputs) {
    const FileIdentity output(path);
    for (std::size_t i = 0; i < sources.file_count(); ++i) {
      const std::string& input = sources.file(static_cast<FileId>(i)).path;
      if (FileIdentity(input) == output) {
        diagnostics.Emit(SourceSpan{}, DiagnosticId::OutputIsInput, option, path,
                         i == 0 ? "the model file" : "the imported file", input);
        return false;
      }
    }
  }
  for (const auto& [option, path] : outputs) {
    if (option != "-o") continue;
    for (const auto& [plot_option, plot] : outputs) {
      if (plot_option == "--plot" && FileIdentity(path) == FileIdentity(plot)) {
        diagnostics.Emit(SourceSpan{}, DiagnosticId::OutputsSameFile, path, plot);
        return false;
      }
    }
  }
  return true;
}

void DiagnosticPrinter::Flush() {
  const std::vector<Diagnostic>& all = diagnostics_.diagnostics();
  for (; printed_ < all.size(); ++printed_) {
    RenderConsole(diagnostics_.sources(), all[printed_], std::cerr, ConsoleStyle{StderrWantsColor()});
  }
}

int DiagnosticPrinter::FailureCode() {
  const std::vector<Diagnostic>& all = diagnostics_.diagnostics();
  const bool usage = std::any_of(all.begin() + static_cast<std::ptrdiff_t>(printed_), all.end(),
                                 [](const Diagnostic& d) { return IsUsageError(d.id); });
  Flush();
  return usage ? kExitUsage : kExitModelErrors;
}

}  // namespace cdpm::driver
