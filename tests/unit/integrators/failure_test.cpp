// Every failure comes back as a typed failure naming the algorithm, the time
// reached and the solver's reason, never as a crash, a hang or a print.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/integrators/failure_support.h"
#include "tests/unit/integrators/integrator_harness.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

using ::testing::HasSubstr;

TEST(Failure, TooMuchWorkNamesMaxNumSteps) {
  // ROBER is stiff: the Adams formulas need far more than 500 steps to 1e5.
  RunSettings settings = Settings(1e5, 1e5);
  settings.properties.max_num_steps = 500;
  const RunResult result = RunAlgorithm("CvodeAdams", RoberModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "CvodeAdams");
  EXPECT_EQ(failure.reason, "too much work (MaxNumSteps = 500 reached)");
  EXPECT_GT(failure.time, 0);
  EXPECT_LT(failure.time, 1e5);
  EXPECT_THAT(failure.remedy, HasSubstr("increase MaxNumSteps"));
  EXPECT_THAT(failure.remedy, HasSubstr("CvodeBDF"));
}

TEST(Failure, OdeintTooMuchWorkOnAStiffProblem) {
  // An explicit method on VDPOL crawls at its stability limit of about 1e-6.
  RunSettings settings = Settings(2, 2);
  const RunResult result = RunAlgorithm("DormandPrince", VdpolModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "DormandPrince");
  EXPECT_EQ(failure.reason, "too much work (100000 internal steps in one TimeStep)");
  EXPECT_GT(failure.time, 0);
  EXPECT_LT(failure.time, 2);
  EXPECT_THAT(failure.remedy, HasSubstr("CvodeBDF or Rosenbrock4"));
}

TEST(Failure, ErrorTestFailuresWhenMinTimeStepHidesAJump) {
  // A step of at least 1e-3 across the jump at 0.503 always fails the error test.
  RunSettings settings = Settings(1, 0.1);
  settings.properties.min_time_step = 1e-3;
  settings.properties.relative_tolerance = 1e-8;
  settings.properties.absolute_tolerance = 1e-8;
  const RunResult result = RunAlgorithm("CvodeAdams", JumpModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "CvodeAdams");
  EXPECT_EQ(failure.reason, "error test failures");
  EXPECT_NEAR(failure.time, 0.503, 0.0011);
}

TEST(Failure, ConvergenceTestFailuresWhenMinTimeStepIsTooLarge) {
  // VDPOL's fast transitions need steps far below 1e-3; Newton cannot follow.
  RunSettings settings = Settings(2, 0.1);
  settings.properties.min_time_step = 1e-3;
  settings.properties.relative_tolerance = 1e-8;
  settings.properties.absolute_tolerance = 1e-8;
  const RunResult result = RunAlgorithm("CvodeBDF", VdpolModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "CvodeBDF");
  EXPECT_EQ(failure.reason, "convergence test failures");
  EXPECT_LT(failure.time, 2);
}

TEST(Failure, ConvergenceTestFailuresWithAWrongJacobian) {
  RunSettings settings = Settings(1, 0.1);
  settings.properties.min_time_step = 1e-3;
  const RunResult result = RunAlgorithm("CvodeBDF", WrongJacobianModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.reason, "convergence test failures");
  EXPECT_THAT(failure.remedy, HasSubstr("IDA"));
}

TEST(Failure, InconsistentDaeStartIsReportedByIda) {
  const RunResult result = RunAlgorithm("IDA", UnsolvableAlgebraicModel(), Settings(1, 0.1));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "IDA");
  EXPECT_DOUBLE_EQ(failure.time, 0);
  EXPECT_THAT(failure.reason, HasSubstr("inconsistent initial conditions (IDACalcIC failed: IDA_"));
  EXPECT_FALSE(failure.remedy.empty());
}

TEST(Failure, OdeAlgorithmRefusesADae) {
  const RunResult result = RunAlgorithm("CvodeBDF", RoberDaeModel(), Settings(1, 0.1));
  EXPECT_THAT(FailureOf(result).reason, HasSubstr("needs a DAE algorithm"));
}

TEST(Failure, IdaRefusesAnOdeWithoutResidual) {
  const RunResult result = RunAlgorithm("IDA", RoberModel(), Settings(1, 0.1));
  EXPECT_THAT(FailureOf(result).reason, HasSubstr("without a residual form"));
}

TEST(Failure, MinTimeStepAboveMaxTimeStep) {
  RunSettings settings = Settings(1, 0.1);
  settings.properties.min_time_step = 0.5;
  const RunResult result = RunAlgorithm("CvodeAdams", DecayModel(), settings);
  EXPECT_EQ(FailureOf(result).reason, "MinTimeStep is larger than MaxTimeStep");
}

}  // namespace
}  // namespace cdpm::test
