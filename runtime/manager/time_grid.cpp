#include "runtime/manager/time_grid.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace cdpm::runtime {

namespace {

Refusal Refuse(RefusalKind kind, double value, double bound = 0) {
  return {.kind = kind, .value = value, .bound = bound};
}

// TimeStep as m/10^e with m and e whole (0.0005 = 5/10^4), from its shortest
// decimal; false when m or 10^e is not exact in a double.
bool DecimalForm(double value, std::int64_t& digits, double& scale) {
  char text[40];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, value, std::chars_format::scientific);
  const std::string_view written(text, static_cast<std::size_t>(end.ptr - text));
  const std::size_t e = written.find('e');
  std::string mantissa;
  for (char c : written.substr(0, e)) {
    if (c != '.') mantissa += c;
  }
  const std::size_t dot = written.find('.');
  const int fraction_digits = dot == std::string_view::npos || dot > e ? 0 : static_cast<int>(e - dot - 1);
  const int exponent = std::atoi(std::string(written.substr(e + 1)).c_str());
  const int places = fraction_digits - exponent;
  digits = std::strtoll(mantissa.c_str(), nullptr, 10);
  if (places < 1 || places > 22 || digits <= 0 || static_cast<double>(digits) > kMaxTimeSteps) return false;
  scale = 1;
  for (int i = 0; i < places; ++i) scale *= 10;  // exact up to 10^22
  return true;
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

MaybeRefusal TimeGrid::Make(const TimingSettings& settings, TimeGrid& grid) {
  if (!Positive(settings.time_step)) return Refuse(RefusalKind::TimeStepNotPositive, settings.time_step);
  if (!Positive(settings.fs)) return Refuse(RefusalKind::FsNotPositive, settings.fs);
  if (!std::isfinite(settings.stop_time) || settings.stop_time < 0) {
    return Refuse(RefusalKind::StopTimeNegative, settings.stop_time);
  }
  const double cycle = 1.0 / settings.fs;
  const std::int64_t steps_per_cycle = WholeSteps(cycle, settings.time_step);
  if (steps_per_cycle == 0) return Refuse(RefusalKind::CycleNotWholeSteps, cycle, settings.time_step);
  std::int64_t steps_per_output = steps_per_cycle;
  if (settings.output_step != 0) {
    if (!Positive(settings.output_step)) return Refuse(RefusalKind::OutputStepNotPositive, settings.output_step);
    steps_per_output = WholeSteps(settings.output_step, settings.time_step);
    if (steps_per_output == 0) {
      return Refuse(RefusalKind::OutputStepNotWholeSteps, settings.output_step, settings.time_step);
    }
  }
  const double steps = settings.stop_time / settings.time_step;
  if (steps > kMaxTimeSteps) return Refuse(RefusalKind::TooManyTimeSteps, settings.stop_time, steps);
  const double nearest = std::round(steps);
  const bool whole = std::fabs(steps - nearest) <= kGridRounding * std::max(1.0, nearest);
  grid.time_step_ = settings.time_step;
  if (!DecimalForm(settings.time_step, grid.step_digits_, grid.step_scale_)) grid.step_digits_ = 0;
  grid.stop_time_ = settings.stop_time;
  grid.step_count_ = static_cast<std::int64_t>(whole ? nearest : std::ceil(steps));
  grid.steps_per_cycle_ = steps_per_cycle;
  grid.steps_per_output_ = steps_per_output;
  return {};
}

double TimeGrid::Span(std::int64_t k) const {
  std::int64_t scaled = 0;
  if (step_digits_ != 0 && !__builtin_mul_overflow(k, step_digits_, &scaled) &&
      static_cast<double>(scaled) <= kMaxTimeSteps) {
    return static_cast<double>(scaled) / step_scale_;
  }
  return static_cast<double>(k) * time_step_;
}

}  // namespace cdpm::runtime
