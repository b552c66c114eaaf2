#pragma once

// Hand-written CompiledModels (plain C functions) and helpers for driving the
// SimulatorManager without the compiler.

#include <memory>
#include <string>
#include <vector>

#include "runtime/manager/simulator_manager.h"

namespace cdpm::runtime::testing {

// x.ddt = 1, x(0) = 0: x equals t.
std::shared_ptr<const CompiledModel> Ramp();
// y.ddt = u (input), output twice_y = 2*y.
std::shared_ptr<const CompiledModel> Integrator();
// x.ddt = -k*x, parameter k = 1, x(0) = x0 (parameter, default 2): start value from a parameter.
std::shared_ptr<const CompiledModel> Decay();
// No unknowns and no equations, as a component that only holds parameters.
std::shared_ptr<const CompiledModel> Stateless();
// x.ddt = x^2, x(0) = 1: blows up at t = 1.
std::shared_ptr<const CompiledModel> BlowUp();
// x.ddt = 1 and each evaluation sleeps `SlowRampDelay` microseconds.
std::shared_ptr<const CompiledModel> SlowRamp();
inline constexpr int kSlowRampDelayMicroseconds = 3000;

// Collects every row an observer sees.
class RowRecorder final : public SimulationObserver {
 public:
  void OnStart(const ResultLayout& layout, double) override { layout_ = &layout; }
  bool OnRow(double time) override {
    std::vector<double> row{time};
    for (const double* value : layout_->values) row.push_back(*value);
    rows.push_back(std::move(row));
    return true;
  }
  void OnCycle(const CycleReport& cycle) override { cycle_steps.emplace_back(cycle.internal_steps.begin(), cycle.internal_steps.end()); }
  bool OnEnd(const RunOutcome& outcome) override {
    ends.push_back(outcome.end);
    return true;
  }

  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::size_t>> cycle_steps;
  std::vector<RunEnd> ends;

 private:
  const ResultLayout* layout_ = nullptr;
};

ComponentSetup Component(std::string name, std::shared_ptr<const CompiledModel> model, std::string algorithm);

ManagerSettings Timing(double time_step, double fs, double stop_time, double output_step = 0);

}  // namespace cdpm::runtime::testing
