#include "runtime/system/system_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "runtime/system/transport.h"
#include "tests/unit/manager/hand_models.h"

namespace cdpm::runtime {
namespace {

using testing::Component;
using testing::RowRecorder;
using testing::Timing;
using Source = ResultColumn::Source;

int InitializeNothing(double*, double*, double*, double*, const unsigned char*, double*) { return kModelOk; }

// x.ddt = -a*x + u, a = p[0] = 1, x(0) = 1; columns x and the input u.
int PlantInitialize(double* p, double* y, double*, double*, const unsigned char* preset, double*) {
  if (preset[0] == 0) p[0] = 1;
  if (preset[1] == 0) y[0] = 1;
  return kModelOk;
}
int PlantRhs(double, const double* y, const double* p, const double* u, double* ydot, double*, double*) {
  ydot[0] = -p[0] * y[0] + u[0];
  return kModelOk;
}
std::shared_ptr<const CompiledModel> Plant() {
  auto model = std::make_shared<CompiledModel>();
  model->name = "Plant";
  model->unknown_count = 1;
  model->unknown_names = {"x"};
  model->parameter_count = model->parameter_storage = 1;
  model->parameter_names = {"a"};
  model->input_count = 1;
  model->input_names = {"u"};
  model->columns = {{Source::Unknown, 0, "x"}, {Source::Input, 0, "u"}};
  model->initialize = PlantInitialize;
  model->ode_rhs = PlantRhs;
  return model;
}

// No states: output u = -k * measured, k = p[0] = 2.
int ControllerInitialize(double* p, double*, double*, double*, const unsigned char* preset, double*) {
  if (preset[0] == 0) p[0] = 2;
  return kModelOk;
}
int ControllerRhs(double, const double*, const double* p, const double* u, double*, double* out, double*) {
  out[0] = -p[0] * u[0];
  return kModelOk;
}
std::shared_ptr<const CompiledModel> Controller() {
  auto model = std::make_shared<CompiledModel>();
  model->name = "Controller";
  model->parameter_count = model->parameter_storage = 1;
  model->parameter_names = {"k"};
  model->input_count = 1;
  model->input_names = {"measured"};
  model->output_count = 1;
  model->output_names = {"u"};
  model->columns = {{Source::Output, 0, "u"}};
  model->initialize = ControllerInitialize;
  model->ode_rhs = ControllerRhs;
  return model;
}

// x.ddt = 1 until t = 0.35, where its derivative fails.
int BreakingRhs(double t, const double*, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = 1;
  return t >= 0.35 ? kModelNonFinite : kModelOk;
}
std::shared_ptr<const CompiledModel> Breaking() {
  auto model = std::make_shared<CompiledModel>();
  model->name = "Breaking";
  model->unknown_count = 1;
  model->unknown_names = {"x"};
  model->columns = {{Source::Unknown, 0, "x"}};
  model->initialize = InitializeNothing;
  model->ode_rhs = BreakingRhs;
  return model;
}

SystemApplicationSetup Application(std::string name, ManagerSettings settings, std::vector<ComponentSetup> components) {
  SystemApplicationSetup setup;
  setup.name = std::move(name);
  setup.settings = settings;
  setup.components = std::move(components);
  return setup;
}

// plant.x -> ctrl.measured and ctrl.u -> plant.u, for a pair starting at `first`.
std::vector<SystemRoute> LoopRoutes(std::size_t first) {
  return {{first, first + 1, {0, Source::Unknown, 0, 0, 0}}, {first + 1, first, {0, Source::Output, 0, 0, 0}}};
}

// Plant under RungeKutta4 at TimeStep 1e-3: for x' = -a x + u with u held,
// its error per step is (a h)^5 / 120 of x, 1e-17 here, so over 1 s the
// result is the exact solution to about 1e-14.
std::vector<SystemApplicationSetup> PlantAndController(const std::string& suffix = "") {
  std::vector<SystemApplicationSetup> applications;
  applications.push_back(Application("plant" + suffix, Timing(1e-3, 100, 1), {Component("motor", Plant(), "RungeKutta4")}));
  applications.push_back(Application("ctrl" + suffix, Timing(1e-2, 10, 1), {Component("pid", Controller(), "RungeKutta4")}));
  return applications;
}

struct SystemRun {
  SystemOutcome outcome;
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<RunEnd> ends;
};

SystemRun RunSystem(SystemSettings settings, std::vector<SystemApplicationSetup> applications,
                    std::vector<SystemRoute> routes) {
  std::unique_ptr<Transport> transport = MakeInProcessTransport();
  SystemRunner runner(*transport);
  MaybeRefusal refusal = runner.Setup(settings, std::move(applications), std::move(routes));
  EXPECT_FALSE(refusal) << (refusal ? static_cast<int>(refusal->kind) : 0);
  RowRecorder recorder;
  runner.AddObserver(recorder);
  SystemRun run;
  run.outcome = runner.Run();
  run.names = runner.layout().names;
  run.rows = recorder.rows;
  run.ends = recorder.ends;
  return run;
}

TEST(SimulatorManagerStepping, RunEqualsPrepareBeginAdvanceToFinish) {
  const auto setup = [](SimulatorManager& manager) {
    const std::vector<Route> routes{{0, Source::Unknown, 0, 1, 0}};
    ASSERT_FALSE(manager.Setup(Timing(1e-3, 100, 0.5),
                               {Component("ramp", testing::Ramp(), "RungeKutta4"),
                                Component("sum", testing::Integrator(), "RungeKutta4")},
                               routes));
  };
  SimulatorManager whole;
  setup(whole);
  RowRecorder whole_rows;
  whole.AddObserver(whole_rows);
  const RunOutcome whole_outcome = whole.Run();

  SimulatorManager stepped;
  setup(stepped);
  RowRecorder stepped_rows;
  stepped.AddObserver(stepped_rows);
  RunOutcome outcome;
  ASSERT_TRUE(stepped.Prepare(outcome));
  ASSERT_TRUE(stepped.Begin(outcome));
  for (double t : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) {
    EXPECT_FALSE(stepped.finished());
    ASSERT_TRUE(stepped.AdvanceTo(t, outcome));
  }
  EXPECT_TRUE(stepped.finished());
  const RunOutcome stepped_outcome = stepped.Finish(outcome);

  EXPECT_EQ(stepped_outcome.end, whole_outcome.end);
  EXPECT_EQ(stepped_outcome.time_reached, whole_outcome.time_reached);
  EXPECT_EQ(stepped_rows.rows, whole_rows.rows);
  EXPECT_EQ(stepped_rows.cycle_steps, whole_rows.cycle_steps);
  EXPECT_EQ(stepped.statistics().sync_steps, whole.statistics().sync_steps);
  EXPECT_EQ(whole_rows.rows.size(), 51u);
}

// An input set from outside reaches the application's own routes before it advances.
TEST(SimulatorManagerStepping, SetInputReachesOwnRoutes) {
  SimulatorManager manager;
  // sum.u (from outside) drives sum's output twice_y, routed to echo.u.
  const std::vector<Route> routes{{0, Source::Input, 0, 1, 0}};
  ASSERT_FALSE(manager.Setup(Timing(1e-3, 100, 0.1),
                             {Component("sum", testing::Integrator(), "Euler"),
                              Component("echo", testing::Integrator(), "Euler")},
                             routes));
  RowRecorder rows;
  manager.AddObserver(rows);
  RunOutcome outcome;
  ASSERT_TRUE(manager.Prepare(outcome));
  ASSERT_TRUE(manager.Begin(outcome));
  manager.SetInput(0, 0, 3);
  ASSERT_TRUE(manager.AdvanceTo(0.1, outcome));
  manager.Finish(outcome);
  // Columns: sum.y, sum.twice_y, echo.y, echo.twice_y. Both integrate 3 from 0 on.
  ASSERT_EQ(rows.rows.size(), 11u);
  EXPECT_NEAR(rows.rows.back()[1], 0.3, 1e-12);
  EXPECT_NEAR(rows.rows.back()[3], 0.3, 1e-12);
}

// The closed loop x' = -a x + u, u = -k x split into two applications that
// meet every P: u is held over each period, and the controller's output at
// t_n was computed from what it read at t_(n-1) (Jacobi), except at 0 where
// values cross twice.
TEST(SystemRunner, PlantAndControllerFollowSampleAndHold) {
  SystemSettings settings;
  settings.fs = 10;
  settings.stop_time = 1;
  const SystemRun run = RunSystem(settings, PlantAndController(), LoopRoutes(0));
  ASSERT_EQ(run.outcome.outcome.end, RunEnd::Completed);
  ASSERT_EQ(run.names, (std::vector<std::string>{"plant.motor.x", "plant.motor.u", "ctrl.pid.u"}));
  ASSERT_EQ(run.rows.size(), 11u);
  const double a = 1, k = 2, P = 0.1;
  const double decay = std::exp(-a * P);
  double x = 1, read = 1;  // read: the controller's input
  double u = -k * x;       // crossed twice at 0
  for (std::size_t n = 0; n < run.rows.size(); ++n) {
    EXPECT_NEAR(run.rows[n][0], 0.1 * static_cast<double>(n), 1e-12);
    EXPECT_NEAR(run.rows[n][1], x, 1e-12) << "at row " << n;
    const double next_x = decay * x + (1 - decay) / a * u;
    const double next_u = -k * read;  // computed from what it read at the last instant
    read = next_x;
    x = next_x;
    if (n + 1 < run.rows.size()) {
      EXPECT_NEAR(run.rows[n + 1][2], u, 1e-12) << "the input held over the period before row " << n + 1;
    }
    u = next_u;
  }
}

TEST(SystemRunner, ThreadCountDoesNotChangeRows) {
  std::vector<std::vector<double>> first;
  for (unsigned threads : {1u, 2u, 4u}) {
    SystemSettings settings;
    settings.fs = 10;
    settings.stop_time = 1;
    settings.threads = threads;
    std::vector<SystemApplicationSetup> applications = PlantAndController();
    for (SystemApplicationSetup& second : PlantAndController("2")) applications.push_back(std::move(second));
    applications[2].components[0].overrides = {{ValueOverride::Slot::Parameter, 0, 3}};
    std::vector<SystemRoute> routes = LoopRoutes(0);
    for (const SystemRoute& route : LoopRoutes(2)) routes.push_back(route);
    const SystemRun run = RunSystem(settings, std::move(applications), std::move(routes));
    ASSERT_EQ(run.outcome.outcome.end, RunEnd::Completed);
    ASSERT_EQ(run.rows.size(), 11u);
    if (first.empty()) {
      first = run.rows;
      continue;
    }
    ASSERT_EQ(run.rows.size(), first.size());
    for (std::size_t n = 0; n < first.size(); ++n) {
      ASSERT_EQ(0, std::memcmp(run.rows[n].data(), first[n].data(), first[n].size() * sizeof(double)))
          << threads << " threads, row " << n;
    }
  }
}

TEST(SystemRunner, FailingApplicationStopsTheSystem) {
  SystemSettings settings;
  settings.fs = 10;
  settings.stop_time = 1;
  settings.threads = 2;
  std::vector<SystemApplicationSetup> applications = PlantAndController();
  applications.push_back(Application("bad", Timing(1e-2, 100, 1), {Component("breaker", Breaking(), "Euler")}));
  const SystemRun run = RunSystem(settings, std::move(applications), LoopRoutes(0));
  EXPECT_EQ(run.outcome.outcome.end, RunEnd::SolverFailed);
  EXPECT_EQ(run.outcome.application, "bad");
  EXPECT_EQ(run.outcome.component, "breaker");
  EXPECT_NEAR(run.outcome.outcome.failure.time, 0.35, 1e-9);
  // 0.3 is the last instant every application reached.
  ASSERT_EQ(run.rows.size(), 4u);
  EXPECT_NEAR(run.rows.back()[0], 0.3, 1e-12);
  EXPECT_EQ(run.ends, std::vector<RunEnd>{RunEnd::SolverFailed});
}

TEST(SystemRunner, SplitResultsKeepEachApplicationsOutputStep) {
  SystemSettings settings;
  settings.fs = 10;
  settings.stop_time = 0.2;
  settings.split_results = true;
  std::unique_ptr<Transport> transport = MakeInProcessTransport();
  SystemRunner runner(*transport);
  ASSERT_FALSE(runner.Setup(settings, PlantAndController(), LoopRoutes(0)));
  RowRecorder plant, ctrl;
  runner.AddApplicationObserver(0, plant);
  runner.AddApplicationObserver(1, ctrl);
  EXPECT_EQ(runner.Run().outcome.end, RunEnd::Completed);
  EXPECT_EQ(runner.application_layout(0).names, (std::vector<std::string>{"motor.x", "motor.u"}));
  EXPECT_EQ(plant.rows.size(), 21u);  // its own 1/fs = 0.01 s
  EXPECT_EQ(ctrl.rows.size(), 3u);    // 0.1 s
  ASSERT_EQ(runner.statistics().size(), 2u);
  EXPECT_EQ(runner.statistics()[0].statistics.sync_steps, 200u);
  EXPECT_EQ(runner.system_statistics().periods, 2u);
  EXPECT_EQ(runner.system_statistics().exchanges, 4u);
}

TEST(SystemRunner, RefusesAPeriodThatIsNotWholeCycles) {
  SystemSettings settings;
  settings.fs = 20;  // the controller's cycle is 0.1 s, longer than the period
  std::unique_ptr<Transport> transport = MakeInProcessTransport();
  SystemRunner runner(*transport);
  const MaybeRefusal refusal = runner.Setup(settings, PlantAndController(), LoopRoutes(0));
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind, RefusalKind::SystemPeriodNotWholeCycles);
  EXPECT_EQ(refusal->subject, "ctrl");
  EXPECT_EQ(refusal->folder, "10, 5, 2.5, 2 or 1");
}

TEST(SystemRunner, RefusesARankBeyondTheRun) {
  std::vector<SystemApplicationSetup> applications = PlantAndController();
  applications[1].rank = 1;
  std::unique_ptr<Transport> transport = MakeInProcessTransport();
  SystemRunner runner(*transport);
  const MaybeRefusal refusal = runner.Setup(SystemSettings{.fs = 10}, std::move(applications), LoopRoutes(0));
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind, RefusalKind::SystemRankOutOfRange);
  EXPECT_EQ(refusal->subject, "ctrl");
}

TEST(SystemRunner, RefusesAnInputWithTwoSources) {
  std::vector<SystemRoute> routes = LoopRoutes(0);
  routes.push_back({0, 0, {0, Source::Unknown, 0, 0, 0}});  // plant.motor.x -> plant.motor.u, beside ctrl's
  std::unique_ptr<Transport> transport = MakeInProcessTransport();
  SystemRunner runner(*transport);
  const MaybeRefusal refusal = runner.Setup(SystemSettings{.fs = 10}, PlantAndController(), std::move(routes));
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind, RefusalKind::SystemInputHasTwoSources);
  EXPECT_EQ(refusal->object, "motor.u");
}

}  // namespace
}  // namespace cdpm::runtime
