#pragma once

// A one-line progress bar on standard error: simulated time against StopTime
// and the sync-step rate, redrawn at most ten times a second. It draws only
// when standard error is a terminal, and without colour when NO_COLOR is set.

#include <chrono>
#include <cstddef>

#include "runtime/manager/observer.h"

namespace cdpm::runtime {

class ProgressBar final : public SimulationObserver {
 public:
  // Whether a bar would be drawn here: standard error is a terminal.
  static bool Wanted();

  ProgressBar();

  void OnStart(const ResultLayout& layout, double stop_time) override;
  bool OnRow(double) override { return true; }
  void OnCycle(const CycleReport& cycle) override;
  bool OnEnd(const RunOutcome& outcome) override;

 private:
  void Draw(double time, std::chrono::steady_clock::time_point now);

  double stop_time_ = 0;
  bool colour_ = true;
  std::size_t steps_ = 0;
  // A system's cycles carry no step counts (its applications may run on other ranks): no rate then.
  bool counts_steps_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace cdpm::runtime
