// The SimulatorManager's events (runtime/manager/event_handler.h) on
// hand-written models, against closed forms. Two test-only algorithms: RK4 on
// the TimeStep grid that implements the crossing contract of
// IntegrationBase::Advance by bisecting its own step length, and the same RK4
// without watching, for the check after every advance (late detection).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runtime/manager/event_handler.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"
#include "tests/unit/manager/event_models.h"
#include "tests/unit/manager/hand_models.h"

namespace cdpm::runtime::testing {
namespace {

template <bool kWatch>
class TestRk4 final : public IntegrationBase {
 public:
  static const AlgorithmInfo& StaticInfo() {
    static const AlgorithmInfo info = [] {
      AlgorithmInfo i;
      i.name = kWatch ? "WatchingRk4" : "BlindRk4";
      i.library = "test";
      return i;
    }();
    return info;
  }
  const AlgorithmInfo& Info() const override { return StaticInfo(); }
  Status Initialize(ModelInstance& component, double t0, const Properties&, const StepLimits& limits) override {
    component_ = &component;
    t_ = t0;
    h_ = limits.time_step;
    return Status::Ok();
  }
  Status Advance(double t_end, bool, AdvanceReport& report) override {
    std::vector<double> start;
    while (t_ < t_end) {
      const bool last = t_ + h_ >= t_end;
      const double step = last ? t_end - t_ : h_;
      start = component_->y;
      Take(start, step, component_->y);
      ++report.internal_steps;
      if (kWatch && !Crossed(t_ + step, component_->y).empty()) {
        double lo = 0;
        double hi = step;
        std::vector<double> trial;
        while (hi - lo > 1e-15 * std::max(1.0, std::abs(t_))) {
          const double mid = 0.5 * (lo + hi);
          Take(start, mid, trial);
          (Crossed(t_ + mid, trial).empty() ? lo : hi) = mid;
        }
        Take(start, hi, component_->y);
        t_ += hi;
        report.time_reached = t_;
        report.crossing_found = true;
        report.crossed = Crossed(t_, component_->y);
        return Status::Ok();
      }
      t_ = last ? t_end : t_ + step;
    }
    report.time_reached = t_;
    return Status::Ok();
  }
  Status Restart(double t) override {
    t_ = t;
    return Status::Ok();
  }

 private:
  void Derivative(double t, const std::vector<double>& y, std::vector<double>& ydot) {
    ydot.resize(y.size());
    component_->Rhs(t, y.data(), ydot.data());
  }
  void Take(const std::vector<double>& y0, double h, std::vector<double>& y) {
    std::vector<double> k1, k2, k3, k4, stage(y0.size());
    const auto at = [&](const std::vector<double>& k, double factor) {
      for (std::size_t i = 0; i < y0.size(); ++i) stage[i] = y0[i] + factor * h * k[i];
      return stage;
    };
    Derivative(t_, y0, k1);
    Derivative(t_ + h / 2, at(k1, 0.5), k2);
    Derivative(t_ + h / 2, at(k2, 0.5), k3);
    Derivative(t_ + h, at(k3, 1.0), k4);
    y.resize(y0.size());
    for (std::size_t i = 0; i < y0.size(); ++i) y[i] = y0[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  std::vector<std::uint32_t> Crossed(double t, const std::vector<double>& y) {
    std::vector<double> ydot;
    Derivative(t, y, ydot);
    std::vector<std::uint32_t> crossed;
    const CompiledModel& model = component_->model();
    for (std::uint32_t i = 0; i < model.crossings.size(); ++i) {
      const ZeroCrossing& c = model.crossings[i];
      if (c.time_event()) continue;
      const double g = component_->out[c.function_output];
      if ((c.strict ? g > 0 : g >= 0) != (component_->u[c.memory_input] != 0)) crossed.push_back(i);
    }
    return crossed;
  }

  ModelInstance* component_ = nullptr;
  double t_ = 0;
  double h_ = 0;
};

const AlgorithmRegistrar<TestRk4<true>> kRegisterWatching{TestRk4<true>::StaticInfo()};
const AlgorithmRegistrar<TestRk4<false>> kRegisterBlind{TestRk4<false>::StaticInfo()};

constexpr double kG = 9.81;
constexpr double kE = 0.8;

struct EventRun {
  RunOutcome outcome;
  RunStatistics statistics;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> names;
};

EventRun RunEvents(ManagerSettings settings, std::vector<ComponentSetup> components, std::vector<Route> routes = {}) {
  SimulatorManager manager;
  EXPECT_FALSE(manager.Setup(settings, std::move(components), std::move(routes)));
  RowRecorder recorder;
  manager.AddObserver(recorder);
  EventRun run;
  run.outcome = manager.Run();
  run.statistics = manager.statistics();
  run.rows = recorder.rows;
  run.names = manager.layout().names;
  return run;
}

ManagerSettings WithEventRows(ManagerSettings settings) {
  settings.event_rows = true;
  return settings;
}

// The times at which column `column` changes between two rows of the same time (event rows).
std::vector<double> EventTimes(const std::vector<std::vector<double>>& rows, std::size_t column) {
  std::vector<double> times;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][0] == rows[i - 1][0] && rows[i][column] != rows[i - 1][column]) times.push_back(rows[i][0]);
  }
  return times;
}

// t1 = sqrt(2 h0 / g), then t_{k+1} = t_k + 2 e^k v1 / g with v1 = g t1.
std::vector<double> BounceTimes(int count) {
  std::vector<double> times{std::sqrt(2.0 / kG)};
  const double v1 = kG * times[0];
  for (int k = 1; k < count; ++k) times.push_back(times.back() + 2 * std::pow(kE, k) * v1 / kG);
  return times;
}

TEST(EventHandling, BouncingBallBounceTimesAndHeightMatchTheClosedForm) {
  const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 100, 3)), {Component("", BouncingBall(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
  ASSERT_EQ(run.names, (std::vector<std::string>{"h", "v", "bounces"}));
  const std::vector<double> bounces = EventTimes(run.rows, 3);
  const std::vector<double> expected = BounceTimes(6);
  ASSERT_GE(bounces.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(bounces[k], expected[k], 1e-9) << "bounce " << k + 1;
  // At t = 3, after bounce k (t_k <= 3), the ball rises from 0 at e^k v1.
  std::size_t k = 0;
  while (k + 1 < expected.size() && expected[k + 1] <= 3) ++k;
  const double v1 = kG * expected[0];
  const double dt = 3 - expected[k];
  const double height = std::pow(kE, k + 1) * v1 * dt - kG / 2 * dt * dt;
  ASSERT_EQ(run.rows.back()[0], 3);
  EXPECT_NEAR(run.rows.back()[1], height, 1e-9);
  EXPECT_EQ(run.rows.back()[3], static_cast<double>(k + 1));
  // Each bounce is two state events: h < 0 becomes true (the when fires), then false as the ball rises.
  ASSERT_EQ(run.statistics.components.size(), 1u);
  EXPECT_EQ(run.statistics.components[0].state_events, 2 * (k + 1));
  EXPECT_EQ(run.statistics.components[0].time_events, 0u);
  const std::string events = "state events " + std::to_string(2 * (k + 1)) + ", time events 0, event iterations";
  EXPECT_NE(FormatStatistics(run.statistics).find(events), std::string::npos) << FormatStatistics(run.statistics);
}

TEST(EventHandling, EventRowsAreJustBeforeAndJustAfterTheEvent) {
  const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 100, 1)), {Component("", BouncingBall(), "WatchingRk4")});
  const double t1 = BounceTimes(1)[0];
  auto row = std::find_if(run.rows.begin(), run.rows.end(), [&](const auto& r) { return r[3] == 1; });
  ASSERT_NE(row, run.rows.begin());
  const std::vector<double>& before = *(row - 1);
  EXPECT_NEAR(before[0], t1, 1e-9);
  EXPECT_EQ((*row)[0], before[0]);
  EXPECT_NEAR(before[2], -kG * t1, 1e-9);     // falling
  EXPECT_NEAR((*row)[2], kE * kG * t1, 1e-9);  // reinit(v, -e*v)
  EXPECT_EQ(before[3], 0);
  // Between events the rows are the grid of 1/fs.
  EXPECT_EQ(run.rows[1][0], 0.01);
}

TEST(EventHandling, WithoutEventRowsTheRowsStayOnTheOutputGrid) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 1), {Component("", BouncingBall(), "WatchingRk4")});
  ASSERT_EQ(run.rows.size(), 101u);
  for (std::size_t i = 0; i < run.rows.size(); ++i) EXPECT_NEAR(run.rows[i][0], 0.01 * static_cast<double>(i), 1e-12);
}

TEST(EventHandling, ZenoBallEndsWithAClearMessage) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 10), {Component("", BouncingBall(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  // The bounces accumulate at t1 + 2 e v1 / (g (1 - e)).
  const double t1 = BounceTimes(1)[0];
  const double zeno = t1 + 2 * kE * kG * t1 / (kG * (1 - kE));
  const IntegrationFailure& failure = run.outcome.failure;
  EXPECT_EQ(failure.algorithm, "model 'Ball'");
  EXPECT_LT(failure.time, zeno);
  EXPECT_GT(failure.time, zeno - 0.01);
  EXPECT_NE(failure.reason.find("Zeno"), std::string::npos) << failure.reason;
  EXPECT_NE(failure.reason.find("`when h < 0` at events.cdpm:9:5"), std::string::npos) << failure.reason;
  const std::string near = "accumulate near t = ";
  const std::size_t at = failure.reason.find(near);
  ASSERT_NE(at, std::string::npos) << failure.reason;
  EXPECT_NEAR(std::stod(failure.reason.substr(at + near.size())), zeno, 1e-6) << failure.reason;
  EXPECT_NE(failure.remedy.find("terminate"), std::string::npos);
}

// x' = -x + u from x = 0, u = 1: x reaches 0.5 at ln 2; then from 0.5 to -0.5
// and back takes ln 3 each way.
TEST(EventHandling, RelaySwitchesEveryLn3) {
  const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 100, 6)), {Component("", Relay(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
  ASSERT_EQ(run.names, (std::vector<std::string>{"x", "drive"}));
  const std::vector<double> switches = EventTimes(run.rows, 2);
  ASSERT_EQ(switches.size(), 5u);  // ln 2 + k ln 3 < 6 for k = 0..4
  for (std::size_t k = 0; k < switches.size(); ++k) {
    EXPECT_NEAR(switches[k], std::log(2.0) + static_cast<double>(k) * std::log(3.0), 1e-9) << "switch " << k;
  }
  // Two state events a switch: its threshold is crossed (the when fires), and crossed back right after.
  EXPECT_EQ(run.statistics.components[0].state_events, 2 * switches.size());
}

TEST(EventHandling, AnAlgorithmThatDoesNotWatchSwitchesAtTheEndOfItsStep) {
  const EventRun run = RunEvents(Timing(1e-3, 1000, 1), {Component("", Relay(), "BlindRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
  auto first = std::find_if(run.rows.begin(), run.rows.end(), [](const auto& r) { return r[2] == -1; });
  ASSERT_NE(first, run.rows.end());
  // Late by at most one step: the first grid time after ln 2 = 0.6931...
  EXPECT_NEAR((*first)[0], 0.694, 1e-12);
  EXPECT_EQ(run.statistics.components[0].state_events, 2u);  // the switch, then x back below 0.5 one step later
}

TEST(EventHandling, TimeEventsAreScheduledExactly) {
  for (const double threshold : {0.25, 0.2505}) {
    ComponentSetup setup = Component("", RateStep(), "WatchingRk4");
    setup.overrides.push_back({ValueOverride::Slot::Parameter, 0, threshold});
    const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 100, 1)), {setup});
    ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
    EXPECT_NEAR(run.rows.back()[1], threshold + 3 * (1 - threshold), 1e-12) << threshold;
    EXPECT_EQ(EventTimes(run.rows, 2), std::vector<double>{threshold});
    EXPECT_EQ(run.statistics.components[0].time_events, 1u);
    EXPECT_EQ(run.statistics.components[0].state_events, 0u);
  }
}

TEST(EventHandling, TimeEventWithoutEventRowsShowsTheValueAfterItOnTheGrid) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 1, 0.05), {Component("", RateStep(), "BlindRk4")});
  auto at = std::find_if(run.rows.begin(), run.rows.end(), [](const auto& r) { return std::abs(r[0] - 0.25) < 1e-12; });
  ASSERT_NE(at, run.rows.end());
  EXPECT_EQ((*at)[2], 3);
  EXPECT_NEAR((*at)[1], 0.25, 1e-12);
}

TEST(EventHandling, TerminateEndsTheRunAtTheEventWithALastRow) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 2), {Component("", Terminating(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed);
  ASSERT_TRUE(run.outcome.terminated.has_value());
  EXPECT_NEAR(run.outcome.terminated->time, 0.5, 1e-12);
  EXPECT_EQ(run.outcome.terminated->reason, "x passed 0.5");
  EXPECT_EQ(run.rows.back()[0], run.outcome.terminated->time);
  EXPECT_NEAR(run.rows.back()[1], 0.5, 1e-12);
  EXPECT_EQ(run.outcome.time_reached, run.outcome.terminated->time);
  ASSERT_TRUE(run.statistics.terminated.has_value());
  EXPECT_NE(FormatStatistics(run.statistics).find("terminated at t = 0.5 by when at events.cdpm:40:5: x passed 0.5"),
            std::string::npos);
  EXPECT_EQ(CsvWriter::EndNote(run.outcome), "# run terminated at t = 0.5 by when at events.cdpm:40:5: x passed 0.5\n");
}

TEST(EventHandling, TerminateInAnApplicationStopsEveryComponentAtTheEvent) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 2),
                           {Component("ramp", Ramp(), "RungeKutta4"), Component("stop", Terminating(), "WatchingRk4")});
  ASSERT_TRUE(run.outcome.terminated.has_value());
  EXPECT_EQ(run.rows.back()[0], run.outcome.terminated->time);
  EXPECT_NEAR(run.rows.back()[1], run.outcome.terminated->time, 1e-12);  // ramp.x = t
}

TEST(EventHandling, AConditionTrueAtTheStartDoesNotFire) {
  ComponentSetup setup = Component("", Terminating(), "WatchingRk4");
  setup.overrides.push_back({ValueOverride::Slot::Unknown, 0, 1.0});  // x(0) = 1: x > 0.5 holds from the start
  const EventRun run = RunEvents(Timing(1e-3, 100, 1), {setup});
  EXPECT_EQ(run.outcome.end, RunEnd::Completed);
  EXPECT_FALSE(run.outcome.terminated.has_value());
  EXPECT_EQ(run.rows.back()[0], 1);
  EXPECT_EQ(run.statistics.components[0].state_events, 0u);
}

TEST(EventHandling, ChatteringStopsWithBothWhensNamed) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 1), {Component("", Chattering(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_NEAR(run.outcome.failure.time, 0.5, 1e-12);
  const std::string& reason = run.outcome.failure.reason;
  EXPECT_NE(reason.find("chattering"), std::string::npos) << reason;
  EXPECT_NE(reason.find("events.cdpm:5"), std::string::npos) << reason;
  EXPECT_NE(run.outcome.failure.remedy.find("hysteresis"), std::string::npos);
}

TEST(EventHandling, TwoBlocksSettingOneDiscreteTogetherFail) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 1), {Component("", TwoAssignments(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(run.outcome.failure.reason,
            "'d' is set by `when x > 0.5` at events.cdpm:60:5 and by `when x > 0.5` at events.cdpm:61:5, which fire "
            "together");
}

TEST(EventHandling, ANonFiniteActionValueFailsOnlyWhenTheEventUsesIt) {
  const EventRun run = RunEvents(Timing(1e-3, 100, 1), {Component("", NanAction(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::SolverFailed);
  EXPECT_NEAR(run.outcome.failure.time, 0.5, 1e-12);
  EXPECT_EQ(run.outcome.failure.reason, "the new value of 'd' in `when x > 0.5` at events.cdpm:70:5 is NaN");
}

TEST(EventHandling, TwoComponentsThatSplitStepsAreRefused) {
  SimulatorManager terminating;
  MaybeRefusal refusal = terminating.Setup(
      Timing(1e-3, 100, 1), {Component("a", Terminating(), "WatchingRk4"), Component("b", Terminating(), "WatchingRk4")},
      {});
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind, RefusalKind::TwoComponentsSplitSteps);
  EXPECT_EQ(refusal->subject, "a");
  EXPECT_EQ(refusal->object, "b");

  SimulatorManager rows;
  refusal = rows.Setup(WithEventRows(Timing(1e-3, 100, 1)),
                       {Component("a", Relay(), "WatchingRk4"), Component("b", Relay(), "WatchingRk4")}, {});
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->folder, "--event-rows and it has state events");

  SimulatorManager without_rows;
  EXPECT_FALSE(without_rows.Setup(Timing(1e-3, 100, 1),
                                  {Component("a", Relay(), "WatchingRk4"), Component("b", Relay(), "WatchingRk4")}, {}));
}

// With event rows, components whose events are time events only need no
// splitter: every component's step ends at each of their times, where a row
// pair shows everyone. Two rate steps, at T = 0.25 (a sync instant) and at
// T = 0.6234 (inside a step), beside the relay, whose state events split.
TEST(EventHandling, TimeEventsOfSeveralComponentsGetEventRows) {
  ComponentSetup late = Component("late", RateStep(), "RungeKutta4");
  late.overrides.push_back({ValueOverride::Slot::Parameter, 0, 0.6234});
  const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 100, 1)),
                                 {Component("early", RateStep(), "RungeKutta4"), late,
                                  Component("relay", Relay(), "WatchingRk4")});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed);
  // Columns: time, early.x, early.rate, late.x, late.rate, relay.x, relay.drive.
  const auto x_of = [](double t, double T) { return t < T ? t : T + 3 * (t - T); };
  for (double T : {0.25, 0.6234}) {
    std::vector<std::vector<double>> at;
    for (const auto& row : run.rows) {
      if (std::abs(row[0] - T) < 1e-12) at.push_back(row);
    }
    ASSERT_EQ(at.size(), 2u) << "a row before and a row after the time event at " << T;
    EXPECT_EQ(at[0][0], T);
    const std::size_t rate = T == 0.25 ? 2 : 4;
    EXPECT_EQ(at[0][rate], 1) << "before";
    EXPECT_EQ(at[1][rate], 3) << "after";
    EXPECT_NEAR(at[0][1], x_of(T, 0.25), 1e-12);
    EXPECT_NEAR(at[0][3], x_of(T, 0.6234), 1e-12);
    EXPECT_NEAR(at[0][5], 1 - std::exp(-T), 1e-9) << "the relay's x = 1 - exp(-t) before its first switch at ln 2";
  }
}

// The relay's discrete drive, routed to an integrator y' = u: the routed value
// changes only at sync instants, so y is linear inside each step, and an event
// row inside a step must show y at the event's time.
TEST(EventHandling, AnEventRowShowsEveryComponentAtTheEventTime) {
  Route route{.from_component = 0, .source = ResultColumn::Source::Input, .from_index = 2, .to_component = 1, .input = 0};
  const EventRun run = RunEvents(WithEventRows(Timing(1e-3, 1000, 2)),
                           {Component("relay", Relay(), "WatchingRk4"), Component("sum", Integrator(), "RungeKutta4")},
                           {route});
  ASSERT_EQ(run.outcome.end, RunEnd::Completed) << run.outcome.failure.reason;
  ASSERT_EQ(run.names, (std::vector<std::string>{"relay.x", "relay.drive", "sum.y", "sum.twice_y"}));
  const std::vector<double> switches = EventTimes(run.rows, 2);
  ASSERT_EQ(switches.size(), 2u);
  for (std::size_t i = 1; i + 1 < run.rows.size(); ++i) {
    const double t = run.rows[i][0];
    if (t != switches[0]) continue;
    const std::vector<double>& before = run.rows[i - 1];  // the grid row before the event rows
    const std::vector<double>& after = run.rows[i + 2];   // the grid row after them
    ASSERT_LT(before[0], t);
    ASSERT_GT(after[0], t);
    const double slope = (after[3] - before[3]) / (after[0] - before[0]);
    EXPECT_NEAR(run.rows[i][3], before[3] + slope * (t - before[0]), 1e-12);
    EXPECT_EQ(run.rows[i + 1][3], run.rows[i][3]);
    break;
  }
  // The routed drive reaches the integrator: y rises to ln 2 + (a step), then falls.
  EXPECT_LT(run.rows.back()[3], run.rows[run.rows.size() / 2][3]);
}

}  // namespace
}  // namespace cdpm::runtime::testing
