#pragma once

// An odeint dense-output stepper: it steps on at its own pace, across
// TimeStep boundaries, and each boundary is hit exactly by interpolation.
// When inputs change, or Restart changed the state, it restarts from the
// component's state with the step size it had reached, because steps beyond
// the boundary used the old inputs or the old state.

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <utility>
#include <optional>

#include "runtime/integrators/crossing_watch.h"
#include "runtime/integrators/odeint_support.h"

namespace cdpm::runtime {

// Traits provide: Info(), State, Stepper, MakeStepper(properties, max_step),
// MakeSystem(component), ToState(std::vector<double>) and CopyOut(State, std::vector<double>&).
template <typename Traits>
class DenseOdeintAlgorithm final : public IntegrationBase {
 public:
  // Points inside a step where the crossings are checked on the dense output,
  // besides its end: each costs one model evaluation. DifferentialEquations.jl
  // checks 10 by default; 4 keep the cost below one step of DormandPrince.
  static constexpr int kInteriorChecks = 4;

  const AlgorithmInfo& Info() const override { return Traits::Info(); }

  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) override {
    if (Status status = odeint_support::CheckModelSupported(Info(), component, t0); !status.ok()) return status;
    component_ = &component;
    t_ = t0;
    const double max_step = EffectiveMaxStep(properties, limits);
    stepper_.emplace(Traits::MakeStepper(properties, max_step));
    system_.emplace(Traits::MakeSystem(component));
    watch_ = CrossingWatch(component);
    armed_ = false;
    restart_ = false;
    watch_y_.assign(component.size(), 0.0);
    try {
      stepper_->initialize(Traits::ToState(component.y), t0,
                           odeint_support::InitialStepSize(component, t0, component.y, properties, max_step,
                                                                   Info().max_order));
    } catch (const odeint_support::ModelEvaluationError& error) {
      return odeint_support::FromModelError(Info(), error, component);
    }
    return Status::Ok();
  }

  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override {
    report.internal_steps = 0;
    report.crossing_found = false;
    report.crossed.clear();
    // Rosenbrock4's error norm of an empty state is not a number: with no unknowns, time alone moves on.
    if (component_->size() == 0) {
      t_ = std::max(t_, t_end);
      report.time_reached = t_;
      return Status::Ok();
    }
    report.time_reached = t_;
    try {
      if (restart_) {
        stepper_->initialize(Traits::ToState(component_->y), t_, stepper_->current_time_step());
        restart_ = false;
        armed_ = false;
      }
      if (watch_.watching()) {
        if (!armed_ && t_end > t_) {
          if (int status = watch_.Arm(t_, component_->y.data(), nullptr)) {
            throw odeint_support::ModelEvaluationError{status, t_};
          }
          armed_ = true;
        }
        // The rest of a step taken by an earlier Advance.
        if (stepper_->current_time() > t_ && WatchStep(t_end, report)) return Status::Ok();
      }
      while (stepper_->current_time() < t_end) {
        if (may_stop_early && stepper_->current_time() > t_) break;  // a step beyond t_ is already there
        if (report.internal_steps == odeint_support::kMaxStepsPerSync) return odeint_support::TooMuchWork(Info(), stepper_->current_time());
        const auto [step_start, step_end] = stepper_->do_step(*system_);
        ++report.internal_steps;
        if (!odeint_support::AllFinite(stepper_->current_state())) return NonFiniteState(step_start);
        if (odeint_support::StepUnderflow(step_end, step_end - step_start)) {
          return odeint_support::Underflow(Info(), step_start, step_end - step_start);
        }
        step_start_ = step_start;
        if (watch_.watching() && WatchStep(t_end, report)) return Status::Ok();
      }
    } catch (const odeint_support::ModelEvaluationError& error) {
      return odeint_support::FromModelError(Info(), error, *component_);
    } catch (const boost::numeric::odeint::odeint_error& error) {
      return odeint_support::FromOdeintError(Info(), stepper_->current_time(), error);
    }
    t_ = std::min(t_end, stepper_->current_time());
    typename Traits::State y_out = stepper_->current_state();
    stepper_->calc_state(t_, y_out);
    Traits::CopyOut(y_out, component_->y);
    report.time_reached = t_;
    return Status::Ok();
  }

  // A step already taken beyond t_ ends the next sync step where it ends.
  double NextStepSize() const override {
    if (!stepper_) return 0;
    const bool step_ahead = !restart_ && stepper_->current_time() > t_;
    return step_ahead ? stepper_->current_time() - t_ : stepper_->current_time_step();
  }

  void InputsChanged() override { restart_ = true; }

  Status Restart(double t) override {
    if (!stepper_) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
    t_ = t;
    restart_ = true;
    return Status::Ok();
  }

 private:
  // Watches the last step [step_start_, current_time()] from the watch's left
  // end up to t_end. On a change it stops there: the located solution in the
  // component, t_ and the report at t*, and the step beyond t* forgotten.
  // Returns whether it stopped. Throws ModelEvaluationError.
  bool WatchStep(double t_end, AdvanceReport& report) {
    const double step_end = stepper_->current_time();
    const double until = std::min(step_end, t_end);
    const double width = step_end - step_start_;
    bool changed = false;
    for (int point = 1; point <= kInteriorChecks + 1 && !changed; ++point) {
      double t = point == kInteriorChecks + 1 ? until : step_start_ + width * point / (kInteriorChecks + 1);
      if (t <= watch_.left_time()) continue;
      t = std::min(t, until);
      if (int status = SolutionAt(t, watch_y_)) throw odeint_support::ModelEvaluationError{status, t};
      if (int status = watch_.Check(t, watch_y_.data(), nullptr, changed)) {
        throw odeint_support::ModelEvaluationError{status, t};
      }
      if (t == until) break;
    }
    if (!changed) return false;
    LocatedCrossing located;
    const int status =
        watch_.Locate([&](double t, std::vector<double>& y, std::vector<double>&) { return SolutionAt(t, y); },
                      located);
    if (status != kModelOk) throw odeint_support::ModelEvaluationError{status, step_start_};
    watch_.StopAt(located, report);
    t_ = located.time;
    restart_ = true;
    armed_ = false;
    return true;
  }

  // The dense output at t inside the last step.
  int SolutionAt(double t, std::vector<double>& y) {
    typename Traits::State state = stepper_->current_state();
    stepper_->calc_state(t, state);
    Traits::CopyOut(state, y);
    return kModelOk;
  }

  // Names the first unknown that is no longer finite.
  Status NonFiniteState(double step_start) const {
    std::vector<double> state(component_->size());
    Traits::CopyOut(stepper_->current_state(), state);
    return NonFiniteSolution(Info(), step_start, state, *component_, odeint_support::kNonFiniteStateRemedy);
  }

  std::optional<typename Traits::Stepper> stepper_;
  std::optional<typename Traits::System> system_;
  ModelInstance* component_ = nullptr;
  double t_ = 0;
  bool restart_ = false;
  double step_start_ = 0;  // where the last step began
  CrossingWatch watch_;
  bool armed_ = false;  // the watch's left end is where no crossing changed
  std::vector<double> watch_y_;
};

// The Traits parts every std::vector-based stepper shares.
struct VectorStateTraits {
  using State = std::vector<double>;
  using System = odeint_support::ModelSystem;
  static System MakeSystem(ModelInstance& component) { return System(component); }
  static State ToState(const std::vector<double>& y) { return y; }
  static void CopyOut(const State& state, std::vector<double>& y) { y = state; }
};

}  // namespace cdpm::runtime
