#include "runtime/manager/run_statistics.h"

#include <fmt/format.h>

namespace cdpm::runtime {

std::string TerminationText(const Termination& t) {
  const std::string by = t.location.empty() ? "`" + t.when_text + "`" : "when at " + t.location;
  return fmt::format("terminated at t = {:.10g} by {}: {}", t.time, by, t.reason);
}

std::string FormatStatistics(const RunStatistics& s) {
  std::string text = "statistics:\n";
  for (const ComponentStatistics& c : s.components) {
    const std::string who = c.name.empty() ? c.algorithm : c.name + " (" + c.algorithm + ")";
    text += fmt::format(
        "  {}: steps {}, function evaluations {}, jacobian evaluations {}, failures {}, "
        "InternalStepsPerCycle {} (min {}, max {})",
        who, c.steps, c.rhs_evaluations, c.jacobian_evaluations, c.failures, c.last_cycle_steps, c.min_cycle_steps,
        c.max_cycle_steps);
    if (c.state_sets > 0) text += fmt::format(", state switches {}", c.state_switches);
    if (c.has_events) {
      text += fmt::format(", state events {}, time events {}, event iterations {}", c.state_events, c.time_events,
                          c.event_iterations);
    }
    text += "\n";
  }
  text += fmt::format("  sync steps {}, cycles {}, cycle time mean {:.3g} s, max {:.3g} s, last {:.3g} s\n",
                      s.sync_steps, s.cycles, s.MeanCycleSeconds(), s.max_cycle_seconds, s.last_cycle_seconds);
  text += fmt::format("  simulated {:.6g} s in {:.6g} s wall time ({:.4g}x real time), {:.6g} s cpu time ({:.4g}x)\n",
                      s.simulated_seconds, s.wall_seconds, s.RealTimeFactor(), s.cpu_seconds, s.CpuRealTimeFactor());
  if (s.realtime) text += fmt::format("  NotRealTime cycles {}\n", s.not_realtime_cycles);
  if (s.terminated) text += "  " + TerminationText(*s.terminated) + "\n";
  return text;
}

}  // namespace cdpm::runtime
