// `cdpm run FILE`: compile a model or an application and simulate it with the
// SimulatorManager, writing results as CSV (docs/output.md).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "compiler/driver/solver_type_option.h"
#include "compiler/link/link_application.h"
#include "compiler/sema/load_program.h"
#include "compiler/sema/suggest.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"
#include "runtime/output/plot_writer.h"
#include "runtime/output/progress_bar.h"

namespace cdpm::driver {
namespace {

// A run interrupted by signal N exits with 128 + N, as shells report it.
constexpr int kExitSignalBase = 128;

struct RunOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;
  std::string app;
  std::string solver;
  std::string solver_type;
  std::vector<std::string> settings;  // --set Property=Value
  std::optional<double> rtol, atol;
  std::vector<std::string> params;    // --param NAME=VALUE
  std::optional<double> stop, step, fs, output_step;
  bool adaptive = false;
  bool event_rows = false;
  std::string output;
  bool stats = false;
  bool realtime = false;
  std::string plot;
  std::string plot_vars;
};

// The signal that interrupted the run, 0 until one does; then the read end of
// g_interrupt_pipe becomes readable, to wake a real-time sleep at once.
volatile std::sig_atomic_t g_interrupted = 0;
int g_interrupt_pipe[2] = {-1, -1};

extern "C" void OnInterrupt(int signal) {
  g_interrupted = signal;
  if (g_interrupt_pipe[1] >= 0) {
    const int saved_errno = errno;
    [[maybe_unused]] const ssize_t written = write(g_interrupt_pipe[1], "!", 1);
    errno = saved_errno;
  }
}

// The layout columns `--plot-vars` names; all when empty.
std::optional<std::vector<std::size_t>> PlotColumns(const std::string& list, const runtime::ResultLayout& layout) {
  std::vector<std::size_t> columns;
  std::size_t start = 0;
  while (start < list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string name = list.substr(start, comma - start);
    start = comma + 1;
    if (name.empty()) continue;
    auto found = std::find(layout.names.begin(), layout.names.end(), name);
    if (found == layout.names.end()) {
      Report(DiagnosticId::PlotVarsUnknown, name, sema::SuggestionSuffix(name, layout.names));
      return std::nullopt;
    }
    columns.push_back(static_cast<std::size_t>(found - layout.names.begin()));
  }
  return columns;
}

// ---- Running -----------------------------------------------------------------

// SIGINT, SIGTERM, SIGHUP and SIGQUIT end the run the same way: the handler
// only records the signal; the run finishes its row, marks the results and
// renames them into place, and cdpm exits with 128 + the signal.
constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

class SignalHandlers {
 public:
  SignalHandlers() {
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
  ~SignalHandlers() {
    for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i) sigaction(kInterruptSignals[i], &previous_[i], nullptr);
    for (int& fd : g_interrupt_pipe) {
      if (fd >= 0) close(fd);
      fd = -1;
    }
  }
  SignalHandlers(const SignalHandlers&) = delete;
  SignalHandlers& operator=(const SignalHandlers&) = delete;

 private:
  struct sigaction previous_[std::size(kInterruptSignals)]{};
};

int ReportOutcome(const runtime::RunOutcome& outcome, const runtime::SimulatorManager& manager, const RunOptions& options) {
  const runtime::RunStatistics& statistics = manager.statistics();
  if (options.stats) std::cerr << runtime::FormatStatistics(statistics);
  if (statistics.realtime && statistics.not_realtime_cycles > 0) {
    Report(DiagnosticId::NotRealTime, statistics.not_realtime_cycles, statistics.cycles, manager.grid().cycle_period());
  }
  switch (outcome.end) {
    case runtime::RunEnd::Completed:
      if (outcome.terminated) Report(DiagnosticId::RunTerminated, runtime::TerminationText(*outcome.terminated));
      return kExitSuccess;
    case runtime::RunEnd::SolverFailed:
      Report(DiagnosticId::SolverFailed, runtime::FailureMessage(outcome.failure));
      if (!outcome.failure.remedy.empty()) Report(DiagnosticId::SolverFailureRemedy, outcome.failure.remedy);
      return kExitSolverFailed;
    case runtime::RunEnd::Interrupted:
    {
      const int signal = outcome.signal > 0 ? outcome.signal : SIGINT;
      Report(DiagnosticId::RunInterrupted, sigabbrev_np(signal), outcome.time_reached);
      return kExitSignalBase + signal;
    }
    case runtime::RunEnd::OutputFailed:
      Report(DiagnosticId::OutputRefused, outcome.output_error);
      return kExitUsage;
  }
  return kExitUsage;
}

// The signal handlers are installed before it is called (RunCommand).
int Simulate(const RunOptions& options, runtime::SimulatorManager& manager) {
  const std::optional<std::vector<std::size_t>> plot_columns = PlotColumns(options.plot_vars, manager.layout());
  if (!plot_columns) return kExitUsage;
  runtime::OutputSink sink;
  if (!options.output.empty()) {
    if (runtime::MaybeRefusal refusal = sink.Open(options.output)) {
      ReportRefusal(*refusal);
      return kExitUsage;
    }
  }
  runtime::CsvWriter csv(sink);
  manager.AddObserver(csv);
  std::optional<runtime::ProgressBar> progress;
  if (runtime::ProgressBar::Wanted()) manager.AddObserver(progress.emplace());
  std::optional<runtime::PlotWriter> plot;
  if (!options.plot.empty()) manager.AddObserver(plot.emplace(options.plot, *plot_columns));

  const runtime::RunOutcome outcome = manager.Run();
  const int code = ReportOutcome(outcome, manager, options);
  if (plot && !plot->error().empty()) {
    Report(DiagnosticId::OutputRefused, plot->error());
    return code == kExitSuccess ? kExitUsage : code;
  }
  return code;
}

bool HasControlCharacter(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const unsigned char byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  });
}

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

// -o and --plot must not name a file the run reads (the model file, one of its
// imports) or each other; checked after loading, before anything is written.
bool CheckOutputsAreNotInputs(const RunOptions& options, DiagnosticEngine& diagnostics) {
  const SourceManager& sources = diagnostics.sources();
  std::vector<std::pair<std::string, std::string>> outputs;  // (option, path)
  if (!options.output.empty()) outputs.emplace_back("-o", options.output);
  if (!options.plot.empty()) outputs.emplace_back("--plot", options.plot);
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
  if (outputs.size() == 2 && FileIdentity(options.output) == FileIdentity(options.plot)) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::OutputsSameFile, options.output, options.plot);
    return false;
  }
  return true;
}

// Checks what can be checked before compiling anything: the file, the output
// paths, the option values; false after reporting the first problem.
bool CheckOptionsEarly(const RunOptions& options) {
  std::error_code error;
  if (!std::filesystem::exists(options.file, error)) {
    Report(DiagnosticId::CannotReadFile, options.file, "no such file");
    return false;
  }
  if (std::filesystem::is_directory(options.file, error)) {
    Report(DiagnosticId::CannotReadFile, options.file, "it is a directory");
    return false;
  }
  if (access(options.file.c_str(), R_OK) != 0) {
    Report(DiagnosticId::CannotReadFile, options.file, std::strerror(errno));
    return false;
  }
  if (!options.output.empty()) {
    if (runtime::MaybeRefusal refusal = runtime::OutputSink::CheckWritable(options.output)) {
      ReportRefusal(*refusal);
      return false;
    }
  }
  if (!options.plot.empty()) {
    if (HasControlCharacter(options.plot)) {
      Report(DiagnosticId::PlotNameControlCharacters);
      return false;
    }
    const std::string bad_name = runtime::PlotWriter::CheckFileName(options.plot);
    if (!bad_name.empty()) {
      Report(DiagnosticId::OutputRefused, bad_name);
      return false;
    }
    if (runtime::MaybeRefusal refusal = runtime::OutputSink::CheckWritable(options.plot, "the plot")) {
      ReportRefusal(*refusal);
      return false;
    }
  } else if (!options.plot_vars.empty()) {
    Report(DiagnosticId::PlotVarsWithoutPlot);
    return false;
  }
  if (!options.solver.empty() && runtime::AlgorithmCatalogue::Instance().Find(options.solver) == nullptr) {
    const SourceManager no_sources;
    DiagnosticEngine unknown(no_sources);
    link::FindAlgorithm(options.solver, unknown);
    RenderDiagnostics(unknown);
    return false;
  }
  // 0 is the manager's word for "every process cycle"; on the command line
  // it would be a row every zero seconds.
  if (options.output_step && *options.output_step <= 0) {
    Report(DiagnosticId::OutputStepNotPositive, *options.output_step);
    return false;
  }
  return true;
}

// The request the options make, for the link library.
link::RunOverrides Request(const RunOptions& options) {
  link::RunOverrides request;
  request.file = options.file;
  request.model = options.model;
  request.app = options.app;
  request.solver = options.solver;
  request.solver_type = ParseSolverType(options.solver_type);
  request.properties = options.settings;
  request.params = options.params;
  request.rtol = options.rtol;
  request.atol = options.atol;
  request.stop = options.stop;
  request.step = options.step;
  request.fs = options.fs;
  request.output_step = options.output_step;
  request.adaptive = options.adaptive;
  request.realtime = options.realtime;
  return request;
}

// Prints the diagnostics collected since the last call.
class DiagnosticPrinter {
 public:
  explicit DiagnosticPrinter(const DiagnosticEngine& diagnostics) : diagnostics_(diagnostics) {}
  void Flush() {
    const std::vector<Diagnostic>& all = diagnostics_.diagnostics();
    for (; printed_ < all.size(); ++printed_) {
      RenderConsole(diagnostics_.sources(), all[printed_], std::cerr, ConsoleStyle{StderrWantsColor()});
    }
  }
  // After a step failed: 2 when it was the command line's fault, else 1.
  int FailureCode() {
    const std::vector<Diagnostic>& all = diagnostics_.diagnostics();
    const bool usage = std::any_of(all.begin() + static_cast<std::ptrdiff_t>(printed_), all.end(),
                                   [](const Diagnostic& d) { return IsUsageError(d.id); });
    Flush();
    return usage ? kExitUsage : kExitModelErrors;
  }

 private:
  const DiagnosticEngine& diagnostics_;
  std::size_t printed_ = 0;
};

// Load, compile, link, run, report.
int RunCommand(const RunOptions& options) {
  if (!CheckOptionsEarly(options)) return kExitUsage;
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  DiagnosticPrinter printer(diagnostics);
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  if (!program) return printer.FailureCode();
  if (!CheckOutputsAreNotInputs(options, diagnostics)) return printer.FailureCode();
  const link::RunOverrides request = Request(options);
  const std::optional<link::RunTarget> target = link::ChooseRunTarget(*program, request, diagnostics);
  if (!target) return printer.FailureCode();
  if (!options.solver_type.empty() && !request.solver_type) {
    printer.Flush();
    Report(DiagnosticId::BadSolverType, options.solver_type);
    return kExitUsage;
  }
  const std::optional<link::Algorithms> algorithms = link::ChooseAlgorithms(target->application, request, diagnostics);
  if (!algorithms) return printer.FailureCode();
  const std::optional<std::vector<link::ComponentCode>> code =
      link::CompileComponents(*program, *target, *algorithms, diagnostics);
  if (!code) return printer.FailureCode();
  printer.Flush();
  std::optional<link::RunPlan> plan = link::LinkApplication(*target, program->models, *code, request, diagnostics);
  if (!plan) return printer.FailureCode();
  // Installed before the manager is set up, which takes the handlers'
  // descriptor, and before the results file is made, so that no
  // signal can end cdpm and leave that file half made.
  const SignalHandlers handlers;
  plan->settings.interrupt_flag = &g_interrupted;
  plan->settings.interrupt_fd = g_interrupt_pipe[0];
  plan->settings.event_rows = options.event_rows;
  runtime::SimulatorManager manager;
  if (runtime::MaybeRefusal refusal = manager.Setup(plan->settings, std::move(plan->components), std::move(plan->routes))) {
    ReportRefusal(*refusal);
    return kExitUsage;
  }
  for (const std::string& note : manager.StartNotes(plan->adaptive_off_hint)) Report(DiagnosticId::RunStartNote, note);
  return Simulate(options, manager);
}

void InstallRun(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Compile and simulate a model or an application; write CSV results");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  CLI::Option* model = command->add_option("--model", options->model, "the model to run in the default application");
  command->add_option("--app", options->app, "the application to run")->excludes(model);
  command->add_option("--solver", options->solver, "the ODE or DAE algorithm (by its kind), overriding the application's");
  AddSolverTypeOption(*command, options->solver_type);
  // One value per occurrence, so that `--set A=1 FILE` leaves FILE alone.
  command->add_option("--set", options->settings, "an integrator property, Property=Value; repeatable")
      ->allow_extra_args(false);
  command->add_option("--rtol", options->rtol, "RelativeTolerance");
  command->add_option("--atol", options->atol, "AbsoluteTolerance");
  command->add_option("--param", options->params, "a parameter, start value or input default, NAME=VALUE; repeatable")
      ->allow_extra_args(false);
  command->add_option("--stop", options->stop, "StopTime, s");
  command->add_option("--step", options->step, "TimeStep, s");
  command->add_option("--fs", options->fs, "process frequency, Hz");
  command->add_flag("--adaptive", options->adaptive, "AdaptiveTimeStep = true");
  command->add_option("--output-step", options->output_step, "interval between result rows, s (default 1/fs)");
  command->add_flag("--event-rows", options->event_rows, "also a row just before and one just after each event, at its time");
  command->add_option("-o", options->output, "results file (default: standard output)");
  command->add_flag("--stats", options->stats, "print solver statistics to standard error at the end");
  command->add_flag("--realtime", options->realtime, "pace cycles to the wall clock; report NotRealTime cycles");
  command->add_option("--plot", options->plot, "also draw the results against time (.svg or .png)");
  command->add_option("--plot-vars", options->plot_vars, "the variables to plot, comma-separated");
  command->callback([options, &exit_code] { exit_code = RunCommand(*options); });
}

const CommandRegistrar registrar(20, InstallRun);

}  // namespace
}  // namespace cdpm::driver
