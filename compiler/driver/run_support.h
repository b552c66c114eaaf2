#pragma once

// What `cdpm run` shares between running an application or model
// (run_command.cpp) and running a system (run_system.cpp): the options, the
// signal handlers, the diagnostics printed as the run goes.

#include <csignal>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "runtime/manager/observer.h"

namespace cdpm::driver {

// A run interrupted by signal N exits with 128 + N, as shells report it.
constexpr int kExitSignalBase = 128;

struct RunOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;
  std::string app;
  std::string system;
  std::string solver;
  std::string solver_type;
  std::vector<std::string> settings;  // --set Property=Value
  std::optional<double> rtol, atol;
  std::vector<std::string> params;    // --param NAME=VALUE
  std::optional<double> stop, step, fs, output_step;
  bool adaptive = false;
  bool event_rows = false;
  std::string output;
  bool split_results = false;
  std::optional<long long> threads;
  bool stats = false;
  bool realtime = false;
  std::string plot;
  std::string plot_vars;
  std::string vars;  // --vars: the result columns to write; empty: all
};

// The signal that interrupted the run, 0 until one does; then the descriptor
// InterruptDescriptor() becomes readable, to wake a real-time sleep at once.
extern volatile std::sig_atomic_t g_interrupted;
int InterruptDescriptor();

// SIGINT, SIGTERM, SIGHUP and SIGQUIT end the run the same way: the handler
// only records the signal; the run finishes its row, marks the results and
// renames them into place, and cdpm exits with 128 + the signal.
class SignalHandlers {
 public:
  SignalHandlers();
  ~SignalHandlers();
  SignalHandlers(const SignalHandlers&) = delete;
  SignalHandlers& operator=(const SignalHandlers&) = delete;

 private:
  struct sigaction previous_[4]{};
};

// The layout columns `--plot-vars` names; all when empty.
std::optional<std::vector<std::size_t>> PlotColumns(const std::string& list, const runtime::ResultLayout& layout);

// The layout columns `--vars` names, in the order given: each a column's
// name or a pattern whose '*' stands for any text (`T[*]`), a column at most
// once; none after reporting a name or pattern that matches nothing.
std::optional<std::vector<std::size_t>> SelectedVars(const std::string& list, const runtime::ResultLayout& layout);

// How a run ended, as an exit code and, when `speaks`, a message; a failure
// or termination is told with `culprit` before it ("application 'plant',
// component 'motor': "; empty for a single application). With
// `signal_fails` (a system over MPI ranks) a signal fails the applications of
// the rank it reached: exit 3, not 128 + N.
int ReportRunEnd(const runtime::RunOutcome& outcome, const std::string& culprit, bool speaks, bool signal_fails);

// The files a run writes must not be ones it reads (the model file, one of its
// imports) or each other; checked after loading, before anything is written.
// `outputs` holds (option, path) pairs.
bool CheckOutputsAreNotInputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                              DiagnosticEngine& diagnostics);

// Prints the diagnostics collected since the last call.
class DiagnosticPrinter {
 public:
  explicit DiagnosticPrinter(const DiagnosticEngine& diagnostics) : diagnostics_(diagnostics) {}
  void Flush();
  // After a step failed: 2 when it was the command line's fault, else 1.
  int FailureCode();

 private:
  const DiagnosticEngine& diagnostics_;
  std::size_t printed_ = 0;
};

}  // namespace cdpm::driver
