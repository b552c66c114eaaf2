#include "runtime/integrators/odeint_support.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <string>

namespace cdpm::runtime::odeint_support {

namespace {

constexpr double kSmallestStep = 1e-6;  // the first step when y or f is near zero, times max_step

// The stiff algorithms to suggest: not the one that failed.
std::string StiffAlternatives(const AlgorithmInfo& info) {
  return info.implicit ? "CvodeBDF" : "CvodeBDF or Rosenbrock4";
}
std::string StiffRemedy(const AlgorithmInfo& info) {
  return "loosen the tolerances, or try " + StiffAlternatives(info) + " if the problem is stiff";
}

}  // namespace

double InitialStepSize(ModelInstance& component, double t0, const std::vector<double>& y0,
                       const Properties& properties, double max_step, int order) {
  const std::size_t n = y0.size();
  std::vector<double> f0(n), y1(n), f1(n), weight(n);
  if (int status = component.Rhs(t0, y0.data(), f0.data())) throw ModelEvaluationError{status, t0};
  for (std::size_t i = 0; i < n; ++i) {
    weight[i] = properties.absolute_tolerance + properties.relative_tolerance * std::abs(y0[i]);
  }
  auto norm = [&](const std::vector<double>& v) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += (v[i] / weight[i]) * (v[i] / weight[i]);
    return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(n, 1)));
  };
  const double d0 = norm(y0);
  const double d1 = norm(f0);
  const double h0 = std::min(max_step, (d0 < 1e-5 || d1 < 1e-5) ? kSmallestStep * max_step : 0.01 * d0 / d1);
  // An Euler step of h0 estimates the second derivative.
  for (std::size_t i = 0; i < n; ++i) y1[i] = y0[i] + h0 * f0[i];
  if (int status = component.Rhs(t0 + h0, y1.data(), f1.data())) throw ModelEvaluationError{status, t0};
  for (std::size_t i = 0; i < n; ++i) f1[i] -= f0[i];
  const double d2 = norm(f1) / h0;
  const double largest = std::max(d1, d2);
  const double h1 = largest <= 1e-15 ? std::max(1e-6, h0 * 1e-3)
                                     : std::pow(0.01 / largest, 1.0 / static_cast<double>(order + 1));
  return std::min({100 * h0, h1, max_step});
}

bool StepUnderflow(double t, double dt) {
  return std::abs(dt) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(t) || dt == 0;
}

Status CheckModelSupported(const AlgorithmInfo& info, const ModelInstance& component, double t0) {
  if (component.model().dae || component.model().ode_rhs == nullptr) {
    return Failure(info, t0, "the model is a DAE, which needs a DAE algorithm", "use IDA");
  }
  return Status::Ok();
}

Status TooMuchWork(const AlgorithmInfo& info, double t) {
  return Failure(info, t, "too much work (" + std::to_string(kMaxStepsPerSync) + " internal steps in one TimeStep)",
                 "use a shorter TimeStep (the limit counts the steps of one TimeStep), loosen the tolerances, or try " +
                     StiffAlternatives(info) + " if the problem is stiff");
}

Status Underflow(const AlgorithmInfo& info, double t, double dt) {
  char step[32];
  std::snprintf(step, sizeof step, "%g", dt);
  return Failure(info, t, std::string("error test failures: step size underflow (h = ") + step + ")",
                 "check the model near this time: the solution grows without bound or a derivative jumps there; "
                 "otherwise " + StiffRemedy(info));
}

Status FromOdeintError(const AlgorithmInfo& info, double t, const boost::numeric::odeint::odeint_error& error) {
  if (dynamic_cast<const boost::numeric::odeint::step_adjustment_error*>(&error) != nullptr) {
    return Failure(info, t, "error test failures (no acceptable step size found after 500 tries)", StiffRemedy(info));
  }
  std::string reason = error.what();
  if (!reason.empty()) reason[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(reason[0])));
  if (!reason.empty() && reason.back() == '.') reason.pop_back();
  return Failure(info, t, reason, StiffRemedy(info));
}

Status FromModelError(const AlgorithmInfo& info, const ModelEvaluationError& error, const ModelInstance& component) {
  return ModelFailure(info, error.time, error.status, component, "set MaxTimeStep or tighten the tolerances");
}

}  // namespace cdpm::runtime::odeint_support
