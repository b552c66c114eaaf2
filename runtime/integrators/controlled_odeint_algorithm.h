#pragma once

// An odeint error-controlled stepper driven to each TimeStep boundary: steps
// are shortened to land on the boundary, and the step-size suggestion carries
// over to the next TimeStep instead of restarting. A step is taken into a
// scratch state, so that a step that turns out non-finite leaves the last
// good state in the component. The steppers keep no derivative between steps
// (Cash-Karp and Fehlberg are not first-same-as-last), so a restart only moves
// the time.

#include <boost/numeric/odeint.hpp>

#include <algorithm>

#include "runtime/integrators/odeint_support.h"

namespace cdpm::runtime {

template <typename ErrorStepper, const AlgorithmInfo& (*InfoOf)()>
class ControlledOdeintAlgorithm final : public IntegrationBase {
 public:
  const AlgorithmInfo& Info() const override { return InfoOf(); }

  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) override {
    if (Status status = odeint_support::CheckModelSupported(Info(), component, t0); !status.ok()) return status;
    component_ = &component;
    t_ = t0;
    max_step_ = EffectiveMaxStep(properties, limits);
    y_next_.assign(component.size(), 0.0);
    stepper_ = boost::numeric::odeint::make_controlled(properties.absolute_tolerance, properties.relative_tolerance,
                                                       max_step_, ErrorStepper());
    try {
      dt_ = odeint_support::InitialStepSize(component, t0, component.y, properties, max_step_, Info().max_order);
    } catch (const odeint_support::ModelEvaluationError& error) {
      return odeint_support::FromModelError(Info(), error, component);
    }
    return Status::Ok();
  }

  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override {
    report.internal_steps = 0;
    try {
      while (t_ < t_end) {
        if (report.internal_steps == odeint_support::kMaxStepsPerSync) {
          report.time_reached = t_;
          return odeint_support::TooMuchWork(Info(), t_);
        }
        if (Status status = TakeStep(t_end); !status.ok()) {
          report.time_reached = t_;
          return status;
        }
        ++report.internal_steps;
        if (may_stop_early) break;
      }
    } catch (const odeint_support::ModelEvaluationError& error) {
      report.time_reached = t_;
      return odeint_support::FromModelError(Info(), error, *component_);
    } catch (const boost::numeric::odeint::odeint_error& error) {
      report.time_reached = t_;
      return odeint_support::FromOdeintError(Info(), t_, error);
    }
    report.time_reached = t_;
    return Status::Ok();
  }

  double NextStepSize() const override { return dt_; }

  Status Restart(double t) override {
    if (component_ == nullptr) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
    t_ = t;
    return Status::Ok();
  }

 private:
  // One accepted step, retried with the controller's smaller sizes until accepted.
  Status TakeStep(double t_end) {
    using boost::numeric::odeint::controlled_step_result;
    std::vector<double>& y = component_->y;
    for (;;) {
      const double remaining = t_end - t_;
      const bool lands_on_boundary = dt_ >= remaining;
      double dt = lands_on_boundary ? remaining : dt_;
      const double t_before = t_;
      if (stepper_.try_step(odeint_support::ModelSystem(*component_), y, t_, y_next_, dt) ==
          controlled_step_result::success) {
        if (!odeint_support::AllFinite(y_next_)) {
          t_ = t_before;
          return NonFiniteSolution(Info(), t_before, y_next_, *component_, odeint_support::kNonFiniteStateRemedy);
        }
        std::copy(y_next_.begin(), y_next_.end(), y.begin());
        if (lands_on_boundary) {
          t_ = t_end;
          dt_ = std::max(dt_, dt);  // a shortened step says nothing against the current size
        } else {
          dt_ = dt;
        }
        return Status::Ok();
      }
      if (odeint_support::StepUnderflow(t_, dt)) return odeint_support::Underflow(Info(), t_, dt);
      dt_ = dt;
    }
  }

  using Controlled = typename boost::numeric::odeint::result_of::make_controlled<ErrorStepper>::type;
  Controlled stepper_;
  ModelInstance* component_ = nullptr;
  std::vector<double> y_next_;
  double t_ = 0;
  double dt_ = 0;
  double max_step_ = 0;
};

}  // namespace cdpm::runtime
