#pragma once

// What a run reports with `--stats`: per component the integrator's work, per
// cycle InternalStepsPerCycle and CPU time, and the NotRealTime count.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cdpm::runtime {

struct ComponentStatistics {
  std::string name;  // empty for a single model run
  std::string algorithm;
  std::size_t steps = 0;  // internal steps
  std::size_t rhs_evaluations = 0;
  std::size_t jacobian_evaluations = 0;
  std::size_t failures = 0;  // rejected step attempts and failed advances
  std::size_t last_cycle_steps = 0;  // InternalStepsPerCycle of the last cycle
  std::size_t min_cycle_steps = 0;
  std::size_t max_cycle_steps = 0;
  std::size_t state_sets = 0;      // dynamic state selection (CompiledModel::state_sets)
  std::size_t state_switches = 0;  // switches of a state set's states during the run, summed over its sets
  bool has_events = false;         // CompiledModel::has_events()
  std::size_t state_events = 0;    // located (or late-detected) state crossings handled
  std::size_t time_events = 0;
  std::size_t event_iterations = 0;  // evaluations of relations and conditions during events
};

// A `when` block's terminate("reason") ended the run at `time`.
struct Termination {
  double time = 0;
  std::string component;  // "model 'Ball'" or "component 'ball'"
  std::string when_text;  // "when v < 0.01"
  std::string location;   // "ball.cdpm:12:5" ("" when unknown)
  std::string reason;
};

// "terminated at t = 4.2 by when at ball.cdpm:12:5: at rest".
std::string TerminationText(const Termination& termination);

struct RunStatistics {
  std::vector<ComponentStatistics> components;
  std::size_t sync_steps = 0;
  std::size_t cycles = 0;
  double simulated_seconds = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;      // process CPU time of the run
  double compute_seconds = 0;  // summed cycle compute times (see CycleReport)
  double last_cycle_seconds = 0;
  double max_cycle_seconds = 0;
  bool realtime = false;
  std::size_t not_realtime_cycles = 0;  // cycles that overran 1/fs when paced
  std::optional<Termination> terminated;

  double MeanCycleSeconds() const { return cycles == 0 ? 0 : compute_seconds / static_cast<double>(cycles); }
  // Simulated time over wall time (or CPU time); 0 when none was measured.
  double RealTimeFactor() const { return wall_seconds > 0 ? simulated_seconds / wall_seconds : 0; }
  double CpuRealTimeFactor() const { return cpu_seconds > 0 ? simulated_seconds / cpu_seconds : 0; }
};

// The `--stats` text: a few lines, lower-case keys, ending with a newline.
std::string FormatStatistics(const RunStatistics& statistics);

}  // namespace cdpm::runtime
