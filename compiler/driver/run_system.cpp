#include "compiler/driver/run_system.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "compiler/link/link_system.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"
#include "runtime/output/plot_writer.h"
#include "runtime/output/progress_bar.h"
#include "runtime/output/selected_columns.h"
#include "runtime/system/mpi_transport.h"
#include "runtime/system/system_runner.h"
#include "runtime/system/transport.h"

namespace cdpm::driver {
namespace {

std::optional<int> EnvironmentNumber(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0) return std::nullopt;
  return static_cast<int>(value);
}

// The transport of this run: MPI when mpirun started cdpm (`session` then
// keeps MPI up while the transport is used), else within this process; none
// after reporting why not.
std::unique_ptr<runtime::Transport> ChooseTransport(const Launch& launch,
                                                    std::unique_ptr<runtime::MpiSession>& session) {
  if (!launch.mpirun) return runtime::MakeInProcessTransport();
  std::string error;
  session = runtime::MpiSession::Start(error);
  std::unique_ptr<runtime::Transport> transport = session ? session->MakeTransport(error) : nullptr;
  if (!transport && launch.rank == 0) Report(DiagnosticId::MpiRefused, error);
  return transport;
}

// "application 'plant', component 'motor'": who ended the run.
std::string Culprit(const runtime::SystemOutcome& result) {
  std::string text = "application '" + result.application + "'";
  if (!result.component.empty()) text += ", component '" + result.component + "'";
  return text;
}

// The exit code, and on rank 0 the messages and statistics.
int ReportSystemOutcome(const runtime::SystemOutcome& result, const runtime::SystemRunner& runner,
                        const RunOptions& options, const Launch& launch, const std::vector<double>& cycle_periods) {
  const runtime::RunOutcome& outcome = result.outcome;
  const bool speaks = launch.rank == 0;
  if (speaks) {
    const std::vector<runtime::ApplicationStatistics>& statistics = runner.statistics();
    for (std::size_t i = 0; i < statistics.size(); ++i) {
      const runtime::ApplicationStatistics& application = statistics[i];
      if (options.stats) {
        std::cerr << "application '" << application.name << "' (rank " << application.rank << "):\n"
                  << runtime::FormatStatistics(application.statistics);
      }
      if (application.statistics.realtime && application.statistics.not_realtime_cycles > 0) {
        Report(DiagnosticId::ApplicationNotRealTime, application.name, application.statistics.not_realtime_cycles,
               application.statistics.cycles, cycle_periods.at(i));
      }
    }
  }
  if (speaks && options.stats) {
    const runtime::SystemStatistics& system = runner.system_statistics();
    std::cerr << fmt::format(
        "system: {} periods, {} exchanges, {:.6g} s exchanging ({:.3g} s per instant, the longest {:.3g} s)\n",
        system.periods, system.exchanges, system.exchange_seconds, system.MeanExchangeSeconds(),
        system.max_exchange_seconds);
  }
  // Over ranks a signal fails the applications of the rank it reached.
  return ReportRunEnd(outcome, Culprit(result) + ": ", speaks, launch.mpirun);
}

// The results files of a system, opened on rank 0; the CSV writers observe the runner.
class SystemOutputs {
 public:
  // False after reporting a refusal.
  // `vars`: the combined columns to write; none: all.
  bool Open(const RunOptions& options, const ir::System& system, runtime::SystemRunner& runner,
            std::optional<std::vector<std::size_t>> vars) {
    if (!options.split_results) {
      runtime::OutputSink& sink = sinks_.emplace_back(std::make_unique<runtime::OutputSink>()).operator*();
      if (!options.output.empty() && !Refused(sink.Open(options.output))) return false;
      runtime::CsvWriter& csv = *writers_.emplace_back(std::make_unique<runtime::CsvWriter>(sink));
      if (vars) {
        runner.AddObserver(selected_.emplace(csv, std::move(*vars)));
      } else {
        runner.AddObserver(csv);
      }
    } else {
      for (std::size_t i = 0; i < system.members.size(); ++i) {
        runtime::OutputSink& sink = *sinks_.emplace_back(std::make_unique<runtime::OutputSink>());
        if (!Refused(sink.Open(SplitResultsPath(options.output, system.members[i].name)))) return false;
        runner.AddApplicationObserver(i, *writers_.emplace_back(std::make_unique<runtime::CsvWriter>(sink)));
      }
    }
    return true;
  }

 private:
  static bool Refused(const runtime::MaybeRefusal& refusal) {
    if (refusal) ReportRefusal(*refusal);
    return !refusal;
  }

  std::vector<std::unique_ptr<runtime::OutputSink>> sinks_;
  std::vector<std::unique_ptr<runtime::CsvWriter>> writers_;
  std::optional<runtime::SelectedColumns> selected_;
};

// What can be checked before linking: the options a system does not take.
bool CheckSystemOptions(const RunOptions& options, const ir::System& system, DiagnosticEngine& diagnostics) {
  if (options.event_rows) {
    Report(DiagnosticId::EventRowsInSystem);
    return false;
  }
  if (options.split_results && !options.plot.empty()) {
    Report(DiagnosticId::PlotWithSplitResults);
    return false;
  }
  if (options.split_results && !options.vars.empty()) {
    Report(DiagnosticId::VarsWithSplitResults);
    return false;
  }
  if (!options.split_results) return true;
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const ir::SystemMember& member : system.members) {
    const std::string path = SplitResultsPath(options.output, member.name);
    if (runtime::MaybeRefusal refusal = runtime::OutputSink::CheckWritable(path)) {
      ReportRefusal(*refusal);
      return false;
    }
    outputs.emplace_back("-o", path);
  }
  return CheckOutputsAreNotInputs(outputs, diagnostics);
}

}  // namespace

Launch DetectLaunch() {
  Launch launch;
  launch.mpirun = runtime::LaunchedByMpirun();
  if (!launch.mpirun) return launch;
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (const std::optional<int> rank = EnvironmentNumber(name)) {
      launch.rank = *rank;
      break;
    }
  }
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const std::optional<int> size = EnvironmentNumber(name)) {
      launch.size = *size;
      break;
    }
  }
  return launch;
}

std::string SplitResultsPath(const std::string& output, const std::string& member) {
  const std::filesystem::path path(output);
  std::filesystem::path named = path;
  named.replace_filename(path.stem().string() + "." + member + path.extension().string());
  return named.string();
}

int RunSystem(const RunOptions& options, const Launch& launch, const ir::Program& program, const ir::System& system,
              const link::RunOverrides& request, DiagnosticEngine& diagnostics, DiagnosticPrinter& printer) {
  printer.Flush();
  if (!CheckSystemOptions(options, system, diagnostics)) {
    printer.Flush();
    return kExitUsage;
  }
  std::optional<link::SystemPlan> plan = link::LinkSystem(program, system, request, options.split_results, diagnostics);
  if (!plan) return printer.FailureCode();
  printer.Flush();
  std::unique_ptr<runtime::MpiSession> session;  // destroyed after the transport and the runner
  const std::unique_ptr<runtime::Transport> transport = ChooseTransport(launch, session);
  if (!transport) return kExitUsage;
  // Installed before the runner is set up, which takes the handlers'
  // descriptor, and before the results files are made.
  const SignalHandlers handlers;
  plan->settings.threads = static_cast<unsigned>(options.threads.value_or(0));
  plan->settings.interrupt_flag = &g_interrupted;
  plan->settings.interrupt_fd = InterruptDescriptor();
  std::vector<double> cycle_periods;
  for (std::size_t i = 0; i < plan->applications.size(); ++i) {
    const runtime::SystemApplicationSetup& application = plan->applications[i];
    cycle_periods.push_back(1.0 / application.settings.timing.fs);
    if (launch.rank != 0) continue;
    for (const std::string& note : runtime::SimulatorManager::StartNotes(
             application.settings, application.components, !application.routes.empty(), plan->adaptive_off_hints[i])) {
      Report(DiagnosticId::RunStartNote, "application '" + application.name + "': " + note);
    }
  }
  runtime::SystemRunner runner(*transport);
  if (runtime::MaybeRefusal refusal =
          runner.Setup(plan->settings, std::move(plan->applications), std::move(plan->routes))) {
    if (launch.rank == 0) ReportRefusal(*refusal);
    return kExitUsage;
  }
  SystemOutputs outputs;
  std::optional<runtime::ProgressBar> progress;
  std::optional<runtime::PlotWriter> plot;
  // Rank 0 alone opens the results; when it cannot, the others are already
  // waiting in the run's first collective and must be ended with it.
  const auto give_up = [&session]() {
    if (session) session->AbortAllRanks(kExitUsage);
    return kExitUsage;
  };
  if (transport->rank() == 0) {
    std::optional<std::vector<std::size_t>> vars;
    if (!options.vars.empty() && !(vars = SelectedVars(options.vars, runner.layout()))) return give_up();
    if (!outputs.Open(options, system, runner, std::move(vars))) return give_up();
    if (runtime::ProgressBar::Wanted()) {
      if (options.split_results) {
        runner.AddApplicationObserver(0, progress.emplace());
      } else {
        runner.AddObserver(progress.emplace());
      }
    }
    if (!options.plot.empty()) {
      const std::optional<std::vector<std::size_t>> columns = PlotColumns(options.plot_vars, runner.layout());
      if (!columns) return give_up();
      runner.AddObserver(plot.emplace(options.plot, *columns));
    }
  }
  const runtime::SystemOutcome outcome = runner.Run();
  const int code = ReportSystemOutcome(outcome, runner, options, launch, cycle_periods);
  if (plot && !plot->error().empty()) {
    Report(DiagnosticId::OutputRefused, plot->error());
    return code == kExitSuccess ? kExitUsage : code;
  }
  return code;
}

}  // namespace cdpm::driver
