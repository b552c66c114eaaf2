// Located zero crossings (IntegrationBase::Advance, CrossingWatch): every
// algorithm stops at t* where a state crossing's relation leaves its memory,
// against closed forms; the measured errors are in docs/solvers.md "Events".

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "tests/unit/integrators/event_harness.h"
#include "tests/unit/integrators/event_models.h"
#include "tests/unit/integrators/test_models.h"

namespace cdpm::test {
namespace {

using runtime::AdvanceReport;
using runtime::CompiledModel;

const char* const kAlgorithms[] = {"Euler",      "Heun",      "RungeKutta4", "BulirschStoer", "CashKarp", "DormandPrince",
                                   "Fehlberg78", "Rosenbrock4", "CvodeAdams", "CvodeBDF",    "IDA"};

bool IsFixedStep(const std::string& name) { return name == "Euler" || name == "Heun" || name == "RungeKutta4"; }
bool IsDense(const std::string& name) {
  return name == "DormandPrince" || name == "BulirschStoer" || name == "Rosenbrock4";
}
Form FormFor(const std::string& name) { return name == "IDA" ? Form::Residual : Form::Ode; }

runtime::Properties Tolerances(double relative) {
  runtime::Properties properties;
  properties.relative_tolerance = relative;
  properties.absolute_tolerance = relative * 1e-2;
  properties.max_num_steps = 100000;
  return properties;
}

class EveryAlgorithm : public ::testing::TestWithParam<const char*> {
 protected:
  std::string name() const { return GetParam(); }
  Form form() const { return FormFor(name()); }
};

// The ball's first crossing t* = sqrt(2/g). h'' = -g is a polynomial that
// Heun, RungeKutta4 and the adaptive methods integrate exactly (up to their
// error control), so their t* is as good as the locating tolerance or the
// solver's root tolerance; Euler's h carries its first-order error, dt t g / 2
// in h, dt / 2 in t*.
TEST_P(EveryAlgorithm, FallingBallStopsAtTheCrossing) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 1e-3;
  settings.properties = Tolerances(1e-10);
  settings.max_events = 1;
  double height_at_event = 1;
  settings.on_event = [&](runtime::ModelInstance& component, double) { height_at_event = component.y[0]; };
  const EventRunResult run = RunWithEvents(name(), FallingBallModel(form()), settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_EQ(run.event_times.size(), 1u);
  const double exact = std::sqrt(2 / kGravity);
  const double error = std::abs(run.event_times[0] - exact);
  std::printf("[measured] %s falling ball t* error %.2e\n", name().c_str(), error);
  EXPECT_NEAR(run.event_times[0], exact, name() == "Euler" ? 0.5e-3 + 1e-6 : 1e-8);
  EXPECT_LE(height_at_event, 0.0);  // t* is the right end: the relation h < 0 already holds
  EXPECT_NEAR(height_at_event, 0.0, 1e-8);  // on the method's own solution (Euler's too)
}

// The bouncing ball (h0 = 1, e = 0.8): its first five bounce times, against
// t_1 = sqrt(2/g), t_{k+1} = t_k + 2 e^k g t_1 / g. Each bounce is followed a
// moment later by the relation leaving `h < 0` again as the ball rises, an
// event with nothing to do.
TEST_P(EveryAlgorithm, BouncingBallFiveBounces) {
  constexpr double kRestitution = 0.8;
  EventRunSettings settings;
  settings.stop_time = 3;
  settings.time_step = 1e-3;
  settings.properties = Tolerances(1e-10);
  std::vector<double> bounces;
  settings.on_event = [&](runtime::ModelInstance& component, double t) {
    if (component.u[0] == 0) return;  // the ball left the floor
    bounces.push_back(t);
    component.y[1] = -kRestitution * component.y[1];
  };
  const EventRunResult run = RunWithEvents(name(), FallingBallModel(form()), settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_GE(bounces.size(), 5u);
  double exact = std::sqrt(2 / kGravity);
  const double impact_speed = kGravity * exact;
  double worst = 0;
  for (int k = 0; k < 5; ++k) {
    worst = std::max(worst, std::abs(bounces[k] - exact));
    exact += 2 * std::pow(kRestitution, k + 1) * impact_speed / kGravity;
  }
  std::printf("[measured] %s bouncing ball worst of 5 bounce times %.2e\n", name().c_str(), worst);
  // Euler: dt/2 in each fall's duration, and an impact speed off by g dt/2
  // that each later flight carries: 1.5e-2 measured by the fifth bounce, the
  // rest in the first-order estimate. The others are exact for h'' = -g, up
  // to their error control and the locating tolerance.
  const double tolerance = name() == "Euler" ? 3e-2 : 1e-8;
  EXPECT_LT(worst, tolerance);
}

// x' = -x crossing 0.5 at ln 2: the adaptive methods at rtol 1e-10.
TEST_P(EveryAlgorithm, DecayCrossesAtLn2) {
  if (IsFixedStep(name())) GTEST_SKIP() << "the order test below";
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 0.01;
  settings.properties = Tolerances(1e-10);
  settings.max_events = 1;
  const EventRunResult run = RunWithEvents(name(), DecayCrossingModel(form()), settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_EQ(run.event_times.size(), 1u);
  const double error = std::abs(run.event_times[0] - std::log(2.0));
  std::printf("[measured] %s decay t* error %.2e\n", name().c_str(), error);
  EXPECT_LT(error, 1e-8);
}

// g = x - 0.5 with x = t and TimeStep 0.125: the relation x >= 0.5 turns true
// exactly at the end of the fourth sync step (DifferentialEquations #258: an
// event on a step point is missed). It is found there, not a step later.
TEST_P(EveryAlgorithm, CrossingExactlyAtAStepEnd) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 0.125;
  settings.properties = Tolerances(1e-8);
  settings.max_events = 1;
  const EventRunResult run = RunWithEvents(name(), LinearCrossingModel(form(), /*strict=*/false), settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_EQ(run.event_times.size(), 1u);
  EXPECT_NEAR(run.event_times[0], 0.5, 1e-12);
}

// g = x with x(0) = 0, x' = 1: `x > 0` is false at t0, where g is exactly 0,
// and true right after (OrdinaryDiffEq #2689: a condition zero at t0 never
// fires; SUNDIALS does not report a g leaving an exact zero).
TEST_P(EveryAlgorithm, RelationZeroAtTheStartFiresWhenItTurnsTrue) {
  EventRunSettings settings;
  settings.stop_time = 0.5;
  settings.time_step = 0.125;
  settings.properties = Tolerances(1e-8);
  settings.max_events = 1;
  CompiledModel model = LinearCrossingModel(form(), /*strict=*/true);
  model.initialize = [](double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
    p[0] = 0;  // c = 0: g = x
    y[0] = 0;
    yp[0] = 1;
    u[0] = 0;
    return static_cast<int>(runtime::kModelOk);
  };
  const EventRunResult run = RunWithEvents(name(), model, settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_EQ(run.event_times.size(), 1u);
  EXPECT_GT(run.event_times[0], 0.0);
  EXPECT_LT(run.event_times[0], 1e-9);
}

// After the event at t* the relation holds its new truth: a Restart(t*) must
// not report it again. The ball is stopped in the floor (no crossing is
// left), then the same with h = 0 exactly and v = 1: the relation `h < 0`
// is false at its zero while its memory says true, so it is inactive until
// its live truth is its memory again, and nothing fires at t*.
TEST_P(EveryAlgorithm, NoCrossingRightAfterRestart) {
  for (const bool at_zero : {false, true}) {
    EventRunSettings settings;
    settings.stop_time = 0.6;
    settings.time_step = 0.01;
    settings.properties = Tolerances(1e-8);
    settings.on_event = [&](runtime::ModelInstance& component, double) {
      if (at_zero) {
        component.y = {0, 1};
        component.yp = {1, -kGravity};
      }
    };
    const EventRunResult run = RunWithEvents(name(), FallingBallModel(form()), settings);
    ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
    EXPECT_EQ(run.event_times.size(), 1u) << (at_zero ? "restarted at the zero" : "restarted below the floor");
    EXPECT_DOUBLE_EQ(run.time, 0.6);
  }
}

// AdaptiveTimeStep: an algorithm that stops at the end of its own steps still
// stops at the crossing.
TEST_P(EveryAlgorithm, StopsAtTheCrossingWhenItMayStopEarly) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 0.01;
  settings.properties = Tolerances(1e-10);
  settings.may_stop_early = true;
  settings.max_events = 1;
  settings.on_event = [](runtime::ModelInstance& component, double) { component.y[1] = 0; };
  const EventRunResult run = RunWithEvents(name(), FallingBallModel(form()), settings);
  ASSERT_TRUE(run.status.ok()) << run.status.failure().reason;
  ASSERT_EQ(run.event_times.size(), 1u);
  EXPECT_NEAR(run.event_times[0], std::sqrt(2 / kGravity), name() == "Euler" ? 0.6e-2 : 1e-8);  // Euler: dt/2 and its second-order part
}

INSTANTIATE_TEST_SUITE_P(Algorithms, EveryAlgorithm, ::testing::ValuesIn(kAlgorithms),
                         [](const auto& info) { return std::string(info.param); });

// The fixed-step methods locate on their own solution, re-stepping from the
// step's start: the located time carries the method's order. x' = -x
// crossing 0.5 at ln 2, TimeStep h and h/2.
double DecayCrossingError(const char* algorithm, double time_step) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = time_step;
  settings.max_events = 1;
  const EventRunResult run = RunWithEvents(algorithm, DecayCrossingModel(Form::Ode), settings);
  EXPECT_TRUE(run.status.ok());
  EXPECT_EQ(run.event_times.size(), 1u);
  return run.event_times.empty() ? 1.0 : std::abs(run.event_times[0] - std::log(2.0));
}

TEST(FixedStepEvents, LocatedTimeCarriesTheMethodsOrder) {
  struct Case {
    const char* algorithm;
    double order;
    double time_step;
  };
  for (const Case& c : {Case{"Euler", 1, 1e-3}, Case{"Heun", 2, 1e-3}, Case{"RungeKutta4", 4, 2e-2}}) {
    const double coarse = DecayCrossingError(c.algorithm, c.time_step);
    const double fine = DecayCrossingError(c.algorithm, c.time_step / 2);
    std::printf("[measured] %s decay t* error %.2e at TimeStep %g, %.2e at %g\n", c.algorithm, coarse, c.time_step,
                fine, c.time_step / 2);
    EXPECT_NEAR(std::log2(coarse / fine), c.order, 0.3) << c.algorithm;
  }
}

// After a crossing inside a step the fixed-step grid is kept: the next Advance
// to the sync end takes one shorter step and lands on it, and the steps after
// it are TimeStep again.
TEST(FixedStepEvents, KeepsTheTimeStepGrid) {
  const CompiledModel model = FallingBallModel(Form::Ode);
  runtime::ModelInstance component(model);
  component.Initialize(std::vector<unsigned char>(10, 0).data());
  std::unique_ptr<runtime::IntegrationBase> rk4 = runtime::AlgorithmRegistry::Instance().Create("RungeKutta4");
  constexpr double kStep = 0.01;
  ASSERT_TRUE(rk4->Initialize(component, 0, {}, {kStep, kStep}).ok());
  double t = 0;
  int step = 0;
  AdvanceReport report;
  while (!report.crossing_found) {
    ++step;
    ASSERT_TRUE(rk4->Advance(step * kStep, false, report).ok());
    t = report.time_reached;
  }
  EXPECT_NEAR(t, std::sqrt(2 / kGravity), 1e-10);
  EXPECT_LT(t, step * kStep);
  component.u[0] = 1;
  ASSERT_TRUE(rk4->Restart(t).ok());
  ASSERT_TRUE(rk4->Advance(step * kStep, false, report).ok());
  EXPECT_FALSE(report.crossing_found);
  EXPECT_EQ(report.time_reached, step * kStep);
  EXPECT_EQ(report.internal_steps, 1u);
  const double h_before = component.y[0];
  ASSERT_TRUE(rk4->Advance((step + 1) * kStep, false, report).ok());
  EXPECT_EQ(report.internal_steps, 1u);
  EXPECT_EQ(report.time_reached, (step + 1) * kStep);
  EXPECT_NEAR(component.y[0] - h_before, component.y[1] * kStep + 0.5 * kGravity * kStep * kStep, 1e-12);
}

// x = sin t is above c = cos(0.06) only for 0.12 around pi/2: with steps of
// 0.5 (MaxTimeStep; loose tolerances) the relation changes and changes back
// inside one step. The dense steppers check the interpolant inside each step
// (at every fifth of it) and find both changes.
TEST(DenseEvents, DoubleCrossingInsideOneStep) {
  const double c = std::cos(0.06);
  for (const char* algorithm : {"DormandPrince", "BulirschStoer", "Rosenbrock4"}) {
    EventRunSettings settings;
    settings.stop_time = 3;
    settings.time_step = 3;
    settings.properties = Tolerances(1e-4);
    settings.properties.max_time_step = 0.5;
    settings.max_events = 2;
    CompiledModel model = SineCrossingModel(Form::Ode);
    model.initialize = [](double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
      p[0] = std::cos(0.06);
      y[0] = 0, y[1] = 1;
      yp[0] = 1, yp[1] = 0;
      u[0] = 0;
      return static_cast<int>(runtime::kModelOk);
    };
    const EventRunResult run = RunWithEvents(algorithm, model, settings);
    ASSERT_TRUE(run.status.ok()) << algorithm << ": " << run.status.failure().reason;
    ASSERT_EQ(run.event_times.size(), 2u) << algorithm;
    EXPECT_NEAR(run.event_times[0], std::asin(c), 1e-3) << algorithm;
    EXPECT_NEAR(run.event_times[1], M_PI - std::asin(c), 1e-3) << algorithm;
  }
}

// A model without state crossings costs nothing: RungeKutta4 evaluates it
// four times per step, as before events existed.
TEST(NoCrossings, NoWatchEvaluations) {
  EventRunSettings settings;
  settings.stop_time = 1;
  settings.time_step = 0.01;
  const EventRunResult run = RunWithEvents("RungeKutta4", DecayModel(), settings);
  ASSERT_TRUE(run.status.ok());
  EXPECT_EQ(run.evaluations, 4u * 100u);
}

}  // namespace
}  // namespace cdpm::test
