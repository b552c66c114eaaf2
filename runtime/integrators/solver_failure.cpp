#include "runtime/integrators/solver_failure.h"

#include <cmath>

namespace cdpm::runtime {

std::string ModelStatusReason(int status, const ModelInstance& component) {
  if (status != kModelNonFinite) return ModelStatusText(status);
  const std::size_t index = component.nonfinite_index();
  if (component.nonfinite_in_output()) {
    const std::vector<std::string>& outputs = component.model().output_names;
    return "the model produced NaN or infinity in the output " +
           (index < outputs.size() ? "'" + outputs[index] + "'" : "out[" + std::to_string(index) + "]");
  }
  std::string reason = "the model produced NaN or infinity in y[" + std::to_string(index) + "]";
  const std::vector<std::string>& names = component.model().unknown_names;
  if (index < names.size()) reason += " (" + names[index] + ")";
  return reason;
}

std::string DomainErrorRemedy(const ModelInstance& component) {
  const std::size_t index = component.nonfinite_index();
  const std::vector<std::string>& names =
      component.nonfinite_in_output() ? component.model().output_names : component.model().unknown_names;
  const std::string where = index < names.size() ? "the equation of " + names[index] : "the model's equations";
  return "NaN came from finite values, so a function got an argument outside its domain (sqrt or log of a "
         "negative number, 0/0, ...), which a smaller step does not cure: find it in " + where +
         " and keep its argument in range, e.g. sqrt(max(v, 0))";
}

std::string ModelStatusRemedy(int status, const ModelInstance& component, std::string nonfinite_remedy) {
  switch (status) {
    case kModelLoopSolveFailed:
      return "use DAE form (SolverType = DAE) so that IDA solves the loop, or give the loop's unknowns start values "
             "nearer the solution";
    case kModelSingularLoop:
      return "use DAE form (SolverType = DAE) so that IDA solves the loop";
    case kModelNonFinite:
      return component.nonfinite_is_domain_error() ? DomainErrorRemedy(component) : nonfinite_remedy;
    default:
      return "";
  }
}

Status Failure(const AlgorithmInfo& info, double time, std::string reason, std::string remedy) {
  return Status::Fail({info.name, time, std::move(reason), std::move(remedy)});
}

Status OutOfMemory(const AlgorithmInfo& info, double time, const std::string& what) {
  IntegrationFailure failure{info.name, time, "out of memory (" + what + ")", "", FailureKind::OutOfMemory};
  failure.remedy = info.dense_matrices > 0 && !info.sparse_linear_solver
                       ? "its dense matrices grow as the square of the unknowns: use CvodeBDF (--solver CvodeBDF), "
                         "whose sparse linear solver stores only the Jacobian's nonzeros, or raise the memory limit"
                       : "free memory or raise the memory limit (ulimit -v)";
  return Status::Fail(std::move(failure));
}

Status ModelFailure(const AlgorithmInfo& info, double time, int status, const ModelInstance& component,
                    std::string nonfinite_remedy) {
  return Failure(info, time, ModelStatusReason(status, component),
                 ModelStatusRemedy(status, component, std::move(nonfinite_remedy)));
}

Status NonFiniteSolution(const AlgorithmInfo& info, double time, const std::vector<double>& y,
                         const ModelInstance& component, std::string remedy) {
  std::size_t index = 0;
  while (index < y.size() && std::isfinite(y[index])) ++index;
  std::string reason = "the solution became NaN or infinite in y[" + std::to_string(index) + "]";
  const std::vector<std::string>& names = component.model().unknown_names;
  if (index < names.size()) reason += " (" + names[index] + ")";
  return Failure(info, time, std::move(reason), std::move(remedy));
}

double EffectiveMaxStep(const Properties& properties, const StepLimits& limits) {
  return properties.max_time_step > 0 ? properties.max_time_step : limits.manager_max_step;
}

}  // namespace cdpm::runtime
