#include "runtime/integrators/crossing_watch.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cdpm::runtime {

CrossingWatch::CrossingWatch(ModelInstance& component) : component_(&component) {
  const std::vector<ZeroCrossing>& crossings = component.model().crossings;
  for (std::uint32_t i = 0; i < crossings.size(); ++i) {
    if (!crossings[i].time_event()) state_crossings_.push_back(i);
  }
  if (!watching()) return;
  const std::size_t k = state_crossings_.size();
  const std::size_t n = component.size();
  active_.assign(k, 1);
  g_lo_.assign(k, 0.0);
  g_hi_.assign(k, 0.0);
  g_mid_.assign(k, 0.0);
  y_hi_.assign(n, 0.0);
  yp_hi_.assign(n, 0.0);
  y_mid_.assign(n, 0.0);
  yp_mid_.assign(n, 0.0);
  scratch_.assign(n, 0.0);
}

bool CrossingWatch::LiveTruth(std::size_t k, double g) const {
  return component_->model().crossings[state_crossings_[k]].strict ? g > 0 : g >= 0;
}

bool CrossingWatch::Memory(std::size_t k) const {
  return component_->u[component_->model().crossings[state_crossings_[k]].memory_input] != 0;
}

int CrossingWatch::Functions(double t, const double* y, const double* yp, double* g) {
  const int status = component_->model().dae ? component_->Residual(t, y, yp, scratch_.data())
                                             : component_->Rhs(t, y, scratch_.data());
  if (status != kModelOk) return status;
  const std::vector<ZeroCrossing>& crossings = component_->model().crossings;
  for (std::size_t k = 0; k < state_crossings_.size(); ++k) {
    g[k] = component_->out[crossings[state_crossings_[k]].function_output];
  }
  return kModelOk;
}

int CrossingWatch::Arm(double t, const double* y, const double* yp) {
  if (int status = Functions(t, y, yp, g_lo_.data())) return status;
  t_lo_ = t;
  for (std::size_t k = 0; k < size(); ++k) active_[k] = LiveTruth(k, g_lo_[k]) == Memory(k);
  return kModelOk;
}

bool CrossingWatch::AnyChanged(const std::vector<double>& g) const {
  for (std::size_t k = 0; k < size(); ++k) {
    if (active_[k] && LiveTruth(k, g[k]) != Memory(k)) return true;
  }
  return false;
}

void CrossingWatch::MoveLeft(double t, const std::vector<double>& g) {
  t_lo_ = t;
  g_lo_ = g;
  // An inactive relation back on its memory is watched from here on.
  for (std::size_t k = 0; k < size(); ++k) {
    if (!active_[k] && LiveTruth(k, g[k]) == Memory(k)) active_[k] = 1;
  }
}

int CrossingWatch::Check(double t, const double* y, const double* yp, bool& changed) {
  if (int status = Functions(t, y, yp, g_mid_.data())) return status;
  CheckValues(t, g_mid_.data(), changed);
  if (changed) {
    std::copy(y, y + component_->size(), y_hi_.begin());
    if (component_->model().dae) std::copy(yp, yp + component_->size(), yp_hi_.begin());
  }
  return kModelOk;
}

void CrossingWatch::CheckValues(double t, const double* g, bool& changed) {
  std::copy(g, g + size(), g_mid_.begin());
  changed = AnyChanged(g_mid_);
  if (changed) {
    t_hi_ = t;
    g_hi_ = g_mid_;
  } else {
    MoveLeft(t, g_mid_);
  }
}

bool CrossingWatch::active_at_zero() const {
  for (std::size_t k = 0; k < size(); ++k) {
    if (active_[k] && g_lo_[k] == 0) return true;
  }
  return false;
}

// Illinois: regula falsi on the changed relations' g, the earliest secant
// point of them all, where the end kept twice in a row has its values halved
// so that the other end moves too; bisection when a step fails to halve the
// bracket twice in a row (a g exactly 0 at an end, or rounding).
int CrossingWatch::Locate(const SolutionAt& solution_at, LocatedCrossing& located) {
  const double tolerance = kRelativeTolerance * (std::abs(t_hi_) + std::abs(t_hi_ - t_lo_));
  double weight_lo = 1, weight_hi = 1;
  int kept_side = 0;  // -1: the left end stayed last time, +1: the right end
  int slow_steps = 0;
  for (int iteration = 0; iteration < kMaxIterations && t_hi_ - t_lo_ > tolerance; ++iteration) {
    const double width = t_hi_ - t_lo_;
    double t_mid = t_hi_;
    for (std::size_t k = 0; k < size(); ++k) {
      if (!active_[k] || LiveTruth(k, g_hi_[k]) == Memory(k)) continue;
      const double lo = weight_lo * g_lo_[k];
      const double hi = weight_hi * g_hi_[k];
      const double secant = hi != lo ? t_hi_ - width * hi / (hi - lo) : t_lo_ + 0.5 * width;
      t_mid = std::min(t_mid, secant);
    }
    if (slow_steps >= 2 || !std::isfinite(t_mid)) t_mid = t_lo_ + 0.5 * width;
    t_mid = std::clamp(t_mid, t_lo_ + 0.5 * tolerance, t_hi_ - 0.5 * tolerance);

    if (int status = solution_at(t_mid, y_mid_, yp_mid_)) return status;
    if (int status = Functions(t_mid, y_mid_.data(), yp_mid_.data(), g_mid_.data())) return status;
    if (AnyChanged(g_mid_)) {
      t_hi_ = t_mid;
      std::swap(g_hi_, g_mid_);
      std::swap(y_hi_, y_mid_);
      std::swap(yp_hi_, yp_mid_);
      weight_hi = 1;
      if (kept_side == -1) weight_lo *= 0.5;
      kept_side = -1;
    } else {
      t_lo_ = t_mid;
      std::swap(g_lo_, g_mid_);
      weight_lo = 1;
      if (kept_side == 1) weight_hi *= 0.5;
      kept_side = 1;
    }
    slow_steps = t_hi_ - t_lo_ > 0.5 * width ? slow_steps + 1 : 0;
  }
  AcceptRightEnd(located);
  return kModelOk;
}

void CrossingWatch::StopAt(LocatedCrossing& located, AdvanceReport& report) const {
  std::copy(y_hi_.begin(), y_hi_.end(), component_->y.begin());
  report.time_reached = located.time;
  report.crossing_found = true;
  report.crossed = std::move(located.crossed);
}

void CrossingWatch::AcceptRightEnd(LocatedCrossing& located) const {
  located.time = t_hi_;
  located.crossed.clear();
  for (std::size_t k = 0; k < size(); ++k) {
    if (active_[k] && LiveTruth(k, g_hi_[k]) != Memory(k)) located.crossed.push_back(state_crossings_[k]);
  }
}

}  // namespace cdpm::runtime
