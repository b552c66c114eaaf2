#include "tests/unit/integrators/event_models.h"

#include <string>

namespace cdpm::test {

using runtime::CompiledModel;
using runtime::kModelOk;
using runtime::ZeroCrossing;

namespace {

// The residual form of an ODE right-hand side with N unknowns: res = y' - f.
template <cdpm_ode_rhs_fn* Rhs, std::size_t N>
int ResidualOf(double t, const double* y, const double* yp, const double* p, const double* u, double* res, double* out,
               double* work) {
  if (int status = Rhs(t, y, p, u, res, out, work)) return status;
  for (std::size_t i = 0; i < N; ++i) res[i] = yp[i] - res[i];
  return kModelOk;
}

// One unknown per name, one parameter slot, the memory in u[0] and g in out[0].
template <cdpm_ode_rhs_fn* Rhs, std::size_t N>
CompiledModel EventModel(const char* name, Form form, std::vector<std::string> unknowns, runtime::InitializeFn initialize,
                         bool strict, const char* text) {
  CompiledModel model;
  model.name = name;
  model.parameter_count = 1;
  model.parameter_storage = 1;
  model.unknown_count = N;
  model.unknown_names = std::move(unknowns);
  model.input_count = 1;
  model.input_names = {"$memory0"};
  model.output_count = 1;
  model.output_names = {"$crossing0"};
  model.initialize = initialize;
  if (form == Form::Ode) {
    model.ode_rhs = Rhs;
  } else {
    model.dae = true;
    model.dae_residual = ResidualOf<Rhs, N>;
    model.differential_ids.assign(N, 1.0);
  }
  ZeroCrossing crossing;
  crossing.function_output = 0;
  crossing.memory_input = 0;
  crossing.strict = strict;
  crossing.text = text;
  model.crossings.push_back(crossing);
  return model;
}

// ---- the falling ball
int BallInit(double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
  p[0] = kGravity;
  y[0] = 1, y[1] = 0;
  yp[0] = 0, yp[1] = -kGravity;
  u[0] = 0;
  return kModelOk;
}
int BallRhs(double, const double* y, const double* p, const double*, double* ydot, double* out, double*) {
  ydot[0] = y[1];
  ydot[1] = -p[0];
  out[0] = -y[0];
  return kModelOk;
}

// ---- x' = -x
int DecayInit(double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
  p[0] = 0.5;
  y[0] = 1;
  yp[0] = -1;
  u[0] = 0;
  return kModelOk;
}
int DecayRhs(double, const double* y, const double* p, const double*, double* ydot, double* out, double*) {
  ydot[0] = -y[0];
  out[0] = p[0] - y[0];
  return kModelOk;
}

// ---- x' = 1
int LinearInit(double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
  p[0] = 0.5;
  y[0] = 0;
  yp[0] = 1;
  u[0] = 0;
  return kModelOk;
}
int LinearRhs(double, const double* y, const double* p, const double*, double* ydot, double* out, double*) {
  ydot[0] = 1;
  out[0] = y[0] - p[0];
  return kModelOk;
}

// ---- x = sin t
int SineInit(double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
  p[0] = 0.99;
  y[0] = 0, y[1] = 1;
  yp[0] = 1, yp[1] = 0;
  u[0] = 0;
  return kModelOk;
}
int SineRhs(double, const double* y, const double* p, const double*, double* ydot, double* out, double*) {
  ydot[0] = y[1];
  ydot[1] = -y[0];
  out[0] = y[0] - p[0];
  return kModelOk;
}

}  // namespace

CompiledModel FallingBallModel(Form form) {
  return EventModel<BallRhs, 2>("FallingBall", form, {"h", "v"}, BallInit, true, "h < 0");
}

CompiledModel DecayCrossingModel(Form form) {
  return EventModel<DecayRhs, 1>("DecayCrossing", form, {"x"}, DecayInit, true, "x < 0.5");
}

CompiledModel LinearCrossingModel(Form form, bool strict) {
  return EventModel<LinearRhs, 1>("LinearCrossing", form, {"x"}, LinearInit, strict, strict ? "x > c" : "x >= c");
}

CompiledModel SineCrossingModel(Form form) {
  return EventModel<SineRhs, 2>("SineCrossing", form, {"x", "v"}, SineInit, true, "x > c");
}

}  // namespace cdpm::test
