// The user-defined algorithm example (runtime/integrators/examples): it
// registers itself, is found by name, runs, and converges at its order.

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/catalogue/algorithm_table.h"
#include "tests/unit/integrators/event_harness.h"
#include "tests/unit/integrators/event_models.h"
#include "tests/unit/integrators/integrator_harness.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

using runtime::AlgorithmCatalogue;

TEST(UserAlgorithm, RegistersItselfAfterTheBuiltIns) {
  const runtime::AlgorithmInfo* info = AlgorithmCatalogue::Instance().Find("midpoint");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->name, "Midpoint");
  EXPECT_EQ(AlgorithmCatalogue::Instance().All().size(), 12u);
  EXPECT_EQ(AlgorithmCatalogue::Instance().All().back(), info);
  EXPECT_EQ(runtime::AlgorithmTableRow(*info)[0], "Midpoint (user)");
}

double DecayError(double time_step) {
  RunSettings settings;
  settings.stop_time = 1;
  settings.time_step = time_step;
  RunResult result = RunAlgorithm("Midpoint", DecayModel(), settings);
  EXPECT_TRUE(result.status.ok());
  EXPECT_EQ(result.internal_steps, result.sync_steps);
  return std::abs(result.y[0] - std::exp(-1.0));
}

TEST(UserAlgorithm, RunsAndConvergesAtSecondOrder) {
  // One step by hand: x' = -x, h = 0.5: 1 + 0.5 * -(1 - 0.25) = 0.625.
  RunSettings settings;
  settings.stop_time = 0.5;
  settings.time_step = 0.5;
  RunResult one_step = RunAlgorithm("Midpoint", DecayModel(), settings);
  ASSERT_TRUE(one_step.status.ok());
  EXPECT_DOUBLE_EQ(one_step.y[0], 0.625);
  EXPECT_NEAR(std::log2(DecayError(0.01) / DecayError(0.005)), 2.0, 0.1);
}

// The example's events through the same interface: the falling ball's
// crossing at sqrt(2/g) (the midpoint rule is exact for h'' = -g), and the
// ln 2 crossing of x' = -x located at the method's second order.
TEST(UserAlgorithm, StopsAtLocatedCrossings) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 1e-3;
  settings.max_events = 1;
  const EventRunResult ball = RunWithEvents("Midpoint", FallingBallModel(Form::Ode), settings);
  ASSERT_TRUE(ball.status.ok());
  ASSERT_EQ(ball.event_times.size(), 1u);
  EXPECT_NEAR(ball.event_times[0], std::sqrt(2 / kGravity), 1e-10);
  EXPECT_DOUBLE_EQ(ball.time, 1.0);

  auto decay_error = [&](double time_step) {
    settings.time_step = time_step;
    const EventRunResult run = RunWithEvents("Midpoint", DecayCrossingModel(Form::Ode), settings);
    EXPECT_EQ(run.event_times.size(), 1u);
    return run.event_times.empty() ? 1.0 : std::abs(run.event_times[0] - std::log(2.0));
  };
  EXPECT_NEAR(std::log2(decay_error(1e-3) / decay_error(5e-4)), 2.0, 0.3);
}

}  // namespace
}  // namespace cdpm::test
