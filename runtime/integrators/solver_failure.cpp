#include "runtime/integrators/solver_failure.h"

#include <cmath>

namespace cdpm::runtime {

std::string ModelStatusReason(int status, const ModelInstance& component) {
  if (status != kModelNonFinite) return ModelStatusText(status);
  const std::size_t index = component.nonfinite_index();
  std::string reason = "the model produced NaN or infinity in y[" + std::to_string(index) + "]";
  const std::vector<std::string>& names = component.model().unknown_names;
  if (index < names.size()) reason += " (" + names[index] + ")";
  return reason;
}

std::string ModelStatusRemedy(int status, std::string nonfinite_remedy) {
  switch (status) {
    case kModelLoopSolveFailed:
      return "use DAE form (SolverType = DAE) so that IDA solves the loop, or give the loop's unknowns start values "
             "nearer the solution";
    case kModelSingularLoop:
      return "use DAE form (SolverType = DAE) so that IDA solves the loop";
    case kModelNonFinite:
      return nonfinite_remedy;
    default:
      return "";
  }
}

Status Failure(const AlgorithmInfo& info, double time, std::string reason, std::string remedy) {
  return Status::Fail({info.name, time, std::move(reason), std::move(remedy)});
}

Status ModelFailure(const AlgorithmInfo& info, double time, int status, const ModelInstance& component,
                    std::string nonfinite_remedy) {
  return Failure(info, time, ModelStatusReason(status, component),
                 ModelStatusRemedy(status, std::move(nonfinite_remedy)));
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
