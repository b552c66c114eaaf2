#include "tests/unit/integrators/event_harness.h"

#include <algorithm>
#include <memory>
#include <string>

namespace cdpm::test {

using namespace cdpm::runtime;

EventRunResult RunWithEvents(std::string_view algorithm, const CompiledModel& model, const EventRunSettings& settings) {
  EventRunResult result;
  ModelInstance component(model);
  std::vector<unsigned char> preset(model.parameter_count + model.unknown_count + model.input_count, 0);
  component.Initialize(preset.data());
  std::unique_ptr<IntegrationBase> integrator = AlgorithmRegistry::Instance().Create(algorithm);
  if (!integrator) {
    result.status = Status::Fail({std::string(algorithm), 0, "no such algorithm", ""});
    return result;
  }
  result.status = integrator->Initialize(component, 0, settings.properties, {settings.time_step, settings.time_step});
  double t = 0;
  for (std::size_t step = 1; result.status.ok() && t < settings.stop_time; ++step) {
    const double t_end = std::min(settings.stop_time, static_cast<double>(step) * settings.time_step);
    while (result.status.ok() && t < t_end) {
      AdvanceReport report;
      result.status = integrator->Advance(t_end, settings.may_stop_early, report);
      t = report.time_reached;
      if (!result.status.ok() || !report.crossing_found) continue;
      result.event_times.push_back(t);
      if (result.event_times.size() > settings.max_events) {
        result.status = Status::Fail({std::string(algorithm), t, "too many events", ""});
        break;
      }
      for (std::uint32_t crossed : report.crossed) {
        double& memory = component.u[model.crossings[crossed].memory_input];
        memory = memory != 0 ? 0 : 1;
      }
      if (settings.on_event) settings.on_event(component, t);
      result.status = integrator->Restart(t);
    }
  }
  result.time = t;
  result.y = component.y;
  result.evaluations = component.counts().rhs;
  return result;
}

}  // namespace cdpm::test
