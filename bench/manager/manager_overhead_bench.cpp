// The SimulatorManager's cost per sync step: the hand-solved rotary pendulum
// (a C function) advanced with RungeKutta4 over 10 s of model time, through
// the manager with CSV output to /dev/null, against a bare RK4 loop calling
// the same function. The ratio of the two is the manager's overhead.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"

namespace cdpm::runtime {
namespace {

constexpr double kTimeStep = 0.001;
constexpr double kStopTime = 10;

int PendulumRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  const double g = 9.81, l = 0.3, r = 0.15, m_rod = 0.1, m_arm = 0.2, c_rod = 0.001, c_arm = 0.01;
  const double k1 = 6 / (7 * l), k2 = 1 / (r * r * (m_rod + m_arm / 3));
  const double s = std::sin(y[0]), c = std::cos(y[0]);
  const double a12 = k1 * r * c, a21 = k2 * 0.5 * m_rod * r * l * c;
  const double r1 = k1 * (g * s - 2 * c_rod / m_rod * y[2]);
  const double r2 = k2 * (0.5 * m_rod * r * l * y[2] * y[2] * s - c_arm * y[3] + u[0]);
  const double det = 1 - a12 * a21;
  ydot[0] = y[2];
  ydot[1] = y[3];
  ydot[2] = (r1 - a12 * r2) / det;
  ydot[3] = (r2 - a21 * r1) / det;
  out[0] = r * std::cos(y[1]) + l * s * std::sin(y[1]);
  return kModelOk;
}

int PendulumInitialize(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 0.1;
  return kModelOk;
}

std::shared_ptr<const CompiledModel> Pendulum() {
  auto model = std::make_shared<CompiledModel>();
  model->name = "RotaryPendulumExplicit";
  model->unknown_count = 4;
  model->input_count = 1;
  model->output_count = 1;
  model->unknown_names = {"theta", "phi", "dtheta", "dphi"};
  model->input_names = {"tau"};
  model->output_names = {"tip_x"};
  for (std::uint32_t i = 0; i < 4; ++i) model->columns.push_back({ResultColumn::Source::Unknown, i, model->unknown_names[i]});
  model->columns.push_back({ResultColumn::Source::Output, 0, "tip_x"});
  model->initialize = PendulumInitialize;
  model->ode_rhs = PendulumRhs;
  return model;
}

void BareRungeKutta4Loop(benchmark::State& state) {
  const std::size_t steps = static_cast<std::size_t>(kStopTime / kTimeStep);
  for (auto _ : state) {
    double y[4] = {0.1, 0, 0, 0}, k[4][4], stage[4], out[1], u[1] = {0};
    const double h = kTimeStep;
    for (std::size_t n = 0; n < steps; ++n) {
      const double t = static_cast<double>(n) * h;
      PendulumRhs(t, y, nullptr, u, k[0], out, nullptr);
      for (int i = 0; i < 4; ++i) stage[i] = y[i] + 0.5 * h * k[0][i];
      PendulumRhs(t + 0.5 * h, stage, nullptr, u, k[1], out, nullptr);
      for (int i = 0; i < 4; ++i) stage[i] = y[i] + 0.5 * h * k[1][i];
      PendulumRhs(t + 0.5 * h, stage, nullptr, u, k[2], out, nullptr);
      for (int i = 0; i < 4; ++i) stage[i] = y[i] + h * k[2][i];
      PendulumRhs(t + h, stage, nullptr, u, k[3], out, nullptr);
      for (int i = 0; i < 4; ++i) y[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
    benchmark::DoNotOptimize(y);
  }
  state.counters["model_s_per_s"] = benchmark::Counter(kStopTime, benchmark::Counter::kIsIterationInvariantRate);
}

void ManagerWithCsvOutput(benchmark::State& state) {
  const std::shared_ptr<const CompiledModel> model = Pendulum();
  for (auto _ : state) {
    SimulatorManager manager;
    ComponentSetup setup;
    setup.model = model;
    setup.algorithm = AlgorithmCatalogue::Instance().Find("RungeKutta4");
    ManagerSettings settings;
    settings.timing = {kTimeStep, 100, kStopTime, 0};
    if (manager.Setup(settings, {setup}, {})) {
      state.SkipWithError("setup failed");
      return;
    }
    OutputSink sink;
    if (sink.Open("/dev/null")) {
      state.SkipWithError("cannot open /dev/null");
      return;
    }
    CsvWriter csv(sink);
    manager.AddObserver(csv);
    if (manager.Run().end != RunEnd::Completed) state.SkipWithError("the run failed");
  }
  state.counters["model_s_per_s"] = benchmark::Counter(kStopTime, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BareRungeKutta4Loop)->Unit(benchmark::kMillisecond);
BENCHMARK(ManagerWithCsvOutput)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdpm::runtime

BENCHMARK_MAIN();
