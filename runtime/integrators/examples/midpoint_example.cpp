// A user-defined integration algorithm, as CDPSim lets users add them by
// inheriting IntegrationBase. This file is the whole recipe:
//
//   1. Derive from cdpm::runtime::IntegrationBase and implement Info(),
//      Initialize(), Advance() and Restart() (continue from a y changed
//      between sync steps; forget what was kept of the old y). Evaluate the model only through the
//      ModelInstance (its Rhs counts calls and reports NaN), write the result
//      into component.y, and return Status::Fail(...) instead of printing.
//   2. Describe the algorithm in an AlgorithmInfo: order, concept, the
//      properties it accepts. `cdpm solvers` and the property checks read it.
//   3. Events: for a model with state crossings, keep a CrossingWatch, Arm it
//      where the run (re)starts, Check it after each step, and on a change
//      Locate the crossing with a callable that gives the solution anywhere
//      in the step (here: the step taken again with a shorter h); stop there,
//      put the located solution in component.y and fill the report's
//      time_reached, crossing_found and crossed. Restart(t*) follows.
//   4. Register it with a static AlgorithmRegistrar in a source file that is
//      linked into the program itself (an object file, not a static library,
//      whose unreferenced objects the linker drops). It is then found by name,
//      case-insensitively, like the built-in algorithms.
//
// The algorithm here is the explicit midpoint rule, second order:
//   y_{n+1} = y_n + h f(t_n + h/2, y_n + h/2 f(t_n, y_n)),
// one step of TimeStep per sync step.

#include <cmath>
#include <vector>

#include "runtime/integrators/crossing_watch.h"
#include "runtime/integrators/integration_base.h"

namespace cdpm::examples {

using namespace cdpm::runtime;

class Midpoint final : public IntegrationBase {
 public:
  static AlgorithmInfo Describe() {
    AlgorithmInfo info;
    info.name = "Midpoint";
    info.library = "user";
    info.kind = AlgorithmKind::Ode;
    info.min_order = 2;
    info.max_order = 2;
    info.cpu_usage = "Low";
    info.usage = "An example of a user-defined algorithm: the explicit midpoint rule.";
    return info;
  }

  const AlgorithmInfo& Info() const override {
    static const AlgorithmInfo info = Describe();
    return info;
  }

  Status Initialize(ModelInstance& component, double t0, const Properties&, const StepLimits&) override {
    if (component.model().dae) return Status::Fail({Info().name, t0, "the model is a DAE", "use IDA"});
    component_ = &component;
    t_ = t0;
    slope_.assign(component.size(), 0.0);
    half_step_.assign(component.size(), 0.0);
    y_start_.assign(component.size(), 0.0);
    watch_ = CrossingWatch(component);
    armed_ = false;
    return Status::Ok();
  }

  Status Advance(double t_end, bool, AdvanceReport& report) override {
    report.internal_steps = 0;
    report.crossing_found = false;
    report.crossed.clear();
    report.time_reached = t_;
    if (!(t_end > t_)) return Status::Ok();
    std::vector<double>& y = component_->y;
    if (watch_.watching() && !armed_) {
      if (int status = watch_.Arm(t_, y.data(), nullptr)) return Fail(status);
      armed_ = true;
    }
    y_start_ = y;
    if (int status = Step(t_, t_end - t_, y)) return Fail(status);
    report.internal_steps = 1;
    if (watch_.watching()) {
      bool changed = false;
      if (int status = watch_.Check(t_end, y.data(), nullptr, changed)) return Fail(status);
      if (changed) {
        // The solution at t inside the step: one midpoint step from its start.
        const double t_start = t_;
        LocatedCrossing located;
        int status = watch_.Locate(
            [&](double t, std::vector<double>& y_at, std::vector<double>&) {
              y_at = y_start_;
              return Step(t_start, t - t_start, y_at);
            },
            located);
        if (status != kModelOk) return Fail(status);
        watch_.StopAt(located, report);
        t_ = located.time;
        armed_ = false;
        return Status::Ok();
      }
    }
    t_ = t_end;
    report.time_reached = t_;
    return Status::Ok();
  }

  // A one-step method keeps nothing of the old y.
  Status Restart(double t) override {
    t_ = t;
    armed_ = false;  // the memories changed: watch again from here
    return Status::Ok();
  }

 private:
  // One midpoint step of h from t, in place on `y`; returns a ModelStatus.
  int Step(double t, double h, std::vector<double>& y) {
    if (int status = component_->Rhs(t, y.data(), slope_.data())) return status;
    for (std::size_t i = 0; i < y.size(); ++i) half_step_[i] = y[i] + 0.5 * h * slope_[i];
    if (int status = component_->Rhs(t + 0.5 * h, half_step_.data(), slope_.data())) return status;
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += h * slope_[i];
    return kModelOk;
  }

  Status Fail(int status) const { return Status::Fail({Info().name, t_, ModelStatusText(status), "reduce TimeStep"}); }

  ModelInstance* component_ = nullptr;
  double t_ = 0;
  std::vector<double> slope_, half_step_, y_start_;
  CrossingWatch watch_;
  bool armed_ = false;
};

static const AlgorithmRegistrar<Midpoint> midpoint_registrar(Midpoint::Describe());

}  // namespace cdpm::examples
