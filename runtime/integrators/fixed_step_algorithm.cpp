#include "runtime/integrators/fixed_step_algorithm.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime {

namespace {

constexpr std::size_t kWorkVectors = 5;
constexpr double kStepRounding = 1e-9;  // a sync step this close to TimeStep is one step
const char* kNonFiniteRemedy = "reduce TimeStep, or use an adaptive algorithm (CvodeBDF if the model is stiff)";

bool AllFinite(const std::vector<double>& y) {
  for (double value : y) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

}  // namespace

Status FixedStepAlgorithm::Initialize(ModelInstance& component, double t0, const Properties&,
                                      const StepLimits& limits) {
  if (component.model().dae || component.model().ode_rhs == nullptr) {
    return Failure(Info(), t0, "the model is a DAE, which needs a DAE algorithm", "use IDA");
  }
  if (!(limits.time_step > 0) || !std::isfinite(limits.time_step)) {
    return Failure(Info(), t0, "TimeStep must be a positive number", "set TimeStep");
  }
  component_ = &component;
  t_ = t0;
  time_step_ = limits.time_step;
  work_.assign(kWorkVectors, std::vector<double>(component.size(), 0.0));
  y_before_step_.assign(component.size(), 0.0);
  watch_ = CrossingWatch(component);
  armed_ = false;
  return Status::Ok();
}

Status FixedStepAlgorithm::Advance(double t_end, bool, AdvanceReport& report) {
  report.internal_steps = 0;
  report.crossing_found = false;
  report.crossed.clear();
  const double span = t_end - t_;
  if (span > 0) {
    if (watch_.watching() && !armed_) {
      if (int status = watch_.Arm(t_, component_->y.data(), nullptr)) {
        return ModelFailure(Info(), t_, status, *component_, kNonFiniteRemedy);
      }
      armed_ = true;
    }
    // Normally one step; a longer span is split into equal steps of at most TimeStep.
    const double steps = std::max(1.0, std::ceil(span / time_step_ - kStepRounding));
    const double h = span / steps;
    const double t_start = t_;
    for (std::size_t i = 0; i < static_cast<std::size_t>(steps); ++i) {
      std::copy(component_->y.begin(), component_->y.end(), y_before_step_.begin());
      const int status = Step(t_, h);
      report.time_reached = t_;
      if (status != kModelOk) return ModelFailure(Info(), t_, status, *component_, kNonFiniteRemedy);
      if (!AllFinite(component_->y)) {
        // Finite derivatives can still overflow the state; keep the last finite one.
        Status failure = NonFiniteSolution(Info(), t_, component_->y, *component_, kNonFiniteRemedy);
        std::copy(y_before_step_.begin(), y_before_step_.end(), component_->y.begin());
        return failure;
      }
      ++report.internal_steps;
      const double t_next = i + 1 == static_cast<std::size_t>(steps) ? t_end : t_start + static_cast<double>(i + 1) * h;
      if (watch_.watching()) {
        bool changed = false;
        if (int status = watch_.Check(t_next, component_->y.data(), nullptr, changed)) {
          return ModelFailure(Info(), t_next, status, *component_, kNonFiniteRemedy);
        }
        if (changed) return StopAtCrossing(report);
      }
      t_ = t_next;
    }
  }
  report.time_reached = t_;
  return Status::Ok();
}

// The step from t_ over which a crossing changed is taken again from its start
// for each trial time of the watch.
Status FixedStepAlgorithm::StopAtCrossing(AdvanceReport& report) {
  const double step_start = t_;
  LocatedCrossing located;
  const int status = watch_.Locate(
      [&](double t, std::vector<double>& y, std::vector<double>&) {
        std::copy(y_before_step_.begin(), y_before_step_.end(), component_->y.begin());
        const int step_status = Step(step_start, t - step_start);
        std::copy(component_->y.begin(), component_->y.end(), y.begin());
        return step_status;
      },
      located);
  if (status != kModelOk) {
    std::copy(y_before_step_.begin(), y_before_step_.end(), component_->y.begin());
    return ModelFailure(Info(), step_start, status, *component_, kNonFiniteRemedy);
  }
  watch_.StopAt(located, report);
  t_ = located.time;
  armed_ = false;
  return Status::Ok();
}

Status FixedStepAlgorithm::Restart(double t) {
  if (component_ == nullptr) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
  t_ = t;
  armed_ = false;
  return Status::Ok();
}

}  // namespace cdpm::runtime
