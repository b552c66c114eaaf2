// The failure-mode table of docs/solvers.md, one test per applicable cell:
// each algorithm that can meet a mode is driven into it by a model whose
// failure follows from its equations, and must name the mode, the time and a
// remedy, and leave only finite numbers in the state.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/unit/integrators/failure_support.h"
#include "tests/unit/integrators/integrator_harness.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using ::testing::Values;

void ExpectFiniteState(const RunResult& result) {
  for (double value : result.y) EXPECT_TRUE(std::isfinite(value)) << value;
}

std::string NameOf(const ::testing::TestParamInfo<const char*>& info) { return info.param; }

// ---- too much work

// x'' = -w^2 x with w = 1e4 over one TimeStep of 100 s is 1.6e5 periods; no
// explicit or Rosenbrock method resolves a period in fewer than a few steps,
// so each needs far more than the cap of 100,000 steps in that TimeStep.
class OdeintTooMuchWork : public ::testing::TestWithParam<const char*> {};

TEST_P(OdeintTooMuchWork, StopsAtTheStepCapOfOneTimeStep) {
  RunSettings settings = Settings(100, 100);
  settings.parameters = {1e4};
  const RunResult result = RunAlgorithm(GetParam(), OscillatorModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "too much work (100000 internal steps in one TimeStep)");
  EXPECT_EQ(result.internal_steps, 100000u);
  EXPECT_GT(failure.time, 0);
  EXPECT_LT(failure.time, 100);
  EXPECT_THAT(failure.remedy, HasSubstr("shorter TimeStep"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, OdeintTooMuchWork,
                         Values("BulirschStoer", "CashKarp", "DormandPrince", "Fehlberg78", "Rosenbrock4"), NameOf);

TEST(OdeintTooMuchWorkRemedy, Rosenbrock4DoesNotSuggestItself) {
  RunSettings settings = Settings(100, 100);
  settings.parameters = {1e4};
  const RunResult result = RunAlgorithm("Rosenbrock4", OscillatorModel(), settings);
  EXPECT_THAT(FailureOf(result).remedy, Not(HasSubstr("Rosenbrock4")));
  EXPECT_THAT(FailureOf(result).remedy, HasSubstr("CvodeBDF"));
}

// ROBER to 1e5 takes any SUNDIALS method hundreds of steps; 20 are allowed.
class SundialsTooMuchWork : public ::testing::TestWithParam<const char*> {};

TEST_P(SundialsTooMuchWork, NamesMaxNumSteps) {
  RunSettings settings = Settings(1e5, 1e5);
  settings.properties.max_num_steps = 20;
  const bool dae = std::string(GetParam()) == "IDA";
  const RunResult result = RunAlgorithm(GetParam(), dae ? RoberDaeModel() : RoberModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "too much work (MaxNumSteps = 20 reached)");
  EXPECT_EQ(result.internal_steps, 20u);
  EXPECT_GT(failure.time, 0);
  EXPECT_LT(failure.time, 1e5);
  EXPECT_THAT(failure.remedy, HasSubstr("increase MaxNumSteps"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, SundialsTooMuchWork, Values("CvodeAdams", "CvodeBDF", "IDA"), NameOf);

// ---- error test failures

// x = 1/(1 - t): near t = 1 the error test keeps failing until the step is
// below the rounding level of t, with x still finite (about 1e13 there).
class OdeintErrorTestFailures : public ::testing::TestWithParam<const char*> {};

TEST_P(OdeintErrorTestFailures, ShrinkTheStepToUnderflowAtABlowUp) {
  const RunResult result = RunAlgorithm(GetParam(), BlowUpModel(), Settings(2, 0.01));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_THAT(failure.reason, StartsWith("error test failures: step size underflow (h = "));
  // Within the tolerances of the analytic blow-up time.
  EXPECT_NEAR(failure.time, 1.0, 1e-3);
  EXPECT_THAT(failure.remedy, HasSubstr("grows without bound"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, OdeintErrorTestFailures,
                         Values("BulirschStoer", "CashKarp", "DormandPrince", "Fehlberg78", "Rosenbrock4"), NameOf);

// The jump of x' from 0 to 1e3 at t = 0.503 gives a step of 1e-3 across it a
// local error of about 0.5 * 1e3 * 1e-3 = 0.5, far above 1e-8, however often it is retried.
class SundialsErrorTestFailures : public ::testing::TestWithParam<const char*> {};

TEST_P(SundialsErrorTestFailures, WhenMinTimeStepHidesAJump) {
  RunSettings settings = Settings(1, 0.1);
  settings.properties.min_time_step = 1e-3;
  settings.properties.relative_tolerance = 1e-8;
  settings.properties.absolute_tolerance = 1e-8;
  const bool dae = std::string(GetParam()) == "IDA";
  const RunResult result = RunAlgorithm(GetParam(), dae ? DaeJumpModel() : JumpModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "error test failures");
  EXPECT_NEAR(failure.time, 0.503, 0.0011);
  EXPECT_THAT(failure.remedy, HasSubstr("lower MinTimeStep"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, SundialsErrorTestFailures, Values("CvodeAdams", "CvodeBDF", "IDA"), NameOf);

// ---- convergence failures

// A Jacobian of the wrong sign makes each Newton correction move away from
// the root x = 1 of x' = -1e6 (x - 1); MinTimeStep stops the step from
// shrinking to where the iteration would converge anyway.
class SundialsConvergenceFailures : public ::testing::TestWithParam<const char*> {};

TEST_P(SundialsConvergenceFailures, WithAWrongJacobian) {
  RunSettings settings = Settings(1, 0.1);
  settings.properties.min_time_step = 1e-3;
  const bool dae = std::string(GetParam()) == "IDA";
  if (dae) settings.start_derivatives = {1e6};  // consistent at t = 0: x' = -1e6 (0 - 1)
  const RunResult result = RunAlgorithm(GetParam(), dae ? DaeWrongJacobianModel() : WrongJacobianModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "convergence test failures");
  EXPECT_LT(failure.time, 1);
  EXPECT_THAT(failure.remedy, HasSubstr("MaxTimeStep"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, SundialsConvergenceFailures, Values("CvodeAdams", "CvodeBDF", "IDA"), NameOf);

// ---- a state that overflows although the derivatives are finite

// A constant derivative makes every error estimate vanish, so each
// algorithm's steps grow to MaxTimeStep = 1 and the first one overflows
// runaway = 1e308 + 1e308; the failure names that unknown, not the calm one.
// (Rosenbrock4's error estimate rejects that step instead, down to underflow.)
class AdaptiveOverflow : public ::testing::TestWithParam<const char*> {};

TEST_P(AdaptiveOverflow, NamesTheUnknownThatOverflowed) {
  RunSettings settings = Settings(1, 1);
  const RunResult result = RunAlgorithm(GetParam(), OverflowingSecondStateModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "the solution became NaN or infinite in y[1] (runaway)");
  EXPECT_LT(failure.time, 0.8);
  EXPECT_THAT(failure.remedy, HasSubstr("MaxTimeStep"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, AdaptiveOverflow,
                         Values("BulirschStoer", "CashKarp", "DormandPrince", "Fehlberg78"), NameOf);

// x' = 0.5 x with TimeStep 100 multiplies x by 1 + 50 = 51 per Euler step and
// by 1 + 50 + 50^2/2 = 1301 per Heun step, with derivatives (0.5 x, and Heun's
// 0.5 * 51 x) still finite: 51^180 = 10^307.4 but 51^181 = 10^309.1 overflows
// (DBL_MAX = 10^308.25), as does 1301^99 = 10^308.3 after 1301^98 = 10^305.2.
struct OverflowCase {
  const char* algorithm;
  int finite_steps;  // steps before the one that overflows
  double growth;     // per step
};

class FixedStepOverflow : public ::testing::TestWithParam<OverflowCase> {};

TEST_P(FixedStepOverflow, KeepsTheLastFiniteState) {
  RunSettings settings = Settings(1e5, 100);
  settings.parameters = {-0.5};
  const RunResult result = RunAlgorithm(GetParam().algorithm, DecayModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.reason, "the solution became NaN or infinite in y[0] (y1)");
  EXPECT_DOUBLE_EQ(failure.time, 100.0 * GetParam().finite_steps);
  EXPECT_THAT(failure.remedy, HasSubstr("reduce TimeStep"));
  ASSERT_EQ(result.y.size(), 1u);
  EXPECT_NEAR(std::log10(result.y[0]), GetParam().finite_steps * std::log10(GetParam().growth), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, FixedStepOverflow,
                         Values(OverflowCase{"Euler", 180, 51}, OverflowCase{"Heun", 98, 1301}),
                         [](const auto& info) { return std::string(info.param.algorithm); });

// ---- a singular iteration matrix

// dF/dz = 2 z = 0 at the start z = 0: the row of z in dF/dy + cj dF/dy' is zero
// for every cj, so no step size makes the dense LU factorisation succeed.
TEST(IdaSingularIterationMatrix, IsNamedWithItsRemedy) {
  const RunResult result = RunAlgorithm("IDA", SingularAlgebraicModel(), Settings(1, 0.1));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, "IDA");
  EXPECT_DOUBLE_EQ(failure.time, 0);
  EXPECT_THAT(failure.reason, HasSubstr("IDA_NO_RECOVERY: singular iteration matrix (no pivot in the column of y[1] (z))"));
  EXPECT_THAT(failure.remedy, HasSubstr("algebraic unknown"));
  ExpectFiniteState(result);
}

TEST(IdaSingularIterationMatrix, DuringTheRunIsNamedToo) {
  const RunResult result = RunAlgorithm("IDA", SingularAfterHalfSecondModel(), Settings(1, 0.01));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.reason, "singular iteration matrix (no pivot in the column of y[1] (z))");
  EXPECT_GE(failure.time, 0.5 - 0.011);  // the last step that ended before the Jacobian turned singular
  EXPECT_LT(failure.time, 1);
  EXPECT_THAT(failure.remedy, HasSubstr("algebraic unknown"));
  ExpectFiniteState(result);
}

// z^2 + 1 = 0 has no real root; from z = 1 (where dF/dz = 2 is not singular) Newton wanders without converging.
TEST(IdaInconsistentStart, WithoutASingularMatrixAsksForBetterStartValues) {
  RunSettings settings = Settings(1, 0.1);
  settings.start_values = {1, 1};
  const RunResult result = RunAlgorithm("IDA", UnsolvableAlgebraicModel(), settings);
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_DOUBLE_EQ(failure.time, 0);
  EXPECT_THAT(failure.reason, StartsWith("inconsistent initial conditions (IDACalcIC failed: IDA_"));
  EXPECT_THAT(failure.reason, Not(HasSubstr("singular")));
  EXPECT_THAT(failure.remedy, HasSubstr("give start values that satisfy the algebraic equations"));
}

// ---- a failed algebraic-loop solve inside the right-hand side

class LoopSolveFailure : public ::testing::TestWithParam<const char*> {};

TEST_P(LoopSolveFailure, NamesTheLoopAndSuggestsDaeForm) {
  const RunResult result = RunAlgorithm(GetParam(), LoopFailsAfterHalfSecondModel(), Settings(1, 0.01));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "algebraic loop solve did not converge");
  EXPECT_NEAR(failure.time, 0.5, 0.011);
  EXPECT_LE(result.time, 0.5);
  EXPECT_THAT(failure.remedy, HasSubstr("SolverType = DAE"));
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, LoopSolveFailure,
                         Values("Euler", "Heun", "RungeKutta4", "BulirschStoer", "CashKarp", "DormandPrince",
                                "Fehlberg78", "Rosenbrock4", "CvodeAdams", "CvodeBDF"),
                         NameOf);

// ---- NaN or infinity from the model

// NaN from t = 0.5 on, whatever the step: no retry can recover, so every
// algorithm ends there, naming the unknown, with the state before it kept.
class PersistentNonFinite : public ::testing::TestWithParam<const char*> {};

TEST_P(PersistentNonFinite, NamesTheUnknownAndTheTime) {
  const bool dae = std::string(GetParam()) == "IDA";
  const RunResult result =
      RunAlgorithm(GetParam(), dae ? NanResidualAfterHalfSecondModel() : NanAfterHalfSecondModel(), Settings(1, 0.01));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.algorithm, GetParam());
  EXPECT_EQ(failure.reason, "the model produced NaN or infinity in y[0] (x)");
  EXPECT_NEAR(failure.time, 0.5, 0.011);
  EXPECT_LE(result.time, 0.5);
  EXPECT_FALSE(failure.remedy.empty());
  ExpectFiniteState(result);
  // x = exp(-t) up to the failure, to the default tolerances.
  ASSERT_EQ(result.y.size(), 1u);
  EXPECT_NEAR(result.y[0], std::exp(-result.time), 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, PersistentNonFinite,
                         Values("Euler", "Heun", "RungeKutta4", "BulirschStoer", "CashKarp", "DormandPrince",
                                "Fehlberg78", "Rosenbrock4", "CvodeAdams", "CvodeBDF", "IDA"),
                         NameOf);

// One NaN, on the 20th evaluation: the SUNDIALS methods treat NaN as a
// recoverable failure, retry with a smaller step and finish on exp(-t).
class RecoverableNonFinite : public ::testing::TestWithParam<const char*> {};

TEST_P(RecoverableNonFinite, IsRetriedAndTheRunFinishes) {
  const bool dae = std::string(GetParam()) == "IDA";
  const RunResult result = RunAlgorithm(GetParam(), dae ? DaeNanOnceModel() : NanOnceModel(), Settings(1, 0.1));
  ASSERT_TRUE(result.status.ok()) << result.status.failure().reason;
  EXPECT_GT(nan_once_evaluations, kNanOnceEvaluation);  // the NaN was met, and evaluation went on
  EXPECT_DOUBLE_EQ(result.time, 1);
  ASSERT_EQ(result.y.size(), 1u);
  EXPECT_NEAR(result.y[0], std::exp(-1.0), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, RecoverableNonFinite, Values("CvodeAdams", "CvodeBDF", "IDA"), NameOf);

// The other algorithms have no way to reject a step on a model failure, so
// the same single NaN ends their run cleanly (docs/solvers.md says so).
class UnrecoveredNonFinite : public ::testing::TestWithParam<const char*> {};

TEST_P(UnrecoveredNonFinite, EndsTheRunAtTheNan) {
  const RunResult result = RunAlgorithm(GetParam(), NanOnceModel(), Settings(1, 0.01));
  const runtime::IntegrationFailure& failure = FailureOf(result);
  EXPECT_EQ(failure.reason, "the model produced NaN or infinity in y[0] (x)");
  EXPECT_EQ(nan_once_evaluations, kNanOnceEvaluation);  // nothing was evaluated after it
  EXPECT_LT(failure.time, 1);
  ExpectFiniteState(result);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, UnrecoveredNonFinite,
                         Values("Euler", "Heun", "RungeKutta4", "BulirschStoer", "CashKarp", "DormandPrince",
                                "Fehlberg78", "Rosenbrock4"),
                         NameOf);

}  // namespace
}  // namespace cdpm::test
