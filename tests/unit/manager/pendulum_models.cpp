#include "tests/unit/manager/pendulum_models.h"

#include <cmath>

namespace cdpm::runtime::testing {

namespace {

using Source = ResultColumn::Source;

constexpr std::size_t kMass = 0, kLength = 1, kGravity = 2;

// out: G1 (2), G2 (2), then x, y, vx, vy, ax, ay.
void PendulumOutputs(double x, double y, double vx, double vy, double ax, double ay, double* out) {
  const double values[] = {2 * x, 2 * y, x, y, x, y, vx, vy, ax, ay};
  for (std::size_t i = 0; i < std::size(values); ++i) out[i] = values[i];
}

int PendulumInitialize(double* p, double* y, double* yp, double* u, const unsigned char*, double* work, bool dae) {
  p[kMass] = 1;
  p[kLength] = kPendulumLength;
  p[kGravity] = kPendulumGravity;
  // The model's own choice, x and vx: s1 = x, s2 = vx.
  u[0] = 1, u[1] = 0, u[2] = 1, u[3] = 0;
  y[0] = kPendulumLength;
  y[1] = 0;
  if (dae) {
    const double starts[] = {kPendulumLength, 0, 0, 0, 0, -kPendulumGravity, 0};  // x, y, vx, vy, ax, ay, lam
    for (std::size_t i = 0; i < std::size(starts); ++i) y[2 + i] = starts[i];
    for (std::size_t i = 0; i < 9; ++i) yp[i] = 0;
  } else {
    // The guesses of x, y, vx, vy: their start values.
    work[0] = kPendulumLength, work[1] = 0, work[2] = 0, work[3] = 0;
  }
  return kModelOk;
}

int DaeInitialize(double* p, double* y, double* yp, double* u, const unsigned char* preset, double* work) {
  return PendulumInitialize(p, y, yp, u, preset, work, true);
}

int OdeInitialize(double* p, double* y, double* yp, double* u, const unsigned char* preset, double* work) {
  return PendulumInitialize(p, y, yp, u, preset, work, false);
}

int PendulumResidual(double, const double* y, const double* yp, const double* p, const double* u, double* res,
                     double* out, double*) {
  const double m = p[kMass], length = p[kLength], g = p[kGravity];
  const double s1 = y[0], s2 = y[1], x = y[2], yy = y[3], vx = y[4], vy = y[5], ax = y[6], ay = y[7], lam = y[8];
  res[0] = yp[0] - (u[0] * vx + u[1] * vy);
  res[1] = yp[1] - (u[2] * ax + u[3] * ay);
  res[2] = s1 - (u[0] * x + u[1] * yy);
  res[3] = s2 - (u[2] * vx + u[3] * vy);
  res[4] = x * x + yy * yy - length * length;
  res[5] = x * vx + yy * vy;
  res[6] = x * ax + yy * ay + vx * vx + vy * vy;
  res[7] = m * ax + lam * x;
  res[8] = m * ay + lam * yy + m * g;
  PendulumOutputs(x, yy, vx, vy, ax, ay, out);
  return kModelOk;
}

// The candidate that is not the state, from x^2 + y^2 = L^2 on the side of its guess.
bool OtherPosition(double state, double length, double guess, double& other) {
  const double square = length * length - state * state;
  if (square < 0) return false;
  other = std::copysign(std::sqrt(square), guess);
  return true;
}

int PendulumRhs(double, const double* y, const double* p, const double* u, double* ydot, double* out, double* work) {
  const double m = p[kMass], length = p[kLength], g = p[kGravity];
  double x = 0, yy = 0, vx = 0, vy = 0;
  const bool x_is_state = u[0] == 1;
  if (x_is_state) {
    x = y[0];
    if (!OtherPosition(x, length, work[1], yy)) return kModelLoopSolveFailed;
  } else {
    yy = y[0];
    if (!OtherPosition(yy, length, work[0], x)) return kModelLoopSolveFailed;
  }
  int status = kModelOk;
  // x vx + y vy = 0 for the dummy velocity, whose coefficient is its column of G2.
  if (u[2] == 1) {
    vx = y[1];
    if (yy == 0) status = kModelSingularLoop, vy = work[3];
    else vy = -x * vx / yy;
  } else {
    vy = y[1];
    if (x == 0) status = kModelSingularLoop, vx = work[2];
    else vx = -yy * vy / x;
  }
  const double lam = m * (vx * vx + vy * vy - g * yy) / (x * x + yy * yy);
  const double ax = -lam * x / m, ay = -lam * yy / m - g;
  ydot[0] = u[0] * vx + u[1] * vy;
  ydot[1] = u[2] * ax + u[3] * ay;
  work[0] = x, work[1] = yy, work[2] = vx, work[3] = vy;
  PendulumOutputs(x, yy, vx, vy, ax, ay, out);
  return status;
}

StateSet PositionSet() {
  StateSet set;
  set.candidate_names = {"x", "y"};
  set.constraint_names = {"lam.residual"};
  set.constraint_count = 1;
  set.state_unknowns = {0};
  set.jacobian_outputs = {0, 1};
  set.value_outputs = {4, 5};
  set.derivative_outputs = {6, 7};
  set.selection_inputs = {0, 1};
  set.dummy_preference = {0, 0};
  return set;
}

StateSet VelocitySet() {
  StateSet set;
  set.candidate_names = {"vx", "vy"};
  set.constraint_names = {"d/dt lam.residual"};
  set.constraint_count = 1;
  set.state_unknowns = {1};
  set.jacobian_outputs = {2, 3};
  set.value_outputs = {6, 7};
  set.derivative_outputs = {8, 9};
  set.selection_inputs = {2, 3};
  set.dummy_preference = {0, 0};
  return set;
}

std::shared_ptr<CompiledModel> PendulumShell(std::string name, std::vector<std::string> unknowns) {
  auto model = std::make_shared<CompiledModel>();
  model->name = std::move(name);
  model->parameter_count = model->parameter_storage = 3;
  model->parameter_names = {"m", "L", "g"};
  model->unknown_count = unknowns.size();
  model->unknown_names = std::move(unknowns);
  model->input_count = 4;
  model->input_names = {"A1_x", "A1_y", "A2_vx", "A2_vy"};
  model->output_count = 10;
  model->output_names = {"G1_x", "G1_y", "G2_vx", "G2_vy", "x", "y", "vx", "vy", "ax", "ay"};
  for (std::uint32_t i = 0; i < 6; ++i) {
    model->columns.push_back({Source::Output, kPendulumXOutput + i, model->output_names[kPendulumXOutput + i]});
  }
  model->state_sets = {PositionSet(), VelocitySet()};
  return model;
}

}  // namespace

std::shared_ptr<const CompiledModel> PendulumStateSetsDae() {
  auto model = PendulumShell("PendulumDae", {"s1", "s2", "x", "y", "vx", "vy", "ax", "ay", "lam"});
  model->dae = true;
  model->differential_ids = {1, 1, 0, 0, 0, 0, 0, 0, 0};
  model->initialize = DaeInitialize;
  model->dae_residual = PendulumResidual;
  return model;
}

std::shared_ptr<const CompiledModel> PendulumStateSetsOde() {
  auto model = PendulumShell("PendulumOde", {"s1", "s2"});
  model->work_size = 4;
  model->initialize = OdeInitialize;
  model->ode_rhs = PendulumRhs;
  return model;
}

namespace {

// out: G (2 x 3), values a, b, c, derivatives of a, b, c. u: A (1 x 3).
template <bool kSingularAtStart>
int DegeneratingRhs(double t, const double*, const double*, const double*, double* ydot, double* out, double*) {
  const double last = kSingularAtStart ? -t : 1 - t;
  const double values[] = {1, 1, 0, 1, 1, last, t, t, t, 1, 1, 1};
  for (std::size_t i = 0; i < std::size(values); ++i) out[i] = values[i];
  ydot[0] = 1;
  return kModelOk;
}

int OneStateInitialize(double*, double* y, double*, double* u, const unsigned char*, double*) {
  y[0] = 0;
  u[0] = 1;
  return kModelOk;
}

// out: G (1 x 2), values a, b, derivatives of a, b. u: A (1 x 2).
int TurningRhs(double t, const double*, const double*, const double*, double* ydot, double* out, double*) {
  const double values[] = {std::cos(t), std::sin(t), 10 + t, 20 + t, 1, 1};
  for (std::size_t i = 0; i < std::size(values); ++i) out[i] = values[i];
  ydot[0] = 0;
  return kModelOk;
}

std::shared_ptr<CompiledModel> OneStateShell(std::string name, std::vector<std::string> candidates,
                                             std::vector<std::string> constraints) {
  auto model = std::make_shared<CompiledModel>();
  model->name = std::move(name);
  model->unknown_count = 1;
  model->unknown_names = {"s"};
  model->columns.push_back({Source::Unknown, 0, "s"});
  const auto n = static_cast<std::uint32_t>(candidates.size());
  const auto m = static_cast<std::uint32_t>(constraints.size());
  model->input_count = n;
  model->output_count = m * n + 2 * n;
  for (std::uint32_t i = 0; i < n; ++i) model->input_names.push_back("A_" + candidates[i]);
  for (std::uint32_t i = 0; i < model->output_count; ++i) model->output_names.push_back("out" + std::to_string(i));
  StateSet set;
  set.constraint_count = m;
  set.state_unknowns = {0};
  for (std::uint32_t i = 0; i < m * n; ++i) set.jacobian_outputs.push_back(i);
  for (std::uint32_t j = 0; j < n; ++j) {
    set.value_outputs.push_back(m * n + j);
    set.derivative_outputs.push_back(m * n + n + j);
    set.selection_inputs.push_back(j);
  }
  set.candidate_names = std::move(candidates);
  set.constraint_names = std::move(constraints);
  set.dummy_preference.assign(n, 0);
  model->state_sets = {std::move(set)};
  model->initialize = OneStateInitialize;
  return model;
}

}  // namespace

std::shared_ptr<const CompiledModel> DegeneratingStateSet(bool singular_at_start) {
  auto model = OneStateShell("Degenerating", {"a", "b", "c"}, {"g1", "g2"});
  model->ode_rhs = singular_at_start ? DegeneratingRhs<true> : DegeneratingRhs<false>;
  return model;
}

std::shared_ptr<const CompiledModel> TurningStateSet() {
  auto model = OneStateShell("Turning", {"a", "b"}, {"g"});
  model->ode_rhs = TurningRhs;
  return model;
}

}  // namespace cdpm::runtime::testing
