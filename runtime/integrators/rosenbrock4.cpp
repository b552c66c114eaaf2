// Rosenbrock4: Boost.Odeint's rosenbrock4 with dense output, fed the model's
// Jacobian (or a forward-difference one when the model has none).

#include "runtime/integrators/builtin_algorithms.h"
#include "runtime/integrators/dense_odeint_algorithm.h"
#include "runtime/integrators/finite_difference_jacobian.h"

namespace cdpm::runtime {

namespace {

namespace ublas = boost::numeric::ublas;
using UblasState = ublas::vector<double>;

// odeint's Jacobian signature: J = df/dy and, by a forward difference in t, df/dt.
class ModelJacobian {
 public:
  explicit ModelJacobian(ModelInstance& component)
      : component_(&component), jac_(component.size() * component.size()), f0_(component.size()),
        f1_(component.size()) {}

  void operator()(const UblasState& y, ublas::matrix<double>& jac, double t, UblasState& dfdt) {
    const std::size_t n = component_->size();
    Evaluate(component_->Rhs(t, odeint_support::FirstElement(y), f0_.data()), t);
    if (component_->model().ode_jacobian != nullptr) {
      Evaluate(component_->OdeJacobian(t, odeint_support::FirstElement(y), jac_.data()), t);
    } else {
      Evaluate(ForwardDifferenceJacobian(*component_, t, odeint_support::FirstElement(y), f0_.data(), jac_), t);
    }
    for (std::size_t row = 0; row < n; ++row) {
      for (std::size_t column = 0; column < n; ++column) jac(row, column) = jac_[row + n * column];
    }
    const double dt = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(t), 1.0);
    Evaluate(component_->Rhs(t + dt, odeint_support::FirstElement(y), f1_.data()), t);
    for (std::size_t i = 0; i < n; ++i) dfdt[i] = (f1_[i] - f0_[i]) / dt;
  }

 private:
  static void Evaluate(int status, double t) {
    if (status != kModelOk) throw odeint_support::ModelEvaluationError{status, t};
  }

  ModelInstance* component_;
  std::vector<double> jac_, f0_, f1_;
};

struct Rosenbrock4Traits {
  using State = UblasState;
  using System = std::pair<odeint_support::ModelSystem, ModelJacobian>;
  using Stepper = boost::numeric::odeint::rosenbrock4_dense_output<
      boost::numeric::odeint::rosenbrock4_controller<boost::numeric::odeint::rosenbrock4<double>>>;
  static const AlgorithmInfo& Info() { return Rosenbrock4Info(); }
  static Stepper MakeStepper(const Properties& properties, double max_step) {
    return boost::numeric::odeint::make_dense_output(properties.absolute_tolerance, properties.relative_tolerance,
                                                     max_step, boost::numeric::odeint::rosenbrock4<double>());
  }
  static System MakeSystem(ModelInstance& component) {
    return System(odeint_support::ModelSystem(component), ModelJacobian(component));
  }
  static State ToState(const std::vector<double>& y) {
    State state(y.size());
    std::copy(y.begin(), y.end(), state.begin());
    return state;
  }
  static void CopyOut(const State& state, std::vector<double>& y) { std::copy(state.begin(), state.end(), y.begin()); }
};

}  // namespace

std::unique_ptr<IntegrationBase> MakeRosenbrock4() { return std::make_unique<DenseOdeintAlgorithm<Rosenbrock4Traits>>(); }

}  // namespace cdpm::runtime
