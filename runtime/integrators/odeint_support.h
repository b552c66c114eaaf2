#pragma once

// What the Boost.Odeint algorithms share: the model as an odeint system, a
// first step size, and odeint's exceptions turned into typed failures.

#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime::odeint_support {

// Odeint systems cannot return a status, so a model failure travels as this.
struct ModelEvaluationError {
  int status;
  double time;
};

// Far more steps than a sensible TimeStep needs; reaching it means the
// tolerances or the problem's stiffness make the algorithm crawl.
constexpr std::size_t kMaxStepsPerSync = 100000;

// The remedy when a step's result is NaN or infinite although the model's values were finite.
constexpr const char* kNonFiniteStateRemedy = "reduce MaxTimeStep or tighten the tolerances";

// The first element of a contiguous vector (std or uBLAS), or null when it
// has none: a component without states has empty vectors.
template <typename Vector>
auto FirstElement(Vector& vector) -> decltype(&vector[0]) {
  return vector.size() == 0 ? nullptr : &vector[0];
}

// odeint's system signature over any contiguous state type.
class ModelSystem {
 public:
  explicit ModelSystem(ModelInstance& component) : component_(&component) {}
  template <typename State, typename Derivative>
  void operator()(const State& y, Derivative& ydot, double t) const {
    if (int status = component_->Rhs(t, FirstElement(y), FirstElement(ydot))) throw ModelEvaluationError{status, t};
  }

 private:
  ModelInstance* component_;
};

// Hairer, Norsett and Wanner's first-step estimate for a method of `order`
// (Solving ODEs I, II.4), bounded by `max_step`. Throws ModelEvaluationError.
double InitialStepSize(ModelInstance& component, double t0, const std::vector<double>& y0,
                       const Properties& properties, double max_step, int order);

template <typename State>
bool AllFinite(const State& y) {
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) return false;
  }
  return true;
}

// The step size has shrunk to rounding level of t.
bool StepUnderflow(double t, double dt);

Status CheckModelSupported(const AlgorithmInfo& info, const ModelInstance& component, double t0);
Status TooMuchWork(const AlgorithmInfo& info, double t);
Status Underflow(const AlgorithmInfo& info, double t, double dt);
Status FromOdeintError(const AlgorithmInfo& info, double t, const boost::numeric::odeint::odeint_error& error);
Status FromModelError(const AlgorithmInfo& info, const ModelEvaluationError& error, const ModelInstance& component);

}  // namespace cdpm::runtime::odeint_support
