#pragma once

// Results leave the SimulatorManager only through observers: the CSV writer,
// the plot, the progress bar. Solvers never see them.

#include <chrono>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/manager/run_statistics.h"

namespace cdpm::runtime {

// The result columns after `time`: a name and where its current value lives.
struct ResultLayout {
  std::vector<std::string> names;
  std::vector<const double*> values;
};

struct CycleReport {
  std::size_t index = 0;  // 0 for the first cycle
  double end_time = 0;
  std::span<const std::size_t> internal_steps;  // InternalStepsPerCycle, one per component
  // Time spent computing the cycle (real-time sleep excluded), by the
  // monotonic clock: a thread CPU clock costs microseconds a read on virtual
  // machines, more than a whole cycle of a small model.
  double compute_seconds = 0;
  std::chrono::steady_clock::time_point wall_clock;  // when the cycle ended
};

enum class RunEnd { Completed, SolverFailed, Interrupted, OutputFailed };

struct RunOutcome {
  RunEnd end = RunEnd::Completed;
  double time_reached = 0;
  IntegrationFailure failure;  // SolverFailed
  std::string failed_component;  // SolverFailed: the component's name, where known ("" for a single model)
  std::string output_error;    // OutputFailed: the observer's message
  int signal = 0;              // Interrupted: the signal, when the interrupt flag held one
  // Completed by a `when` block's terminate(reason), at terminated->time.
  std::optional<Termination> terminated;
};

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void OnStart(const ResultLayout& layout, double stop_time) = 0;
  // Called at every output instant, with the values in the layout current.
  // False stops the run; error() then says why.
  virtual bool OnRow(double time) = 0;
  virtual void OnCycle(const CycleReport&) {}
  // The last call; false when the observer could not finish its work.
  virtual bool OnEnd(const RunOutcome& outcome) = 0;
  virtual std::string error() const { return {}; }
};

}  // namespace cdpm::runtime
