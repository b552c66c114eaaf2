// `cdpm run FILE`: compile a model or an application and simulate it with the
// SimulatorManager, or a system of applications with the SystemRunner
// (run_system.cpp), writing results as CSV (docs/output.md).

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "compiler/driver/run_support.h"
#include "compiler/driver/run_system.h"
#include "compiler/driver/solver_type_option.h"
#include "compiler/link/link_application.h"
#include "compiler/sema/load_program.h"
#include "compiler/sema/suggest.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"
#include "runtime/output/plot_writer.h"
#include "runtime/output/progress_bar.h"
#include "runtime/output/selected_columns.h"
#include "runtime/system/mpi_transport.h"

namespace cdpm::driver {
namespace {

int ReportOutcome(const runtime::RunOutcome& outcome, const runtime::SimulatorManager& manager, const RunOptions& options) {
  const runtime::RunStatistics& statistics = manager.statistics();
  if (options.stats) std::cerr << runtime::FormatStatistics(statistics);
  if (statistics.realtime && statistics.not_realtime_cycles > 0) {
    Report(DiagnosticId::NotRealTime, statistics.not_realtime_cycles, statistics.cycles, manager.grid().cycle_period());
  }
  return ReportRunEnd(outcome, "", true, false);
}

// The signal handlers are installed before it is called (RunCommand).
int Simulate(const RunOptions& options, runtime::SimulatorManager& manager) {
  const std::optional<std::vector<std::size_t>> plot_columns = PlotColumns(options.plot_vars, manager.layout());
  if (!plot_columns) return kExitUsage;
  std::optional<std::vector<std::size_t>> vars;
  if (!options.vars.empty() && !(vars = SelectedVars(options.vars, manager.layout()))) return kExitUsage;
  runtime::OutputSink sink;
  if (!options.output.empty()) {
    if (runtime::MaybeRefusal refusal = sink.Open(options.output)) {
      ReportRefusal(*refusal);
      return kExitUsage;
    }
  }
  runtime::CsvWriter csv(sink);
  std::optional<runtime::SelectedColumns> selected;
  manager.AddObserver(vars ? static_cast<runtime::SimulationObserver&>(selected.emplace(csv, std::move(*vars))) : csv);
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
  if (options.threads && *options.threads < 1) {
    Report(DiagnosticId::ThreadsNotPositive, *options.threads);
    return false;
  }
  if (options.split_results && options.output.empty()) {
    Report(DiagnosticId::SplitResultsWithoutOutput);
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
  request.system = options.system;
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

// What the run writes, as (option, path).
std::vector<std::pair<std::string, std::string>> OutputFiles(const RunOptions& options) {
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!options.output.empty() && !options.split_results) outputs.emplace_back("-o", options.output);
  if (!options.plot.empty()) outputs.emplace_back("--plot", options.plot);
  return outputs;
}

// What only a system takes: --split-results, --threads, several MPI ranks.
// False after reporting that an application or model was given them.
bool CheckNoSystemOptions(const RunOptions& options, const Launch& launch, const ir::Program& program,
                          const link::RunTarget& target) {
  const char* kind = target.single_model ? "model" : "application";
  const std::string& name = target.single_model
                                ? program.models.at(target.application.components.front().model).name
                                : target.application.name;
  for (const auto& [given, option] : {std::pair{options.split_results, "--split-results"},
                                      std::pair{options.threads.has_value(), "--threads"}}) {
    if (!given) continue;
    Report(DiagnosticId::OptionNeedsSystem, option, options.file, kind, name);
    return false;
  }
  if (launch.size > 1) {
    Report(DiagnosticId::OnlySystemsOverRanks, kind, name, launch.size);
    return false;
  }
  return true;
}

// Load, compile, link, run, report.
int RunCommand(const RunOptions& options) {
  const Launch launch = DetectLaunch();
  // Under mpirun every rank runs this; rank 0 speaks for all of them.
  if (launch.rank != 0) std::cerr.setstate(std::ios::badbit);
  if (!CheckOptionsEarly(options)) return kExitUsage;
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  DiagnosticPrinter printer(diagnostics);
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  if (!program) return printer.FailureCode();
  if (!CheckOutputsAreNotInputs(OutputFiles(options), diagnostics)) return printer.FailureCode();
  const link::RunOverrides request = Request(options);
  const std::optional<link::RunChoice> choice = link::ChooseRun(*program, request, diagnostics);
  if (!choice) return printer.FailureCode();
  if (!options.solver_type.empty() && !request.solver_type) {
    printer.Flush();
    Report(DiagnosticId::BadSolverType, options.solver_type);
    return kExitUsage;
  }
  if (choice->system != nullptr) return RunSystem(options, launch, *program, *choice->system, request, diagnostics, printer);
  const std::optional<link::RunTarget>& target = choice->target;
  printer.Flush();
  if (!CheckNoSystemOptions(options, launch, *program, *target)) return kExitUsage;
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
  plan->settings.interrupt_fd = InterruptDescriptor();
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
  CLI::App* command = app.add_subcommand("run", "Compile and simulate a model, an application or a system; write CSV results");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  CLI::Option* model = command->add_option("--model", options->model, "the model to run in the default application");
  CLI::Option* app_option = command->add_option("--app", options->app, "the application to run")->excludes(model);
  // Whether `mpirun -n N cdpm run` can spread a system over ranks, and how to get it when not.
  const std::string system_help =
      runtime::MpiBuilt() ? "the system of applications to run (under mpirun, spread over the ranks)"
                          : "the system of applications to run; to spread it over ranks with mpirun, " +
                                std::string(runtime::kMpiNotBuilt);
  command->add_option("--system", options->system, system_help)->excludes(model, app_option);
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
  command->add_option("--vars", options->vars,
                      "the result columns to write, comma-separated; '*' stands for any text (T[*], pend.*)");
  command->add_flag("--split-results", options->split_results,
                    "a system: one results file per application, -o FILE with its name before the extension");
  command->add_option("--threads", options->threads, "a system: the most applications advanced at once (default: all)");
  command->add_flag("--stats", options->stats, "print solver statistics to standard error at the end");
  command->add_flag("--realtime", options->realtime, "pace cycles to the wall clock; report NotRealTime cycles");
  command->add_option("--plot", options->plot, "also draw the results against time (.svg or .png)");
  command->add_option("--plot-vars", options->plot_vars, "the variables to plot, comma-separated");
  command->callback([options, &exit_code] { exit_code = RunCommand(*options); });
}

const CommandRegistrar registrar(20, InstallRun);

}  // namespace
}  // namespace cdpm::driver
