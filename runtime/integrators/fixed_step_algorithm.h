#pragma once

// What Euler, Heun and RungeKutta4 share: one step of TimeStep per sync step,
// with the last step of a run shortened to land on its end. A step over
// which a state crossing changes is taken again from its start with a shorter
// step, h = t - t_start for each trial time t of the CrossingWatch, so the
// located time is the method's own solution there and the run stops at it.

#include <vector>

#include "runtime/integrators/crossing_watch.h"
#include "runtime/integrators/integration_base.h"

namespace cdpm::runtime {

class FixedStepAlgorithm : public IntegrationBase {
 public:
  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) final;
  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) final;
  // A one-step method keeps nothing from the old state: only the time moves.
  Status Restart(double t) final;
  // The memories of the crossings may have changed with the inputs.
  void InputsChanged() final { armed_ = false; }

 protected:
  // Advances component().y from t by h; returns a ModelStatus.
  virtual int Step(double t, double h) = 0;

  ModelInstance& component() { return *component_; }
  // Scratch vectors of the component's size for the stages.
  std::vector<double>& work(std::size_t index) { return work_[index]; }

 private:
  Status StopAtCrossing(AdvanceReport& report);

  ModelInstance* component_ = nullptr;
  double t_ = 0;
  double time_step_ = 0;
  std::vector<std::vector<double>> work_;
  std::vector<double> y_before_step_;
  CrossingWatch watch_;
  bool armed_ = false;  // the watch's left end is the current time
};

}  // namespace cdpm::runtime
