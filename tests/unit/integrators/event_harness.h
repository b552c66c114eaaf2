#pragma once

// Runs one algorithm over a model with state crossings in sync steps, doing
// at each located crossing what the SimulatorManager's event handling does
// for these tests' models: the crossed relations take their new truth, the
// test's actions run, and the algorithm restarts at t*.

#include <functional>
#include <string_view>
#include <vector>

#include "runtime/integrators/integration_base.h"

namespace cdpm::test {

struct EventRunSettings {
  double stop_time = 1;
  double time_step = 0.01;
  runtime::Properties properties;
  bool may_stop_early = false;
  std::size_t max_events = 100;
  // Called after the memories of the crossed relations were flipped.
  std::function<void(runtime::ModelInstance&, double t)> on_event;
};

struct EventRunResult {
  runtime::Status status = runtime::Status::Ok();
  double time = 0;
  std::vector<double> event_times;
  std::vector<double> y;
  std::size_t evaluations = 0;  // the model's right-hand side or residual evaluations
};

EventRunResult RunWithEvents(std::string_view algorithm, const runtime::CompiledModel& model,
                             const EventRunSettings& settings);

}  // namespace cdpm::test
