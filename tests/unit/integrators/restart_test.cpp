// IntegrationBase::Restart: every algorithm continues from a y changed between
// sync steps, as dynamic state selection and events change it.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "runtime/integrators/integration_base.h"
#include "tests/unit/integrators/test_models.h"

namespace {

using namespace cdpm;

constexpr double kTimeStep = 0.01;

runtime::Properties TightTolerances() {
  runtime::Properties properties;
  properties.relative_tolerance = 1e-9;
  properties.absolute_tolerance = 1e-11;
  return properties;
}

// Advances in sync steps of kTimeStep from `from` to `to`.
runtime::Status AdvanceTo(runtime::IntegrationBase& algorithm, double from, double to) {
  const auto steps = static_cast<int>(std::lround((to - from) / kTimeStep));
  for (int step = 1; step <= steps; ++step) {
    runtime::AdvanceReport report;
    const double t_end = step == steps ? to : from + step * kTimeStep;
    runtime::Status status = algorithm.Advance(t_end, false, report);
    if (!status.ok()) return status;
  }
  return runtime::Status::Ok();
}

class OdeRestart : public ::testing::TestWithParam<const char*> {};

// x' = -x from x(0) = 1 to t = 1, then x is set to 5 at t = 1: x(2) = 5/e.
// An algorithm that kept its old history (CVODE's, a dense-output step taken
// beyond t = 1) would continue the old solution, near 1/e^2.
TEST_P(OdeRestart, ContinuesFromTheNewState) {
  const runtime::CompiledModel model = test::DecayModel();
  runtime::ModelInstance component(model);
  component.p = {1.0};
  component.y = {1.0};
  std::unique_ptr<runtime::IntegrationBase> algorithm = runtime::AlgorithmRegistry::Instance().Create(GetParam());
  ASSERT_NE(algorithm, nullptr);
  ASSERT_TRUE(algorithm->Initialize(component, 0, TightTolerances(), {kTimeStep, kTimeStep}).ok());
  ASSERT_TRUE(AdvanceTo(*algorithm, 0, 1).ok());
  component.y[0] = 5;
  const runtime::Status restarted = algorithm->Restart(1);
  ASSERT_TRUE(restarted.ok()) << restarted.failure().reason;
  const runtime::Status advanced = AdvanceTo(*algorithm, 1, 2);
  ASSERT_TRUE(advanced.ok()) << advanced.failure().reason;
  // The fixed-step methods' global errors at h = 0.01 over one time unit:
  // Euler's about h/2 of the solution, Heun's about h^2/6.
  const std::string name = GetParam();
  const double tolerance = name == "Euler" ? 1e-2 : name == "Heun" ? 1e-4 : 1e-6;
  EXPECT_NEAR(component.y[0], 5 * std::exp(-1.0), tolerance * 5 * std::exp(-1.0));
}

TEST_P(OdeRestart, BeforeInitializeFails) {
  std::unique_ptr<runtime::IntegrationBase> algorithm = runtime::AlgorithmRegistry::Instance().Create(GetParam());
  ASSERT_NE(algorithm, nullptr);
  EXPECT_FALSE(algorithm->Restart(1).ok());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, OdeRestart,
                         ::testing::Values("Euler", "Heun", "RungeKutta4", "BulirschStoer", "CashKarp",
                                           "DormandPrince", "Fehlberg78", "Rosenbrock4", "CvodeAdams", "CvodeBDF"),
                         [](const auto& info) { return std::string(info.param); });

// x' + x = 0 and z = 2 x: x differential, z algebraic.
int TwiceDecayInitialize(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 1;
  y[1] = 2;
  return runtime::kModelOk;
}

int TwiceDecayResidual(double, const double* y, const double* yp, const double*, const double*, double* res, double*,
                       double*) {
  res[0] = yp[0] + y[0];
  res[1] = y[1] - 2 * y[0];
  return runtime::kModelOk;
}

// IDA restarts from the new differential unknown and makes the algebraic one
// and the derivatives consistent with it, as at its start.
TEST(IdaRestart, ContinuesFromTheNewStateMadeConsistent) {
  runtime::CompiledModel model;
  model.name = "TwiceDecay";
  model.dae = true;
  model.unknown_count = 2;
  model.unknown_names = {"x", "z"};
  model.differential_ids = {1, 0};
  model.initialize = TwiceDecayInitialize;
  model.dae_residual = TwiceDecayResidual;
  runtime::ModelInstance component(model);
  component.Initialize(nullptr);
  std::unique_ptr<runtime::IntegrationBase> ida = runtime::AlgorithmRegistry::Instance().Create("IDA");
  ASSERT_TRUE(ida->Initialize(component, 0, TightTolerances(), {kTimeStep, kTimeStep}).ok());
  ASSERT_TRUE(AdvanceTo(*ida, 0, 1).ok());
  EXPECT_NEAR(component.y[0], std::exp(-1.0), 1e-7);

  component.y = {5, 0};  // z no longer consistent
  component.yp = {0, 0};
  const runtime::Status restarted = ida->Restart(1);
  ASSERT_TRUE(restarted.ok()) << restarted.failure().reason;
  EXPECT_NEAR(component.y[1], 10, 1e-8);
  EXPECT_NEAR(component.yp[0], -5, 1e-6);
  ASSERT_TRUE(AdvanceTo(*ida, 1, 2).ok());
  EXPECT_NEAR(component.y[0], 5 * std::exp(-1.0), 5e-7);
  EXPECT_NEAR(component.y[1], 2 * component.y[0], 1e-8);
}

TEST(IdaRestart, BeforeInitializeFails) {
  EXPECT_FALSE(runtime::AlgorithmRegistry::Instance().Create("IDA")->Restart(1).ok());
}

}  // namespace
