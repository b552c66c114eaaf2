// A component with no unknowns (a signal source of outputs only) gives every
// algorithm nothing to integrate: each must still reach the stop time.

#include <gtest/gtest.h>

#include <string>

#include "tests/unit/integrators/integrator_harness.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

class Stateless : public ::testing::TestWithParam<const char*> {};

TEST_P(Stateless, ReachesTheStopTimeWithNothingToIntegrate) {
  const bool dae = std::string(GetParam()) == "IDA";
  RunSettings settings;
  settings.stop_time = 0.1;
  settings.time_step = 0.01;
  const RunResult result = RunAlgorithm(GetParam(), dae ? OutputsOnlyDaeModel() : OutputsOnlyModel(), settings);
  ASSERT_TRUE(result.status.ok()) << result.status.failure().reason;
  EXPECT_DOUBLE_EQ(result.time, 0.1);
  EXPECT_EQ(result.sync_steps, 10u);
  EXPECT_TRUE(result.y.empty());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, Stateless,
                         ::testing::Values("Euler", "Heun", "RungeKutta4", "BulirschStoer", "CashKarp", "DormandPrince",
                                           "Fehlberg78", "Rosenbrock4", "CvodeAdams", "CvodeBDF", "IDA"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace cdpm::test
