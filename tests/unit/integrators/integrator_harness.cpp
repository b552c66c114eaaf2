#include "tests/unit/integrators/integrator_harness.h"

#include <algorithm>
#include <cmath>

namespace cdpm::test {

using namespace cdpm::runtime;

RunResult RunAlgorithm(std::string_view algorithm, const CompiledModel& model, const RunSettings& settings) {
  RunResult result;
  ModelInstance component(model);
  std::vector<unsigned char> preset(model.parameter_count + model.unknown_count + model.input_count, 0);
  if (model.initialize) component.Initialize(preset.data());
  std::copy(settings.parameters.begin(), settings.parameters.end(), component.p.begin());
  std::copy(settings.start_values.begin(), settings.start_values.end(), component.y.begin());
  std::copy(settings.start_derivatives.begin(), settings.start_derivatives.end(), component.yp.begin());

  std::unique_ptr<IntegrationBase> integrator = AlgorithmRegistry::Instance().Create(algorithm);
  if (!integrator) {
    result.status = Status::Fail({std::string(algorithm), 0, "no such algorithm", ""});
    return result;
  }
  StepLimits limits;
  limits.time_step = settings.time_step;
  limits.manager_max_step = settings.manager_max_step > 0 ? settings.manager_max_step : settings.time_step;
  result.status = integrator->Initialize(component, 0, settings.properties, limits);
  for (std::size_t step = 1; result.status.ok() && result.time < settings.stop_time; ++step) {
    const double t_end = std::min(settings.stop_time, static_cast<double>(step) * settings.time_step);
    AdvanceReport report;
    result.status = integrator->Advance(t_end, false, report);
    result.time = report.time_reached;
    result.internal_steps += report.internal_steps;
    ++result.sync_steps;
  }
  result.y = component.y;
  result.yp = component.yp;
  return result;
}

double SignificantDigits(const std::vector<double>& y, const std::vector<double>& reference) {
  double worst = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    worst = std::max(worst, std::abs(y[i] - reference[i]) / std::abs(reference[i]));
  }
  return -std::log10(worst);
}

}  // namespace cdpm::test
