#include "tests/unit/manager/event_models.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace cdpm::runtime::testing {

namespace {

using Source = ResultColumn::Source;

std::shared_ptr<CompiledModel> Model(std::string name, std::vector<std::string> states,
                                     std::vector<std::string> inputs, std::size_t outputs, InitializeFn initialize,
                                     OdeRhsFn rhs) {
  auto model = std::make_shared<CompiledModel>();
  model->name = std::move(name);
  model->unknown_count = states.size();
  for (std::uint32_t i = 0; i < states.size(); ++i) model->columns.push_back({Source::Unknown, i, states[i]});
  model->unknown_names = std::move(states);
  model->input_count = inputs.size();
  model->input_names = std::move(inputs);
  model->output_count = outputs;
  for (std::size_t i = 0; i < outputs; ++i) model->output_names.push_back("$event" + std::to_string(i));
  model->initialize = initialize;
  model->ode_rhs = rhs;
  return model;
}

void AddDiscrete(CompiledModel& model, std::uint32_t input) {
  model.discrete_inputs.push_back(input);
  model.columns.push_back({Source::Input, input, model.input_names[input]});
}

ZeroCrossing StateCrossing(std::uint32_t function, std::uint32_t memory, std::string text) {
  return {function, memory, true, 0, std::move(text), "events.cdpm:" + std::to_string(10 + memory) + ":10"};
}

WhenAction Assign(std::uint32_t discrete, std::uint32_t value, std::string name) {
  return {WhenAction::Kind::Assign, discrete, value, std::move(name)};
}

WhenClause When(std::uint32_t condition, std::vector<WhenAction> actions, std::string text, int line) {
  WhenClause clause;
  clause.condition_output = condition;
  clause.actions = std::move(actions);
  clause.text = std::move(text);
  clause.location = "events.cdpm:" + std::to_string(line) + ":5";
  return clause;
}

// ---- Bouncing ball: p = {g, e}, y = {h, v}, u = {memory of h < 0, bounces},
// out = {-h, the condition, -e*v, bounces + 1}.
int BallInitialize(double* p, double* y, double*, double* u, const unsigned char* preset, double*) {
  const double starts[] = {9.81, 0.8, 1, 0, 0, 0};
  double* slots[] = {&p[0], &p[1], &y[0], &y[1], &u[0], &u[1]};
  for (int i = 0; i < 6; ++i) {
    if (preset[i] == 0) *slots[i] = starts[i];
  }
  return kModelOk;
}

int BallRhs(double, const double* y, const double* p, const double* u, double* ydot, double* out, double*) {
  ydot[0] = y[1];
  ydot[1] = -p[0];
  out[0] = -y[0];
  out[1] = u[0];
  out[2] = -p[1] * y[1];
  out[3] = u[1] + 1;
  return kModelOk;
}

// ---- Relay: y = {x}, u = {memory of x > 0.5, memory of x < -0.5, drive},
// out = {x - 0.5, -0.5 - x, condition 1, condition 2, -1, 1}.
int RelayInitialize(double*, double* y, double*, double* u, const unsigned char* preset, double*) {
  if (preset[0] == 0) y[0] = 0;
  if (preset[3] == 0) u[2] = 1;
  return kModelOk;
}

int RelayRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = -y[0] + u[2];
  out[0] = y[0] - 0.5;
  out[1] = -0.5 - y[0];
  out[2] = u[0];
  out[3] = u[1];
  out[4] = -1;
  out[5] = 1;
  return kModelOk;
}

// ---- Rate step: p = {T}, y = {x}, u = {memory of time >= T, rate}, out = {T, condition, 3}.
int RateStepInitialize(double* p, double* y, double*, double* u, const unsigned char* preset, double*) {
  if (preset[0] == 0) p[0] = 0.25;
  if (preset[1] == 0) y[0] = 0;
  if (preset[3] == 0) u[1] = 1;
  return kModelOk;
}

int RateStepRhs(double, const double*, const double* p, const double* u, double* ydot, double* out, double*) {
  ydot[0] = u[1];
  out[0] = p[0];
  out[1] = u[0];
  out[2] = 3;
  return kModelOk;
}

// ---- x.ddt = 1 with one crossing x > 0.5 (memory u[0]) and a discrete d = u[1].
int RampInitialize(double*, double* y, double*, double* u, const unsigned char* preset, double*) {
  if (preset[0] == 0) y[0] = 0;
  if (preset[2] == 0) u[1] = 0;
  return kModelOk;
}

// out = {x - 0.5, x > 0.5}
int TerminatingRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = 1;
  out[0] = y[0] - 0.5;
  out[1] = u[0];
  return kModelOk;
}

// out = {x - 0.5, x > 0.5 && d == 0, d == 1, 1, 0}
int ChatteringRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = 1;
  out[0] = y[0] - 0.5;
  out[1] = u[0] != 0 && u[1] == 0 ? 1 : 0;
  out[2] = u[1] == 1 ? 1 : 0;
  out[3] = 1;
  out[4] = 0;
  return kModelOk;
}

// out = {x - 0.5, x > 0.5, x > 0.5, 1, 2}
int TwoAssignmentsRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = 1;
  out[0] = y[0] - 0.5;
  out[1] = u[0];
  out[2] = u[0];
  out[3] = 1;
  out[4] = 2;
  return kModelOk;
}

// out = {x - 0.5, x > 0.5, NaN}
int NanActionRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = 1;
  out[0] = y[0] - 0.5;
  out[1] = u[0];
  out[2] = std::sqrt(y[0] - 1e9);
  return kModelOk;
}

std::shared_ptr<CompiledModel> RampWithCrossing(std::string name, std::size_t outputs, OdeRhsFn rhs) {
  auto model = Model(std::move(name), {"x"}, {"$memory0", "d"}, outputs, RampInitialize, rhs);
  model->crossings = {StateCrossing(0, 0, "x > 0.5")};
  return model;
}

}  // namespace

std::shared_ptr<const CompiledModel> BouncingBall() {
  auto model = Model("Ball", {"h", "v"}, {"$memory0", "bounces"}, 4, BallInitialize, BallRhs);
  model->parameter_count = model->parameter_storage = 2;
  model->parameter_names = {"g", "e"};
  AddDiscrete(*model, 1);
  model->crossings = {StateCrossing(0, 0, "h < 0")};
  model->when_clauses = {When(1,
                              {{WhenAction::Kind::Reinit, 1, 2, "v"}, Assign(1, 3, "bounces")},
                              "when h < 0", 9)};
  return model;
}

std::shared_ptr<const CompiledModel> Relay() {
  auto model = Model("Relay", {"x"}, {"$memory0", "$memory1", "drive"}, 6, RelayInitialize, RelayRhs);
  AddDiscrete(*model, 2);
  model->crossings = {StateCrossing(0, 0, "x > 0.5"), StateCrossing(1, 1, "x < -0.5")};
  model->when_clauses = {When(2, {Assign(2, 4, "drive")}, "when x > 0.5", 20),
                         When(3, {Assign(2, 5, "drive")}, "when x < -0.5", 21)};
  return model;
}

std::shared_ptr<const CompiledModel> RateStep() {
  auto model = Model("RateStep", {"x"}, {"$memory0", "rate"}, 3, RateStepInitialize, RateStepRhs);
  model->parameter_count = model->parameter_storage = 1;
  model->parameter_names = {"T"};
  AddDiscrete(*model, 1);
  model->crossings = {{0, 0, false, +1, "time >= T", "events.cdpm:30:10"}};
  model->when_clauses = {When(1, {Assign(1, 2, "rate")}, "when time >= T", 30)};
  return model;
}

std::shared_ptr<const CompiledModel> Terminating() {
  auto model = RampWithCrossing("Terminating", 2, TerminatingRhs);
  WhenClause clause = When(1, {}, "when x > 0.5", 40);
  clause.terminates = true;
  clause.terminate_reason = "x passed 0.5";
  model->when_clauses = {clause};
  return model;
}

std::shared_ptr<const CompiledModel> Chattering() {
  auto model = RampWithCrossing("Chattering", 5, ChatteringRhs);
  AddDiscrete(*model, 1);
  model->when_clauses = {When(1, {Assign(1, 3, "d")}, "when x > 0.5 && d == 0", 50),
                         When(2, {Assign(1, 4, "d")}, "when d == 1", 51)};
  return model;
}

std::shared_ptr<const CompiledModel> TwoAssignments() {
  auto model = RampWithCrossing("TwoAssignments", 5, TwoAssignmentsRhs);
  AddDiscrete(*model, 1);
  model->when_clauses = {When(1, {Assign(1, 3, "d")}, "when x > 0.5", 60),
                         When(2, {Assign(1, 4, "d")}, "when x > 0.5", 61)};
  return model;
}

std::shared_ptr<const CompiledModel> NanAction() {
  auto model = RampWithCrossing("NanAction", 3, NanActionRhs);
  AddDiscrete(*model, 1);
  model->when_clauses = {When(1, {Assign(1, 2, "d")}, "when x > 0.5", 70)};
  return model;
}

}  // namespace cdpm::runtime::testing
