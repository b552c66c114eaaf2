#include "runtime/manager/simulator_manager.h"

#include <gtest/gtest.h>

#include <chrono>
#include <new>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "compiler/link/refusal_diagnostic.h"
#include "tests/unit/manager/hand_models.h"

namespace cdpm::runtime::testing {
namespace {

using Source = ResultColumn::Source;

// Error-controlled stand-ins: explicit Euler in internal steps of at most
// kStepMicroseconds. Asked to stop early, one stops after one such step. Each
// logs its calls.
struct AdvanceCall {
  const char* algorithm;
  double t_end;
  bool may_stop_early;
};
std::vector<AdvanceCall> g_advance_log;
StepLimits g_limits_seen;

template <int kStepMicroseconds>
class LoggingStretcher final : public IntegrationBase {
 public:
  static const AlgorithmInfo& StaticInfo() {
    static const AlgorithmInfo info = [] {
      AlgorithmInfo i;
      i.name = "Stretcher" + std::to_string(kStepMicroseconds);
      i.library = "test";
      i.error_estimation = true;
      return i;
    }();
    return info;
  }
  const AlgorithmInfo& Info() const override { return StaticInfo(); }
  Status Initialize(ModelInstance& component, double t0, const Properties&, const StepLimits& limits) override {
    component_ = &component;
    t_ = t0;
    g_limits_seen = limits;
    return Status::Ok();
  }
  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override {
    g_advance_log.push_back({StaticInfo().name.c_str(), t_end, may_stop_early});
    report.internal_steps = 0;
    std::vector<double> ydot(component_->size());
    while (t_ < t_end) {
      const double h = std::min(kStep, t_end - t_);
      component_->Rhs(t_, component_->y.data(), ydot.data());
      for (std::size_t i = 0; i < ydot.size(); ++i) component_->y[i] += h * ydot[i];
      t_ = h == t_end - t_ ? t_end : t_ + h;
      ++report.internal_steps;
      if (may_stop_early) break;
    }
    report.time_reached = t_;
    return Status::Ok();
  }
  double NextStepSize() const override { return kStep; }
  Status Restart(double t) override {
    t_ = t;
    return Status::Ok();
  }

 private:
  static constexpr double kStep = kStepMicroseconds * 1e-6;
  ModelInstance* component_ = nullptr;
  double t_ = 0;
};

// Euler steps until t = kFailAt, where an allocation inside the step fails
// (a stepper growing its matrices); with kFailAt 0 the setup's allocation fails.
template <int kFailAtMilliseconds>
class AllocationFailure final : public IntegrationBase {
 public:
  static const AlgorithmInfo& StaticInfo() {
    static const AlgorithmInfo info = [] {
      AlgorithmInfo i;
      i.name = "AllocationFailure" + std::to_string(kFailAtMilliseconds);
      i.library = "test";
      return i;
    }();
    return info;
  }
  const AlgorithmInfo& Info() const override { return StaticInfo(); }
  Status Initialize(ModelInstance& component, double t0, const Properties&, const StepLimits&) override {
    if (kFailAtMilliseconds == 0) throw std::bad_alloc();
    component_ = &component;
    t_ = t0;
    return Status::Ok();
  }
  Status Advance(double t_end, bool, AdvanceReport& report) override {
    if (t_end > kFailAtMilliseconds * 1e-3 + 1e-12) throw std::bad_alloc();
    std::vector<double> ydot(component_->size());
    component_->Rhs(t_, component_->y.data(), ydot.data());
    for (std::size_t i = 0; i < ydot.size(); ++i) component_->y[i] += (t_end - t_) * ydot[i];
    t_ = t_end;
    report.time_reached = t_;
    report.internal_steps = 1;
    return Status::Ok();
  }
  Status Restart(double t) override {
    t_ = t;
    return Status::Ok();
  }

 private:
  ModelInstance* component_ = nullptr;
  double t_ = 0;
};

const AlgorithmRegistrar<AllocationFailure<0>> kRegisterFailingSetup{AllocationFailure<0>::StaticInfo()};
const AlgorithmRegistrar<AllocationFailure<25>> kRegisterFailingStep{AllocationFailure<25>::StaticInfo()};

const AlgorithmRegistrar<LoggingStretcher<4000>> kRegisterStretcher4000{LoggingStretcher<4000>::StaticInfo()};
const AlgorithmRegistrar<LoggingStretcher<3000>> kRegisterStretcher3000{LoggingStretcher<3000>::StaticInfo()};

struct RunResult {
  RowRecorder rows;
  RunOutcome outcome;
  RunStatistics statistics;
};

RunResult Simulate(const ManagerSettings& settings, std::vector<ComponentSetup> components, std::vector<Route> routes = {}) {
  RunResult run;
  SimulatorManager manager;
  const MaybeRefusal refusal = manager.Setup(settings, std::move(components), std::move(routes));
  EXPECT_FALSE(refusal) << link::WordRefusal(*refusal).message;
  if (refusal) return run;
  manager.AddObserver(run.rows);
  run.outcome = manager.Run();
  run.statistics = manager.statistics();
  return run;
}

std::string SetupError(const ManagerSettings& settings, std::vector<ComponentSetup> components,
                       std::vector<Route> routes = {}) {
  SimulatorManager manager;
  const MaybeRefusal refusal = manager.Setup(settings, std::move(components), std::move(routes));
  return refusal ? link::WordRefusal(*refusal).message : "";
}

std::vector<double> Column(const RunResult& run, std::size_t column) {
  std::vector<double> values;
  for (const std::vector<double>& row : run.rows.rows) values.push_back(row[column]);
  return values;
}

TEST(SimulatorManager, RowsAtZeroEveryOutputStepAndStopTime) {
  const RunResult run = Simulate(Timing(0.001, 100, 0.0255), {Component("", Ramp(), "Euler")});
  EXPECT_EQ(run.outcome.end, RunEnd::Completed);
  const std::vector<double> times = Column(run, 0);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0], 0.0);
  EXPECT_DOUBLE_EQ(times[1], 0.01);
  EXPECT_DOUBLE_EQ(times[2], 0.02);
  EXPECT_EQ(times[3], 0.0255);
  // x.ddt = 1 is integrated exactly by Euler: x equals t in every row.
  for (const std::vector<double>& row : run.rows.rows) EXPECT_NEAR(row[1], row[0], 1e-15);
  EXPECT_EQ(run.statistics.sync_steps, 26u);
  EXPECT_EQ(run.rows.ends, std::vector<RunEnd>{RunEnd::Completed});
}

TEST(SimulatorManager, OutputStepPicksEveryThirdTimeStep) {
  const RunResult run = Simulate(Timing(0.001, 100, 0.01, 0.003), {Component("", Ramp(), "Euler")});
  const std::vector<double> times = Column(run, 0);
  ASSERT_EQ(times.size(), 5u);  // 0, 0.003, 0.006, 0.009 and StopTime 0.01
  EXPECT_DOUBLE_EQ(times[3], 0.009);
  EXPECT_EQ(times[4], 0.01);
}

TEST(SimulatorManager, LastSyncStepIsShortened) {
  g_advance_log.clear();
  Simulate(Timing(0.001, 100, 0.0255), {Component("", Ramp(), "Stretcher4000")});
  ASSERT_EQ(g_advance_log.size(), 26u);
  EXPECT_DOUBLE_EQ(g_advance_log[24].t_end, 0.025);
  EXPECT_EQ(g_advance_log[25].t_end, 0.0255);
  EXPECT_FALSE(g_advance_log[25].may_stop_early);
  EXPECT_DOUBLE_EQ(g_limits_seen.time_step, 0.001);
  EXPECT_DOUBLE_EQ(g_limits_seen.manager_max_step, 0.001);
}

// Ramp's x (= t) drives y.ddt = u. With inputs held over each step at the
// value routed at its start, y(n·h) = h² n(n-1)/2; reading the newer value
// (Gauss-Seidel) would give h² n(n+1)/2, and an unheld input t²/2.
TEST(SimulatorManager, RoutedSignalsAreExchangedAtStepStartAndHeld) {
  const double h = 0.01;
  const double n = 100;
  const double held = h * h * n * (n - 1) / 2;
  const Route ramp_to_integrator{0, Source::Unknown, 0, 1, 0};
  const RunResult run = Simulate(Timing(h, 10, 1), {Component("ramp", Ramp(), "RungeKutta4"),
                                              Component("sum", Integrator(), "RungeKutta4")},
                           {ramp_to_integrator});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed);
  const std::vector<double>& last = run.rows.rows.back();
  EXPECT_EQ(last[0], 1.0);
  EXPECT_NEAR(last[2], held, 1e-12);
  EXPECT_NEAR(last[3], 2 * held, 1e-12);  // the output twice_y is evaluated at the row's time

  const Route reversed{1, Source::Unknown, 0, 0, 0};
  const RunResult reversed_run = Simulate(Timing(h, 10, 1), {Component("sum", Integrator(), "RungeKutta4"),
                                                       Component("ramp", Ramp(), "RungeKutta4")},
                                    {reversed});
  EXPECT_NEAR(reversed_run.rows.rows.back()[1], held, 1e-12) << "the result must not depend on declaration order";
}

TEST(SimulatorManager, RoutedOutputsAreFreshEveryStep) {
  // ramp -> a.u; a.twice_y -> b.u: b sees 2·a.y from the step's start.
  const double h = 0.01;
  const RunResult run = Simulate(Timing(h, 10, 0.03),
                           {Component("ramp", Ramp(), "Euler"), Component("a", Integrator(), "Euler"),
                            Component("b", Integrator(), "Euler")},
                           {{0, Source::Unknown, 0, 1, 0}, {1, Source::Output, 0, 2, 0}});
  // By hand: step 1 holds a.u = 0, b.u = 0; step 2 holds a.u = h, b.u = 2·a.y(h) = 0;
  // step 3 holds a.u = 2h, b.u = 2·a.y(2h) = 2h². So a.y(3h) = 3h², b.y(3h) = 2h³.
  const std::vector<double>& last = run.rows.rows.back();
  EXPECT_NEAR(last[2], 3 * h * h, 1e-15);
  EXPECT_NEAR(last[4], 2 * h * h * h, 1e-16);
}

TEST(SimulatorManager, CountsInternalStepsPerCycle) {
  const RunResult run = Simulate(Timing(0.001, 100, 0.1), {Component("", Ramp(), "RungeKutta4")});
  EXPECT_EQ(run.statistics.cycles, 10u);
  ASSERT_EQ(run.rows.cycle_steps.size(), 10u);
  for (const std::vector<std::size_t>& cycle : run.rows.cycle_steps) EXPECT_EQ(cycle, std::vector<std::size_t>{10});
  ASSERT_EQ(run.statistics.components.size(), 1u);
  const ComponentStatistics& component = run.statistics.components[0];
  EXPECT_EQ(component.algorithm, "RungeKutta4");
  EXPECT_EQ(component.steps, 100u);
  EXPECT_GE(component.rhs_evaluations, 400u);  // four stages a step
  EXPECT_EQ(component.last_cycle_steps, 10u);
  EXPECT_EQ(component.min_cycle_steps, 10u);
  EXPECT_EQ(component.max_cycle_steps, 10u);
  EXPECT_EQ(run.statistics.simulated_seconds, 0.1);
}

TEST(SimulatorManager, AdaptiveTimeStepStretchesSyncStepsUpToTheCycle) {
  g_advance_log.clear();
  ManagerSettings settings = Timing(0.001, 100, 0.05);
  settings.adaptive_time_step = true;
  const RunResult run = Simulate(settings, {Component("", Ramp(), "Stretcher4000")});
  // Steps of 0.004 toward each cycle end: 0.004, 0.008, 0.01 in every cycle.
  EXPECT_EQ(run.statistics.sync_steps, 15u);
  EXPECT_DOUBLE_EQ(g_limits_seen.manager_max_step, 0.01);
  ASSERT_GE(g_advance_log.size(), 3u);
  EXPECT_DOUBLE_EQ(g_advance_log[0].t_end, 0.01);
  EXPECT_TRUE(g_advance_log[0].may_stop_early);
  const std::vector<double> times = Column(run, 0);
  ASSERT_EQ(times.size(), 6u);  // rows stay on the output grid
  EXPECT_DOUBLE_EQ(times[3], 0.03);
  for (const std::vector<double>& row : run.rows.rows) EXPECT_NEAR(row[1], row[0], 1e-15);
}

// Steps of 0.003 lead, in either order: 0.003, 0.006, 0.009 and 0.01 in every
// cycle, and the component with 0.004 steps follows to those ends.
TEST(SimulatorManager, AdaptiveTimeStepFollowsTheComponentWithTheShortestStep) {
  ManagerSettings settings = Timing(0.001, 100, 0.05);
  settings.adaptive_time_step = true;
  for (const bool fine_first : {false, true}) {
    g_advance_log.clear();
    std::vector<ComponentSetup> components{Component("coarse", Ramp(), "Stretcher4000"),
                                           Component("fine", Ramp(), "Stretcher3000")};
    if (fine_first) std::swap(components[0], components[1]);
    const RunResult run = Simulate(settings, std::move(components));
    EXPECT_EQ(run.statistics.sync_steps, 20u) << "fine first: " << fine_first;
    ASSERT_GE(g_advance_log.size(), 4u);
    EXPECT_STREQ(g_advance_log[0].algorithm, "Stretcher3000");
    EXPECT_TRUE(g_advance_log[0].may_stop_early);
    EXPECT_STREQ(g_advance_log[1].algorithm, "Stretcher4000");
    EXPECT_DOUBLE_EQ(g_advance_log[1].t_end, 0.003);
    EXPECT_FALSE(g_advance_log[1].may_stop_early);
    EXPECT_DOUBLE_EQ(g_advance_log[3].t_end, 0.006);
    ASSERT_EQ(Column(run, 0).size(), 6u);  // rows stay on the output grid
  }
}

// A component without unknowns has no error to control, so it never leads,
// however short its algorithm's steps: the Ramp's 0.004 steps do (15 sync steps).
TEST(SimulatorManager, AdaptiveTimeStepIsNotLedByAComponentWithoutUnknowns) {
  ManagerSettings settings = Timing(0.001, 100, 0.05);
  settings.adaptive_time_step = true;
  g_advance_log.clear();
  const RunResult run = Simulate(settings, {Component("source", Stateless(), "Stretcher3000"),
                                            Component("ramp", Ramp(), "Stretcher4000")});
  EXPECT_EQ(run.statistics.sync_steps, 15u);
  ASSERT_FALSE(g_advance_log.empty());
  EXPECT_STREQ(g_advance_log[0].algorithm, "Stretcher4000");
}

TEST(SimulatorManager, AdaptiveTimeStepKeepsTimeStepForFixedStepAlgorithms) {
  ManagerSettings settings = Timing(0.001, 100, 0.05);
  settings.adaptive_time_step = true;
  const RunResult run = Simulate(settings, {Component("", Ramp(), "RungeKutta4")});
  EXPECT_EQ(run.statistics.sync_steps, 50u);
}

TEST(SimulatorManager, OverridesParametersAndStartValuesBeforeInitialization) {
  // Decay: x.ddt = -k x, x(0) = x0; defaults k = 1, x0 = 2.
  ComponentSetup faster = Component("", Decay(), "RungeKutta4");
  faster.overrides = {{ValueOverride::Slot::Parameter, 0, 2.0}, {ValueOverride::Slot::Parameter, 1, 3.0}};
  const RunResult run = Simulate(Timing(0.001, 100, 1), {faster});
  EXPECT_EQ(run.rows.rows.front()[1], 3.0);  // the start value follows the overridden x0
  EXPECT_NEAR(run.rows.rows.back()[1], 3 * std::exp(-2.0), 1e-10);

  ComponentSetup started = Component("", Decay(), "RungeKutta4");
  started.overrides = {{ValueOverride::Slot::Unknown, 0, 5.0}};
  const RunResult started_run = Simulate(Timing(0.001, 100, 1), {started});
  EXPECT_NEAR(started_run.rows.rows.back()[1], 5 * std::exp(-1.0), 1e-10);
}

TEST(SimulatorManager, FailureStopsTheRunAndKeepsEarlierRows) {
  const RunResult run = Simulate(Timing(0.001, 100, 2), {Component("", BlowUp(), "RungeKutta4")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(run.outcome.failure.algorithm, "RungeKutta4");
  // RK4's solution stays finite a little past the pole at t = 1, then overflows.
  EXPECT_GT(run.outcome.failure.time, 0.99);
  EXPECT_LT(run.outcome.failure.time, 1.1);
  ASSERT_GE(run.rows.rows.size(), 100u);
  EXPECT_LT(run.rows.rows.back()[0], run.outcome.failure.time);
  for (const std::vector<double>& row : run.rows.rows) {
    if (row[0] <= 0.9) {
      EXPECT_NEAR(row[1], 1 / (1 - row[0]), 1e-6 / (1 - row[0]));
    }
  }
  EXPECT_EQ(run.rows.ends, std::vector<RunEnd>{RunEnd::SolverFailed});
}

TEST(SimulatorManager, AllocationFailureInAStepIsOutOfMemoryAndKeepsEarlierRows) {
  const RunResult run = Simulate(Timing(0.001, 100, 0.1), {Component("", Ramp(), "AllocationFailure25")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(run.outcome.failure.kind, FailureKind::OutOfMemory);
  EXPECT_EQ(run.outcome.failure.algorithm, "AllocationFailure25");
  EXPECT_EQ(run.outcome.failure.reason, "out of memory (while stepping)");
  EXPECT_DOUBLE_EQ(run.outcome.failure.time, 0.025);  // the step from 0.025 to 0.026 failed
  ASSERT_EQ(run.rows.rows.size(), 3u);                // t = 0, 0.01 and 0.02
  EXPECT_DOUBLE_EQ(run.rows.rows.back()[1], 0.02);    // Ramp: x = t
  EXPECT_EQ(run.rows.ends, std::vector<RunEnd>{RunEnd::SolverFailed});
}

TEST(SimulatorManager, AllocationFailureInSetupIsOutOfMemory) {
  const RunResult run = Simulate(Timing(0.001, 100, 0.1), {Component("", Ramp(), "AllocationFailure0")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(run.outcome.failure.kind, FailureKind::OutOfMemory);
  EXPECT_EQ(run.outcome.failure.reason, "out of memory (while setting up)");
  EXPECT_EQ(run.outcome.failure.time, 0.0);
}

TEST(SimulatorManager, MinTimeStepAboveTheLargestStepIsRefusedBeforeTheRun) {
  ComponentSetup bdf = Component("", Decay(), "CvodeBDF");
  bdf.properties.min_time_step = 0.01;
  EXPECT_EQ(SetupError(Timing(0.001, 100, 1), {bdf}),
            "MinTimeStep = 0.01 s is larger than the largest step CvodeBDF may take (TimeStep = 0.001 s, as "
            "MaxTimeStep is not set); lower it with --set MinTimeStep=0.001, or set a larger MaxTimeStep");
  bdf.properties.max_time_step = 0.005;
  EXPECT_EQ(SetupError(Timing(0.001, 100, 1), {bdf}),
            "MinTimeStep = 0.01 s is larger than the largest step CvodeBDF may take (MaxTimeStep = 0.005); lower it "
            "with --set MinTimeStep=0.005, or set a larger MaxTimeStep");
  bdf.properties.max_time_step = 0.02;
  EXPECT_EQ(SetupError(Timing(0.001, 100, 1), {bdf}), "");
}

TEST(SimulatorManager, StartNotesSayWhenAdaptiveTimeStepHasNoEffectOrStretchesExchange) {
  ManagerSettings adaptive = Timing(0.001, 100, 0.05);
  adaptive.adaptive_time_step = true;
  {
    SimulatorManager manager;
    ASSERT_FALSE(manager.Setup(adaptive, {Component("", Ramp(), "RungeKutta4")}, {}));
    const std::vector<std::string> notes = manager.StartNotes("leave out --adaptive");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("AdaptiveTimeStep has no effect: the model uses RungeKutta4"), std::string::npos);
  }
  {
    SimulatorManager manager;
    // The ramp's state x feeds the integrator's input.
    ASSERT_FALSE(manager.Setup(adaptive,
                               {Component("ramp", Ramp(), "Stretcher4000"), Component("sum", Integrator(), "Stretcher3000")},
                               {Route{0, Source::Unknown, 0, 1, 0}}));
    const std::vector<std::string> notes = manager.StartNotes("leave out --adaptive");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("instead of every TimeStep = 0.001 s"), std::string::npos);
    EXPECT_NE(notes[0].find("leave out --adaptive to exchange them every TimeStep"), std::string::npos);
  }
  {
    SimulatorManager manager;
    ASSERT_FALSE(manager.Setup(Timing(0.001, 100, 0.05),
                               {Component("ramp", Ramp(), "Stretcher4000"), Component("sum", Integrator(), "Stretcher3000")},
                               {Route{0, Source::Unknown, 0, 1, 0}}));
    EXPECT_TRUE(manager.StartNotes("leave out --adaptive").empty());
  }
}

TEST(SimulatorManager, InterruptStopsAtTheNextSyncStep) {
  static volatile std::sig_atomic_t interrupted = 1;
  ManagerSettings settings = Timing(0.001, 100, 10);
  settings.interrupt_flag = &interrupted;
  const RunResult run = Simulate(settings, {Component("", Ramp(), "Euler")});
  EXPECT_EQ(run.outcome.end, RunEnd::Interrupted);
  EXPECT_EQ(run.rows.rows.size(), 1u);
}

TEST(SimulatorManager, RealTimePacesCyclesToTheWallClock) {
  ManagerSettings settings = Timing(0.001, 100, 0.05);
  settings.realtime = true;
  const auto start = std::chrono::steady_clock::now();
  const RunResult run = Simulate(settings, {Component("", Ramp(), "Euler")});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(wall, 0.045);
  EXPECT_TRUE(run.statistics.realtime);
  EXPECT_EQ(run.statistics.cycles, 5u);
}

TEST(SimulatorManager, RealTimeCountsOverrunningCyclesAsNotRealTime) {
  // Each Euler step sleeps 3 ms; a cycle is one 1 ms step.
  ManagerSettings settings = Timing(0.001, 1000, 0.005);
  settings.realtime = true;
  const RunResult run = Simulate(settings, {Component("", SlowRamp(), "Euler")});
  EXPECT_EQ(run.statistics.not_realtime_cycles, 5u);
  EXPECT_GE(run.statistics.max_cycle_seconds, 0.003);  // a cycle computes at least one 3 ms step
}

TEST(SimulatorManager, SetupRejectsInconsistentApplications) {
  EXPECT_NE(SetupError(Timing(0.001, 100, 1), {Component("", Ramp(), "IDA")}).find("is an ODE but 'IDA' is a DAE"),
            std::string::npos);
  const Route first{0, Source::Unknown, 0, 1, 0};
  const Route second{2, Source::Unknown, 0, 1, 0};
  EXPECT_NE(SetupError(Timing(0.001, 100, 1),
                       {Component("a", Ramp(), "Euler"), Component("b", Integrator(), "Euler"),
                        Component("c", Ramp(), "Euler")},
                       {first, second})
                .find("input 'b.u' has two sources"),
            std::string::npos);
  EXPECT_NE(SetupError(Timing(0.001, 100, 1, 0.0015), {Component("", Ramp(), "Euler")}).find("not a multiple"),
            std::string::npos);
}

TEST(SimulatorManager, ComponentColumnsArePrefixed) {
  SimulatorManager manager;
  ASSERT_FALSE(manager.Setup(Timing(0.001, 100, 1), {Component("pend", Integrator(), "Euler")}, {}));
  EXPECT_EQ(manager.layout().names, (std::vector<std::string>{"pend.y", "pend.twice_y"}));
}

}  // namespace
}  // namespace cdpm::runtime::testing
