#pragma once

// The SimulatorManager's time grid: sync steps of TimeStep from 0, the last
// one shortened to end exactly at StopTime; cycles of 1/fs; output instants.

#include <cstdint>
#include "runtime/catalogue/algorithm_catalogue.h"
#include "runtime/refusal/refusal.h"

namespace cdpm::runtime {

struct TimingSettings {
  double time_step = 0.001;  // TimeStep, s
  double fs = 100;           // process frequency, Hz
  double stop_time = 10;     // StopTime, s
  double output_step = 0;    // interval between result rows; 0: one cycle (1/fs)
};

class TimeGrid {
 public:
  // The grid for `settings`, or the refusal that prevents one.
  static MaybeRefusal Make(const TimingSettings& settings, TimeGrid& grid);

  double time_step() const { return time_step_; }
  double stop_time() const { return stop_time_; }
  double cycle_period() const { return Span(steps_per_cycle_); }
  std::int64_t step_count() const { return step_count_; }       // sync steps to StopTime
  std::int64_t steps_per_cycle() const { return steps_per_cycle_; }
  std::int64_t steps_per_output() const { return steps_per_output_; }

  // The end of grid step `k`: Span(k), and exactly StopTime for the last.
  double Time(std::int64_t k) const { return k >= step_count_ ? stop_time_ : Span(k); }

  // The length of `k` TimeSteps, computed from k (never by adding steps): the
  // double nearest to k times TimeStep's shortest decimal (TimeStep 0.0005 is
  // 5/10^4, and 21 steps are 105/10^4: 0.0105), so that a time prints as the
  // short decimal it is. Computed exactly as (k·m)/10^e while k·m stays within
  // 2^53 and e within 22; beyond that, k·TimeStep in floating point.
  double Span(std::int64_t k) const;

 private:
  double time_step_ = 0;
  std::int64_t step_digits_ = 0;  // m of TimeStep = m/10^e; 0: no such exact form
  double step_scale_ = 1;         // 10^e
  double stop_time_ = 0;
  std::int64_t step_count_ = 0;
  std::int64_t steps_per_cycle_ = 1;
  std::int64_t steps_per_output_ = 1;
};

// Relative rounding allowed when a period must be a whole number of TimeSteps.
inline constexpr double kGridRounding = 1e-9;

}  // namespace cdpm::runtime
