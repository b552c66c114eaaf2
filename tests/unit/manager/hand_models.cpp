#include "tests/unit/manager/hand_models.h"

#include <unistd.h>

namespace cdpm::runtime::testing {

namespace {

using Source = ResultColumn::Source;

int InitializeNothing(double*, double*, double*, double*, const unsigned char*, double*) { return kModelOk; }

int RampRhs(double, const double*, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = 1;
  return kModelOk;
}

int IntegratorRhs(double, const double* y, const double*, const double* u, double* ydot, double* out, double*) {
  ydot[0] = u[0];
  out[0] = 2 * y[0];
  return kModelOk;
}

int DecayInitialize(double* p, double* y, double*, double*, const unsigned char* preset, double*) {
  if (preset[0] == 0) p[0] = 1;
  if (preset[1] == 0) p[1] = 2;
  if (preset[2] == 0) y[0] = p[1];
  return kModelOk;
}

int DecayRhs(double, const double* y, const double* p, const double*, double* ydot, double*, double*) {
  ydot[0] = -p[0] * y[0];
  return kModelOk;
}

int BlowUpInitialize(double*, double* y, double*, double*, const unsigned char* preset, double*) {
  if (preset[0] == 0) y[0] = 1;
  return kModelOk;
}

int BlowUpRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = y[0] * y[0];
  return kModelOk;
}

int SlowRampRhs(double t, const double* y, const double* p, const double* u, double* ydot, double* out,
                double* work) {
  usleep(kSlowRampDelayMicroseconds);
  return RampRhs(t, y, p, u, ydot, out, work);
}

int NoDerivatives(double, const double*, const double*, const double*, double*, double*, double*) { return kModelOk; }

std::shared_ptr<CompiledModel> Ode(std::string name, std::vector<std::string> states, OdeRhsFn rhs) {
  auto model = std::make_shared<CompiledModel>();
  model->name = std::move(name);
  model->unknown_count = states.size();
  for (std::uint32_t i = 0; i < states.size(); ++i) model->columns.push_back({Source::Unknown, i, states[i]});
  model->unknown_names = std::move(states);
  model->initialize = InitializeNothing;
  model->ode_rhs = rhs;
  return model;
}

}  // namespace

std::shared_ptr<const CompiledModel> Ramp() { return Ode("Ramp", {"x"}, RampRhs); }

std::shared_ptr<const CompiledModel> Integrator() {
  auto model = Ode("Integrator", {"y"}, IntegratorRhs);
  model->input_count = 1;
  model->input_names = {"u"};
  model->output_count = 1;
  model->output_names = {"twice_y"};
  model->columns.push_back({Source::Output, 0, "twice_y"});
  return model;
}

std::shared_ptr<const CompiledModel> Decay() {
  auto model = Ode("Decay", {"x"}, DecayRhs);
  model->parameter_count = model->parameter_storage = 2;
  model->parameter_names = {"k", "x0"};
  model->initialize = DecayInitialize;
  return model;
}

std::shared_ptr<const CompiledModel> Stateless() { return Ode("Stateless", {}, NoDerivatives); }

std::shared_ptr<const CompiledModel> BlowUp() {
  auto model = Ode("BlowUp", {"x"}, BlowUpRhs);
  model->initialize = BlowUpInitialize;
  return model;
}

std::shared_ptr<const CompiledModel> SlowRamp() { return Ode("SlowRamp", {"x"}, SlowRampRhs); }

ComponentSetup Component(std::string name, std::shared_ptr<const CompiledModel> model, std::string algorithm) {
  ComponentSetup setup;
  setup.name = std::move(name);
  setup.model = std::move(model);
  setup.algorithm = AlgorithmCatalogue::Instance().Find(algorithm);
  return setup;
}

ManagerSettings Timing(double time_step, double fs, double stop_time, double output_step) {
  ManagerSettings settings;
  settings.timing = {time_step, fs, stop_time, output_step};
  return settings;
}

}  // namespace cdpm::runtime::testing
