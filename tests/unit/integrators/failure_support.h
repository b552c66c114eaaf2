#pragma once

// What the failure tests share: a run's failure, and run settings by stop
// time and TimeStep.

#include <gtest/gtest.h>

#include "tests/unit/integrators/integrator_harness.h"

namespace cdpm::test {

inline const runtime::IntegrationFailure& FailureOf(const RunResult& result) {
  EXPECT_FALSE(result.status.ok());
  return result.status.failure();
}

inline RunSettings Settings(double stop_time, double time_step) {
  RunSettings settings;
  settings.stop_time = stop_time;
  settings.time_step = time_step;
  return settings;
}

}  // namespace cdpm::test
