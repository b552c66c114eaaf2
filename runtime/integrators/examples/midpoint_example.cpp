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
//   3. Register it with a static AlgorithmRegistrar in a source file that is
//      linked into the program itself (an object file, not a static library,
//      whose unreferenced objects the linker drops). It is then found by name,
//      case-insensitively, like the built-in algorithms.
//
// The algorithm here is the explicit midpoint rule, second order:
//   y_{n+1} = y_n + h f(t_n + h/2, y_n + h/2 f(t_n, y_n)),
// one step of TimeStep per sync step.

#include <cmath>
#include <vector>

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
    return Status::Ok();
  }

  Status Advance(double t_end, bool, AdvanceReport& report) override {
    report.internal_steps = 0;
    report.time_reached = t_;
    if (!(t_end > t_)) return Status::Ok();
    const double h = t_end - t_;
    std::vector<double>& y = component_->y;
    if (int status = component_->Rhs(t_, y.data(), slope_.data())) return Fail(status);
    for (std::size_t i = 0; i < y.size(); ++i) half_step_[i] = y[i] + 0.5 * h * slope_[i];
    if (int status = component_->Rhs(t_ + 0.5 * h, half_step_.data(), slope_.data())) return Fail(status);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += h * slope_[i];
    t_ = t_end;
    report.internal_steps = 1;
    report.time_reached = t_;
    return Status::Ok();
  }

  // A one-step method keeps nothing of the old y.
  Status Restart(double t) override {
    t_ = t;
    return Status::Ok();
  }

 private:
  Status Fail(int status) const { return Status::Fail({Info().name, t_, ModelStatusText(status), "reduce TimeStep"}); }

  ModelInstance* component_ = nullptr;
  double t_ = 0;
  std::vector<double> slope_, half_step_;
};

static const AlgorithmRegistrar<Midpoint> midpoint_registrar(Midpoint::Describe());

}  // namespace cdpm::examples
