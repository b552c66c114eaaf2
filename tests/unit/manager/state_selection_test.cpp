// Dynamic state selection in the SimulatorManager: the Cartesian pendulum
// after index reduction, with two state sets, against the pendulum ODE in the
// angle solved independently; switches where the hysteresis says; and a
// singular Jacobian as an error, never a result.

#include "runtime/manager/state_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runtime/manager/simulator_manager.h"
#include "tests/unit/manager/hand_models.h"
#include "tests/unit/manager/pendulum_models.h"

namespace cdpm::runtime::testing {
namespace {

constexpr double kTimeStep = 1e-3;
constexpr double kOutputStep = 0.01;
constexpr double kStopTime = 10;

// theta'' = -(g/L) sin(theta), theta(0) = pi/2 (horizontal), at rest, by
// RK4 with h = 1e-5: its global error (about h^4 times the fourth derivative
// over the run) is below 1e-12, far below the 1e-5 asked of the runs.
class AngleReference {
 public:
  double At(double t) {
    while (t_ + kStep / 2 < t) Step();
    return theta_;
  }

 private:
  static constexpr double kStep = 1e-5;
  static double Acceleration(double theta) { return -kPendulumGravity / kPendulumLength * std::sin(theta); }
  void Step() {
    const double h = kStep;
    const double k1 = omega_, l1 = Acceleration(theta_);
    const double k2 = omega_ + h / 2 * l1, l2 = Acceleration(theta_ + h / 2 * k1);
    const double k3 = omega_ + h / 2 * l2, l3 = Acceleration(theta_ + h / 2 * k2);
    const double k4 = omega_ + h * l3, l4 = Acceleration(theta_ + h * k3);
    theta_ += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    omega_ += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
    t_ += h;
  }
  double t_ = 0;
  double theta_ = std::acos(-1.0) / 2;
  double omega_ = 0;
};

// How often the position set must switch along the reference: its dummy is x
// while |x| >= f |y| and y while |y| >= f |x|, the hysteresis of
// f = kSwitchFraction, sampled at every sync step; at the start the pendulum
// is horizontal, so the dummy is x.
std::size_t ReferenceSwitches() {
  AngleReference reference;
  bool dummy_is_x = true;
  std::size_t switches = 0;
  for (int k = 1; k * kTimeStep <= kStopTime + 1e-9; ++k) {
    const double theta = reference.At(k * kTimeStep);
    const double x = std::abs(std::sin(theta)), y = std::abs(std::cos(theta));
    const bool switch_now = dummy_is_x ? x < kSwitchFraction * y : y < kSwitchFraction * x;
    if (switch_now) {
      dummy_is_x = !dummy_is_x;
      ++switches;
    }
  }
  return switches;
}

struct PendulumRun {
  RunOutcome outcome;
  std::size_t steps = 0;
  std::size_t switches = 0;
  std::string statistics;
  double constraint_error = 0;  // max |x^2 + y^2 - L^2| over the rows
  double angle_error = 0;       // max |atan2(x, -y) - theta_reference|
  std::size_t rows = 0;
};

PendulumRun RunPendulum(std::shared_ptr<const CompiledModel> model, const std::string& algorithm) {
  SimulatorManager manager;
  ComponentSetup setup = Component("", std::move(model), algorithm);
  setup.properties.relative_tolerance = 1e-8;
  setup.properties.absolute_tolerance = 1e-10;
  RowRecorder recorder;
  EXPECT_FALSE(manager.Setup(Timing(kTimeStep, 10, kStopTime, kOutputStep), {std::move(setup)}, {}));
  manager.AddObserver(recorder);
  PendulumRun run;
  run.outcome = manager.Run();
  run.steps = manager.statistics().components.at(0).steps;
  run.switches = manager.statistics().components.at(0).state_switches;
  run.statistics = FormatStatistics(manager.statistics());
  AngleReference reference;
  for (const std::vector<double>& row : recorder.rows) {
    const double x = row[1], y = row[2];  // the columns x, y, vx, vy, ax, ay after time
    run.constraint_error = std::max(run.constraint_error, std::abs(x * x + y * y - kPendulumLength * kPendulumLength));
    run.angle_error = std::max(run.angle_error, std::abs(std::atan2(x, -y) - reference.At(row[0])));
  }
  run.rows = recorder.rows.size();
  return run;
}

void ExpectPendulumRight(const PendulumRun& run, const std::string& algorithm) {
  ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
  EXPECT_EQ(run.rows, 1001u);
  EXPECT_LT(run.constraint_error, 1e-7);
  EXPECT_LT(run.angle_error, 1e-5);
  // Both sets switch together: G2 = (x, y) is G1 = (2x, 2y) scaled.
  EXPECT_NEAR(static_cast<double>(run.switches), 2.0 * static_cast<double>(ReferenceSwitches()), 2);
  EXPECT_NE(run.statistics.find("state switches " + std::to_string(run.switches)), std::string::npos);
  std::printf("[ measured ] %s: steps %zu, switches %zu, constraint error %.2e, angle error %.2e\n",
              algorithm.c_str(), run.steps, run.switches, run.constraint_error, run.angle_error);
}

TEST(StateSelection, ReferenceSwitchesAtEveryQuarterSwing) {
  // The period of a pendulum released horizontally is 4 K(sin(pi/4)) sqrt(L/g)
  // = 2.3678 s, two switches a half period: 16 or 17 in 10 s.
  const std::size_t switches = ReferenceSwitches();
  EXPECT_GE(switches, 16u);
  EXPECT_LE(switches, 17u);
}

TEST(StateSelection, PendulumResidualFormUnderIda) {
  ExpectPendulumRight(RunPendulum(PendulumStateSetsDae(), "IDA"), "IDA");
}

class PendulumOde : public ::testing::TestWithParam<const char*> {};

TEST_P(PendulumOde, KeepsTheConstraintAndTheAngle) {
  ExpectPendulumRight(RunPendulum(PendulumStateSetsOde(), GetParam()), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, PendulumOde,
                         ::testing::Values("CvodeBDF", "CvodeAdams", "RungeKutta4", "DormandPrince", "Rosenbrock4",
                                           "CashKarp", "Fehlberg78", "BulirschStoer"),
                         [](const auto& info) { return std::string(info.param); });

TEST(StateSelection, SwitchesWhereTheHysteresisSays) {
  // G = (cos t, sin t), f = kSwitchFraction: the dummy a gives way to b where
  // |cos t| < f |sin t| (t = atan(1/f)), b to a where |sin t| < f |cos t|
  // (t = pi - atan f), a to b again at pi + atan(1/f); each switch sets s to
  // the new state's value.
  SimulatorManager manager;
  RowRecorder recorder;
  ASSERT_FALSE(manager.Setup(Timing(kTimeStep, 10, 5, kTimeStep), {Component("", TurningStateSet(), "RungeKutta4")}, {}));
  manager.AddObserver(recorder);
  ASSERT_EQ(manager.Run().end, RunEnd::Completed);
  EXPECT_EQ(manager.statistics().components[0].state_switches, 3u);
  const double pi = std::acos(-1.0);
  const double f = kSwitchFraction;
  const double switch_times[] = {std::atan(1 / f), pi - std::atan(f), pi + std::atan(1 / f)};
  // At the start the dummy is a (cos 0 = 1), so s holds b = 20.
  std::vector<double> expected_s{20, 10 + switch_times[0], 20 + switch_times[1], 10 + switch_times[2]};
  std::vector<double> seen_s;
  for (const std::vector<double>& row : recorder.rows) {
    if (seen_s.empty() || row[1] != seen_s.back()) seen_s.push_back(row[1]);
  }
  ASSERT_EQ(seen_s.size(), expected_s.size());
  EXPECT_EQ(seen_s[0], expected_s[0]);
  for (std::size_t i = 1; i < seen_s.size(); ++i) {
    // At the first sync step past the threshold.
    EXPECT_GE(seen_s[i], expected_s[i]);
    EXPECT_LT(seen_s[i], expected_s[i] + kTimeStep + 1e-12);
  }
}

TEST(StateSelection, JacobianSingularForEveryChoiceFailsTheRun) {
  SimulatorManager manager;
  ASSERT_FALSE(manager.Setup(Timing(0.01, 10, 2), {Component("", DegeneratingStateSet(false), "RungeKutta4")}, {}));
  const RunOutcome outcome = manager.Run();
  ASSERT_EQ(outcome.end, RunEnd::SolverFailed);
  EXPECT_DOUBLE_EQ(outcome.failure.time, 1);
  const std::string& reason = outcome.failure.reason;
  EXPECT_NE(reason.find("no valid choice of states"), std::string::npos) << reason;
  EXPECT_NE(reason.find("'a', 'b', 'c'"), std::string::npos) << reason;
  EXPECT_NE(reason.find("'g1', 'g2'"), std::string::npos) << reason;
  EXPECT_FALSE(outcome.failure.remedy.empty());
  EXPECT_DOUBLE_EQ(outcome.time_reached, 1);
}

TEST(StateSelection, JacobianSingularAtTheStartFailsBeforeAnyStep) {
  SimulatorManager manager;
  ASSERT_FALSE(manager.Setup(Timing(0.01, 10, 2), {Component("arm", DegeneratingStateSet(true), "CvodeBDF")}, {}));
  const RunOutcome outcome = manager.Run();
  ASSERT_EQ(outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(outcome.failure.time, 0);
  EXPECT_NE(outcome.failure.reason.find("in component 'arm'"), std::string::npos) << outcome.failure.reason;
  EXPECT_EQ(manager.statistics().components[0].steps, 0u);
}

TEST(StateSelection, ModelsWithoutStateSetsPrintNoSwitches) {
  SimulatorManager manager;
  ASSERT_FALSE(manager.Setup(Timing(0.01, 10, 1), {Component("", Ramp(), "RungeKutta4")}, {}));
  ASSERT_EQ(manager.Run().end, RunEnd::Completed);
  EXPECT_EQ(FormatStatistics(manager.statistics()).find("state switches"), std::string::npos);
}

}  // namespace
}  // namespace cdpm::runtime::testing
