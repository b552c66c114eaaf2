#include "runtime/manager/state_selection.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <fmt/format.h>

#include "cdpm/check.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/model/state_choice.h"

namespace cdpm::runtime {

namespace {

bool InRange(const std::vector<std::uint32_t>& positions, std::size_t size) {
  for (std::uint32_t position : positions) {
    if (position >= size) return false;
  }
  return true;
}

void CheckFits(const StateSet& set, const CompiledModel& model) {
  const std::size_t n = set.candidate_count();
  const std::size_t m = set.constraint_count;
  CDPM_CHECK(m <= n && set.state_count() == n - m, "a state set's states are not its candidates less its constraints");
  CDPM_CHECK(set.constraint_names.size() == m && set.dummy_preference.size() == n, "a state set's names do not fit");
  CDPM_CHECK(set.value_outputs.size() == n && set.derivative_outputs.size() == n &&
                 set.jacobian_outputs.size() == m * n && set.selection_inputs.size() == set.state_count() * n,
             "a state set's positions do not fit its sizes");
  CDPM_CHECK(InRange(set.state_unknowns, model.unknown_count) && InRange(set.value_outputs, model.output_count) &&
                 InRange(set.derivative_outputs, model.output_count) &&
                 InRange(set.jacobian_outputs, model.output_count) && InRange(set.selection_inputs, model.input_count),
             "a state set's positions are out of range");
}

std::vector<double> Gather(const std::vector<double>& values, const std::vector<std::uint32_t>& positions) {
  std::vector<double> gathered;
  gathered.reserve(positions.size());
  for (std::uint32_t position : positions) gathered.push_back(values[position]);
  return gathered;
}

std::vector<double> Jacobian(const StateSet& set, const ModelInstance& component) {
  return Gather(component.out, set.jacobian_outputs);
}

std::string Quoted(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "'" : ", '") + name + "'";
  return text;
}

}  // namespace

StateSelection::StateSelection(const CompiledModel& model, std::string who)
    : model_(&model), who_(std::move(who)), chosen_dummies_(model.state_sets.size()) {
  for (const StateSet& set : model.state_sets) CheckFits(set, model);
}

Status StateSelection::Start(ModelInstance& component, const AlgorithmInfo& algorithm, double t) {
  const std::vector<StateSet>& sets = model_->state_sets;
  for (std::size_t pass = 0; pass <= sets.size(); ++pass) {
    const int status = component.UpdateOutputs(t);
    bool changed = false;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const StateSet& set = sets[i];
      const std::vector<double> g = Jacobian(set, component);
      const StateChoice choice = ChooseStates(g, set.constraint_count, set.candidate_count(), set.dummy_preference);
      if (!choice.valid()) return NoValidChoice(algorithm, t, i, g, choice.quality);
      // The model's own A is written over on the first pass, whatever it was.
      if (pass > 0 && choice.dummies == chosen_dummies_[i]) continue;
      if (Status applied = Apply(component, algorithm, t, i, choice.states); !applied.ok()) return applied;
      chosen_dummies_[i] = choice.dummies;
      changed = true;
    }
    if (!changed && status == kModelOk) return Status::Ok();
  }
  const int status = component.UpdateOutputs(t);
  if (status != kModelOk) {
    return Failure(algorithm, t, "choosing the states at the start: " + ModelStatusReason(status, component),
                   ModelStatusRemedy(status, component, ""));
  }
  return Failure(algorithm, t,
                 fmt::format("the choice of states among {} did not settle at the start",
                             Quoted(sets.front().candidate_names)),
                 "");
}

Status StateSelection::Review(ModelInstance& component, const AlgorithmInfo& algorithm, double t,
                              std::size_t& switched_sets) {
  switched_sets = 0;
  const std::vector<StateSet>& sets = model_->state_sets;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const StateSet& set = sets[i];
    const std::vector<double> g = Jacobian(set, component);
    const StateChoice choice = ChooseStates(g, set.constraint_count, set.candidate_count(), set.dummy_preference);
    if (!choice.valid()) return NoValidChoice(algorithm, t, i, g, choice.quality);
    if (choice.dummies == chosen_dummies_[i]) continue;
    const double current = ChoiceQuality(g, set.constraint_count, set.candidate_count(), chosen_dummies_[i]);
    if (current >= kSwitchFraction * choice.quality) continue;
    if (Status applied = Apply(component, algorithm, t, i, choice.states); !applied.ok()) return applied;
    chosen_dummies_[i] = choice.dummies;
    ++switched_sets;
  }
  return Status::Ok();
}

Status StateSelection::CheckStarts(const ModelInstance& component, const AlgorithmInfo& algorithm, double t) const {
  const std::vector<StateSet>& sets = model_->state_sets;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const StateSet& set = sets[i];
    std::string changed;
    std::vector<std::string> changed_names;
    for (std::size_t j = 0; j < set.candidate_count(); ++j) {
      if (set.start_outputs.empty() || set.start_outputs[j] == kNoStart) continue;
      const double given = component.out[set.start_outputs[j]];
      const double value = component.out[set.value_outputs[j]];
      if (std::abs(value - given) <= kStartTolerance * (1 + std::abs(given))) continue;
      changed += fmt::format("{}'{}' was given {:.10g} but is {:.10g}", changed.empty() ? "" : ", ",
                             set.candidate_names[j], given, value);
      changed_names.push_back(set.candidate_names[j]);
    }
    if (changed.empty()) continue;
    std::vector<std::string> states;
    for (std::size_t j = 0; j < set.candidate_count(); ++j) {
      const std::vector<std::size_t>& dummies = chosen_dummies_[i];
      if (std::find(dummies.begin(), dummies.end(), j) == dummies.end()) states.push_back(set.candidate_names[j]);
    }
    return Failure(algorithm, t,
                   fmt::format("the start values{} contradict the constraints {}: {}, so that the constraints hold "
                               "with the state{} {} kept",
                               who_.empty() ? "" : " of " + who_, Quoted(set.constraint_names), changed,
                               states.size() == 1 ? "" : "s", Quoted(states)),
                   fmt::format("give start values that satisfy the constraints, or leave out the start value of {} "
                               "so that it is computed",
                               Quoted(changed_names)));
  }
  return Status::Ok();
}

Status StateSelection::Apply(ModelInstance& component, const AlgorithmInfo& algorithm, double t, std::size_t index,
                             const std::vector<std::size_t>& states) const {
  const StateSet& set = model_->state_sets[index];
  const std::size_t n = set.candidate_count();
  for (std::size_t row = 0; row < states.size(); ++row) {
    const std::size_t candidate = states[row];
    const double value = component.out[set.value_outputs[candidate]];
    const double derivative = component.out[set.derivative_outputs[candidate]];
    if (!std::isfinite(value) || (model_->dae && !std::isfinite(derivative))) {
      return Failure(algorithm, t,
                     fmt::format("the state candidate '{}'{} is NaN or infinite where it is chosen as a state",
                                 set.candidate_names[candidate], who_.empty() ? "" : " of " + who_),
                     "check the model's equations near this time");
    }
    for (std::size_t column = 0; column < n; ++column) {
      component.u[set.selection_inputs[row * n + column]] = column == candidate ? 1.0 : 0.0;
    }
    component.y[set.state_unknowns[row]] = value;
    if (model_->dae) component.yp[set.state_unknowns[row]] = derivative;
  }
  return Status::Ok();
}

Status StateSelection::NoValidChoice(const AlgorithmInfo& algorithm, double t, std::size_t index,
                                     const std::vector<double>& g, double quality) const {
  const StateSet& set = model_->state_sets[index];
  const std::string where = who_.empty() ? "" : " in " + who_;
  for (double entry : g) {
    if (std::isfinite(entry)) continue;
    return Failure(algorithm, t,
                   fmt::format("no valid choice of states{}: the Jacobian of the constraints {} in the candidates {} "
                               "is NaN or infinite",
                               where, Quoted(set.constraint_names), Quoted(set.candidate_names)),
                   "check the constraints' equations near this time");
  }
  return Failure(
      algorithm, t,
      fmt::format("no valid choice of states{}: the constraints {} are singular in the candidates {} (the best "
                  "choice's quality {:.3g} is below {:g}), so no {} of them can be solved for from the others",
                  where, Quoted(set.constraint_names), Quoted(set.candidate_names),
                  quality, kSingularQuality, set.constraint_count),
      "the constraints are dependent here (a mechanism at a dead point, or a redundant constraint): change the "
      "parameters or start values that lead there, or remove the redundant constraint");
}

}  // namespace cdpm::runtime
