#pragma once

// Dynamic state selection while a component runs (CompiledModel::StateSet,
// docs/solvers.md "State sets"): which candidates of each state set are its
// states, chosen at the start and switched when the choice degrades.
//
// A choice is written into the component: the selection matrix A into its
// inputs u[selection_inputs] (row i is the unit vector of the i-th state
// candidate) and the states s_i into y[state_unknowns] as the chosen
// candidates' values, with yp as their derivatives for a DAE. The integrator
// must then Restart from that y.
//
// At the start the model's own A may be singular for the start values; the
// model still fills G and the candidates' values from their start guesses, so
// the choice is made from those outputs and the outputs are evaluated again,
// until the choice settles (one pass more than there are sets at most) and
// the model's evaluation succeeds.
//
// After each sync step a set switches when the quality of its current choice
// has fallen below kSwitchFraction of the quality of the choice made anew:
// the hysteresis keeps a choice while the two are comparable, so the states
// do not chatter where two choices are nearly as good. No valid choice
// (quality below kSingularQuality) is a failure naming the candidates and the
// constraint rows, never a run on a singular choice.

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/model/model_instance.h"

namespace cdpm::runtime {

// A set keeps its states while their quality is at least this fraction of
// the best choice's. It keeps the dummies well conditioned: with 0.1 the
// pendulum (tests/unit/manager/state_selection_test.cpp) kept a dummy x down
// to |x| = 0.1 |y|, where the states' ODE has large higher derivatives, and
// lost accuracy (angle error after 10 s: CvodeBDF at rtol 1e-8 1.0e-5
// against 1.9e-6 with 0.5, RungeKutta4 at TimeStep 1e-3 7.8e-6 against 9e-9).
inline constexpr double kSwitchFraction = 0.5;

// A consistent start keeps a given start value to this relative tolerance.
inline constexpr double kStartTolerance = 1e-6;

class StateSelection {
 public:
  // Checks that every set fits the model; `who` is "component 'c'", or empty for a single model.
  StateSelection(const CompiledModel& model, std::string who);

  bool empty() const { return model_->state_sets.empty(); }

  // At time `t`, before the integrator's Initialize: chooses every set.
  Status Start(ModelInstance& component, const AlgorithmInfo& algorithm, double t);

  // At time `t` after an accepted sync step, with `component.out` evaluated
  // at t: switches the sets whose choice has degraded, counted in
  // `switched_sets`; when any did, the integrator must Restart at t.
  Status Review(ModelInstance& component, const AlgorithmInfo& algorithm, double t, std::size_t& switched_sets);
  // Once the start is consistent (outputs current): every candidate the user
  // gave a start value still has it, or the start values contradict the
  // constraints, which is an error naming them.
  Status CheckStarts(const ModelInstance& component, const AlgorithmInfo& algorithm, double t) const;

 private:
  // Writes `states` of set `index` into the component: A, y (and yp).
  Status Apply(ModelInstance& component, const AlgorithmInfo& algorithm, double t, std::size_t index,
               const std::vector<std::size_t>& states) const;
  Status NoValidChoice(const AlgorithmInfo& algorithm, double t, std::size_t index, const std::vector<double>& g,
                       double quality) const;

  const CompiledModel* model_;
  std::string who_;
  std::vector<std::vector<std::size_t>> chosen_dummies_;  // per set; empty before Start
};

}  // namespace cdpm::runtime
