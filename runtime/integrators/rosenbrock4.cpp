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
// odeint passes the system by value at every step, so copies share one
// workspace instead of copying an n x n matrix each time.
class ModelJacobian {
 public:
  explicit ModelJacobian(ModelInstance& component)
      : component_(&component), workspace_(std::make_shared<Workspace>(component.size())) {}

  void operator()(const UblasState& y, ublas::matrix<double>& jac, double t, UblasState& dfdt) {
    const std::size_t n = component_->size();
    std::vector<double>& model_jac = workspace_->jac;
    std::vector<double>& f0 = workspace_->f0;
    std::vector<double>& f1 = workspace_->f1;
    Evaluate(component_->Rhs(t, odeint_support::FirstElement(y), f0.data()), t);
    if (component_->model().ode_jacobian != nullptr) {
      Evaluate(component_->OdeJacobian(t, odeint_support::FirstElement(y), model_jac.data()), t);
    } else {
      Evaluate(ForwardDifferenceJacobian(*component_, t, odeint_support::FirstElement(y), f0.data(), model_jac), t);
    }
    for (std::size_t row = 0; row < n; ++row) {
      for (std::size_t column = 0; column < n; ++column) jac(row, column) = model_jac[row + n * column];
    }
    const double dt = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(t), 1.0);
    Evaluate(component_->Rhs(t + dt, odeint_support::FirstElement(y), f1.data()), t);
    for (std::size_t i = 0; i < n; ++i) dfdt[i] = (f1[i] - f0[i]) / dt;
  }

 private:
  static void Evaluate(int status, double t) {
    if (status != kModelOk) throw odeint_support::ModelEvaluationError{status, t};
  }

  struct Workspace {
    explicit Workspace(std::size_t n) : jac(n * n), f0(n), f1(n) {}
    std::vector<double> jac, f0, f1;
  };

  ModelInstance* component_;
  std::shared_ptr<Workspace> workspace_;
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
