#include "runtime/integrators/solver_failure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace cdpm::runtime {

namespace {

// Loop members named in a remedy: those with the largest residuals.
constexpr std::size_t kGuessesNamed = 3;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// "Newton did not converge on the algebraic loop of 'vd', 'i' (30 iterations);
// at the last iterate: vd = 5 (residual 4.3, equation at m.cdpm:12:5), ...".
std::string LoopFailureReason(int status, const CompiledModel& model, const LoopFailure& failure) {
  const NewtonLoop& loop = model.newton_loops.at(failure.loop);
  std::string members;
  for (const std::string& member : loop.members) members += (members.empty() ? "'" : ", '") + member + "'";
  std::string reason = status == kModelSingularLoop
                           ? "Newton's matrix of the algebraic loop of " + members + " is singular after " +
                                 std::to_string(failure.iterations) + " iterations"
                           : "Newton did not converge on the algebraic loop of " + members + " (" +
                                 std::to_string(failure.iterations) + " iterations)";
  if (failure.stalled)
    reason += ": no step along Newton's direction reduces the residuals, as at a minimum of their size that is not "
              "a root, so the loop may have no solution near here";
  reason += "; at the last iterate:";
  for (std::size_t i = 0; i < loop.members.size(); ++i) {
    reason += (i == 0 ? " " : ", ") + loop.members[i] + " = " + Number(failure.values.at(i)) + " (residual " +
              Number(failure.residuals.at(i));
    if (!loop.equations.at(i).empty()) reason += ", equation at " + loop.equations[i];
    reason += ")";
  }
  return reason;
}

std::string LoopFailureRemedy(const CompiledModel& model, const LoopFailure& failure) {
  const NewtonLoop& loop = model.newton_loops.at(failure.loop);
  std::vector<std::size_t> order(loop.members.size());
  std::iota(order.begin(), order.end(), 0);
  // Largest residual first; a NaN one is the largest.
  auto size_of = [&](std::size_t i) {
    const double residual = std::fabs(failure.residuals.at(i));
    return std::isnan(residual) ? HUGE_VAL : residual;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size_of(a) > size_of(b); });
  order.resize(std::min(order.size(), kGuessesNamed));
  std::string names, hints;
  for (std::size_t i : order) {
    names += (names.empty() ? "'" : ", '") + loop.members[i] + "'";
    hints += (hints.empty() ? "" : ", ") + loop.guesses.at(i);
  }
  return "give " + names + (order.size() == 1 ? " a start guess" : " start guesses") + " near the solution: " + hints +
         " (Newton starts there, then from the previous solution); or use DAE form (SolverType = DAE) so that IDA "
         "solves the loop";
}

}  // namespace

std::string ModelStatusReason(int status, const ModelInstance& component) {
  if (const std::optional<LoopFailure>& failure = component.loop_failure();
      failure && (status == kModelLoopSolveFailed || status == kModelSingularLoop))
    return LoopFailureReason(status, component.model(), *failure);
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
  if (const std::optional<LoopFailure>& failure = component.loop_failure();
      failure && (status == kModelLoopSolveFailed || status == kModelSingularLoop))
    return LoopFailureRemedy(component.model(), *failure);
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
