#include "runtime/manager/time_grid.h"

#include <cmath>
#include <cstdio>

namespace cdpm::runtime {

namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

bool Positive(double value) { return std::isfinite(value) && value > 0; }

// `period` as a whole number of TimeSteps, within rounding; 0 when it is not one.
std::int64_t WholeSteps(double period, double time_step) {
  const double ratio = period / time_step;
  const double whole = std::round(ratio);
  if (whole < 1 || whole > kMaxTimeSteps) return 0;
  return std::fabs(ratio - whole) <= kGridRounding * whole ? static_cast<std::int64_t>(whole) : 0;
}

}  // namespace

std::optional<std::string> TimeGrid::Make(const TimingSettings& settings, TimeGrid& grid) {
  if (!Positive(settings.time_step)) return "TimeStep must be a positive number of seconds, not " + Number(settings.time_step);
  if (!Positive(settings.fs)) return "fs must be a positive frequency in Hz, not " + Number(settings.fs);
  if (!std::isfinite(settings.stop_time) || settings.stop_time < 0) {
    return "StopTime must be 0 or a positive number of seconds, not " + Number(settings.stop_time);
  }
  const double cycle = 1.0 / settings.fs;
  const std::int64_t steps_per_cycle = WholeSteps(cycle, settings.time_step);
  if (steps_per_cycle == 0) {
    return "the cycle 1/fs = " + Number(cycle) + " s must be a whole number of TimeSteps (" +
           Number(settings.time_step) + " s); change fs or TimeStep";
  }
  std::int64_t steps_per_output = steps_per_cycle;
  if (settings.output_step != 0) {
    if (!Positive(settings.output_step)) return "the output step must be a positive number of seconds, not " + Number(settings.output_step);
    steps_per_output = WholeSteps(settings.output_step, settings.time_step);
    if (steps_per_output == 0) {
      return "the output step " + Number(settings.output_step) + " s is not a multiple of TimeStep (" +
             Number(settings.time_step) + " s)";
    }
  }
  const double steps = settings.stop_time / settings.time_step;
  if (steps > kMaxTimeSteps) {
    return "StopTime " + Number(settings.stop_time) + " s is too many TimeSteps (" + Number(steps) + ") to count exactly";
  }
  const double nearest = std::round(steps);
  const bool whole = std::fabs(steps - nearest) <= kGridRounding * std::max(1.0, nearest);
  grid.time_step_ = settings.time_step;
  grid.stop_time_ = settings.stop_time;
  grid.step_count_ = static_cast<std::int64_t>(whole ? nearest : std::ceil(steps));
  grid.steps_per_cycle_ = steps_per_cycle;
  grid.steps_per_output_ = steps_per_output;
  return std::nullopt;
}

}  // namespace cdpm::runtime
