#pragma once

// An odeint error-controlled stepper driven to each TimeStep boundary: steps
// are shortened to land on the boundary, and the step-size suggestion carries
// over to the next TimeStep instead of restarting. A step is taken into a
// scratch state, so that a step that turns out non-finite leaves the last
// good state in the component. The steppers keep no derivative between steps
// (Cash-Karp and Fehlberg are not first-same-as-last), so a restart only moves
// the time. A step over which a state crossing changes is taken again from
// its start by the error stepper alone, with h = t - t_start for each trial
// time t of the CrossingWatch: the located point is the method's own solution.

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <utility>

#include "runtime/integrators/crossing_watch.h"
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
    y_before_step_.assign(component.size(), 0.0);
    watch_ = CrossingWatch(component);
    armed_ = false;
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
    report.crossing_found = false;
    report.crossed.clear();
    try {
      if (watch_.watching() && !armed_ && t_ < t_end) {
        if (int status = watch_.Arm(t_, component_->y.data(), nullptr)) throw odeint_support::ModelEvaluationError{status, t_};
        armed_ = true;
      }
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
        if (watch_.watching()) {
          bool changed = false;
          if (int status = watch_.Check(t_, component_->y.data(), nullptr, changed)) {
            throw odeint_support::ModelEvaluationError{status, t_};
          }
          if (changed) return StopAtCrossing(report);
        }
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

  // The memories of the crossings may have changed with the inputs.
  void InputsChanged() override { armed_ = false; }

  Status Restart(double t) override {
    if (component_ == nullptr) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
    t_ = t;
    armed_ = false;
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
      if (watch_.watching()) std::copy(y.begin(), y.end(), y_before_step_.begin());
      step_start_ = t_;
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

  // Inside Advance's try: odeint and the model throw.
  Status StopAtCrossing(AdvanceReport& report) {
    LocatedCrossing located;
    const int status = watch_.Locate(
        [&](double t, std::vector<double>& y, std::vector<double>&) {
          stepper_.stepper().do_step(odeint_support::ModelSystem(*component_), y_before_step_, step_start_, y,
                                     t - step_start_);
          return kModelOk;
        },
        located);
    if (status != kModelOk) throw odeint_support::ModelEvaluationError{status, step_start_};
    watch_.StopAt(located, report);
    t_ = located.time;
    armed_ = false;
    return Status::Ok();
  }

  using Controlled = typename boost::numeric::odeint::result_of::make_controlled<ErrorStepper>::type;
  Controlled stepper_;
  ModelInstance* component_ = nullptr;
  std::vector<double> y_next_;
  std::vector<double> y_before_step_;  // with crossings watched: the start of the last step
  double step_start_ = 0;
  CrossingWatch watch_;
  bool armed_ = false;  // the watch's left end is the current time
  double t_ = 0;
  double dt_ = 0;
  double max_step_ = 0;
};

}  // namespace cdpm::runtime
