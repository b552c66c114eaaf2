#include "tests/unit/integrators/test_models.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace cdpm::test {

using runtime::CompiledModel;
using runtime::kModelOk;

namespace {

CompiledModel OdeModel(const char* name, std::size_t parameters, std::size_t unknowns) {
  CompiledModel model;
  model.name = name;
  model.parameter_count = parameters;
  model.parameter_storage = parameters;
  model.unknown_count = unknowns;
  for (std::size_t i = 0; i < unknowns; ++i) model.unknown_names.push_back(std::string("y").append(std::to_string(i + 1)));
  return model;
}

// A DAE model whose unknowns are differential where `differential_ids` is 1.
CompiledModel DaeModel(const char* name, std::vector<double> differential_ids, runtime::InitializeFn initialize,
                       runtime::DaeResidualFn residual) {
  CompiledModel model = OdeModel(name, 0, differential_ids.size());
  model.dae = true;
  model.initialize = initialize;
  model.dae_residual = residual;
  model.differential_ids = std::move(differential_ids);
  return model;
}

// ---- x' = -k x
int DecayInit(double* p, double* y, double*, double*, const unsigned char* preset, double*) {
  if (!preset[0]) p[0] = 1.0;
  if (!preset[1]) y[0] = 1.0;
  return kModelOk;
}
int DecayRhs(double, const double* y, const double* p, const double*, double* ydot, double*, double*) {
  ydot[0] = -p[0] * y[0];
  return kModelOk;
}
int DecayJacobian(double, const double*, const double* p, const double*, double* jac, double*) {
  jac[0] = -p[0];
  return kModelOk;
}

// ---- x' = v, v' = -w^2 x
int OscillatorInit(double* p, double* y, double*, double*, const unsigned char* preset, double*) {
  if (!preset[0]) p[0] = 1.0;
  if (!preset[1]) y[0] = 1.0;
  if (!preset[2]) y[1] = 0.0;
  return kModelOk;
}
int OscillatorRhs(double, const double* y, const double* p, const double*, double* ydot, double*, double*) {
  ydot[0] = y[1];
  ydot[1] = -p[0] * p[0] * y[0];
  return kModelOk;
}
int OscillatorJacobian(double, const double*, const double* p, const double*, double* jac, double*) {
  jac[0] = 0;                // d(x')/dx
  jac[1] = -p[0] * p[0];     // d(v')/dx
  jac[2] = 1;                // d(x')/dv
  jac[3] = 0;                // d(v')/dv
  return kModelOk;
}

// ---- ROBER
int RoberInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  y[0] = 1, y[1] = 0, y[2] = 0;
  yp[0] = -0.04, yp[1] = 0.04, yp[2] = 0;
  return kModelOk;
}
int RoberRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
  ydot[2] = 3e7 * y[1] * y[1];
  ydot[1] = -ydot[0] - ydot[2];
  return kModelOk;
}
int RoberJacobian(double, const double* y, const double*, const double*, double* jac, double*) {
  // column-major: jac[row + 3 * column]
  jac[0] = -0.04, jac[1] = 0.04, jac[2] = 0;
  jac[3] = 1e4 * y[2], jac[4] = -1e4 * y[2] - 6e7 * y[1], jac[5] = 6e7 * y[1];
  jac[6] = 1e4 * y[1], jac[7] = -1e4 * y[1], jac[8] = 0;
  return kModelOk;
}
int RoberResidual(double, const double* y, const double* yp, const double*, const double*, double* res, double*,
                  double*) {
  res[0] = yp[0] - (-0.04 * y[0] + 1e4 * y[1] * y[2]);
  res[1] = yp[1] - (0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] * y[1]);
  res[2] = y[0] + y[1] + y[2] - 1;
  return kModelOk;
}
int RoberDaeJacobian(double, const double* y, const double*, const double*, const double*, double cj, double* jac,
                     double*) {
  jac[0] = 0.04 + cj, jac[1] = -0.04, jac[2] = 1;
  jac[3] = -1e4 * y[2], jac[4] = 1e4 * y[2] + 6e7 * y[1] + cj, jac[5] = 1;
  jac[6] = -1e4 * y[1], jac[7] = 1e4 * y[1], jac[8] = 1;
  return kModelOk;
}

// ---- HIRES
int HiresInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  for (int i = 0; i < 8; ++i) y[i] = 0;
  y[0] = 1, y[7] = 0.0057;
  return kModelOk;
}
int HiresRhs(double, const double* y, const double*, const double*, double* f, double*, double*) {
  f[0] = -1.71 * y[0] + 0.43 * y[1] + 8.32 * y[2] + 0.0007;
  f[1] = 1.71 * y[0] - 8.75 * y[1];
  f[2] = -10.03 * y[2] + 0.43 * y[3] + 0.035 * y[4];
  f[3] = 8.32 * y[1] + 1.71 * y[2] - 1.12 * y[3];
  f[4] = -1.745 * y[4] + 0.43 * y[5] + 0.43 * y[6];
  f[5] = -280 * y[5] * y[7] + 0.69 * y[3] + 1.71 * y[4] - 0.43 * y[5] + 0.69 * y[6];
  f[6] = 280 * y[5] * y[7] - 1.81 * y[6];
  f[7] = -f[6];
  return kModelOk;
}
int HiresJacobian(double, const double* y, const double*, const double*, double* jac, double*) {
  for (int i = 0; i < 64; ++i) jac[i] = 0;
  auto at = [jac](int row, int column) -> double& { return jac[row + 8 * column]; };
  at(0, 0) = -1.71, at(0, 1) = 0.43, at(0, 2) = 8.32;
  at(1, 0) = 1.71, at(1, 1) = -8.75;
  at(2, 2) = -10.03, at(2, 3) = 0.43, at(2, 4) = 0.035;
  at(3, 1) = 8.32, at(3, 2) = 1.71, at(3, 3) = -1.12;
  at(4, 4) = -1.745, at(4, 5) = 0.43, at(4, 6) = 0.43;
  at(5, 3) = 0.69, at(5, 4) = 1.71, at(5, 5) = -0.43 - 280 * y[7], at(5, 6) = 0.69, at(5, 7) = -280 * y[5];
  at(6, 5) = 280 * y[7], at(6, 6) = -1.81, at(6, 7) = 280 * y[5];
  at(7, 5) = -280 * y[7], at(7, 6) = 1.81, at(7, 7) = -280 * y[5];
  return kModelOk;
}

// ---- VDPOL, eps = 1e-6
constexpr double kVdpolEps = 1e-6;
int VdpolInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 2, y[1] = 0;
  return kModelOk;
}
int VdpolRhs(double, const double* y, const double*, const double*, double* f, double*, double*) {
  f[0] = y[1];
  f[1] = ((1 - y[0] * y[0]) * y[1] - y[0]) / kVdpolEps;
  return kModelOk;
}
int VdpolJacobian(double, const double* y, const double*, const double*, double* jac, double*) {
  jac[0] = 0, jac[1] = (-2 * y[0] * y[1] - 1) / kVdpolEps;
  jac[2] = 1, jac[3] = (1 - y[0] * y[0]) / kVdpolEps;
  return kModelOk;
}

// ---- Rotary pendulum, p = (g, l, r, m_rod, m_arm, c_rod, c_arm), u = (tau)
int PendulumInit(double* p, double* y, double* yp, double* u, const unsigned char*, double*) {
  p[0] = 9.81, p[1] = 0.3, p[2] = 0.15, p[3] = 0.1, p[4] = 0.2, p[5] = 0.001, p[6] = 0.01;
  y[0] = 0.1, y[1] = 0, y[2] = 0, y[3] = 0;
  for (int i = 0; i < 4; ++i) yp[i] = 0;
  u[0] = 0;
  return kModelOk;
}
double PendulumThetaAccel(const double* y, const double* p, double dphi_ddt) {
  const double g = p[0], l = p[1], r = p[2], m_rod = p[3], c_rod = p[5];
  return 6 / (7 * l) * (g * std::sin(y[0]) - r * dphi_ddt * std::cos(y[0]) - 2 * c_rod / m_rod * y[2]);
}
double PendulumArmAccel(const double* y, const double* p, const double* u, double dtheta_ddt) {
  const double l = p[1], r = p[2], m_rod = p[3], m_arm = p[4], c_arm = p[6];
  return 1 / (r * r * (m_rod + m_arm / 3)) *
         (0.5 * m_rod * r * l * y[2] * y[2] * std::sin(y[0]) - 0.5 * m_rod * r * l * dtheta_ddt * std::cos(y[0]) -
          c_arm * y[3] + u[0]);
}
int PendulumResidual(double, const double* y, const double* yp, const double* p, const double* u, double* res, double*,
                     double*) {
  res[0] = yp[0] - y[2];
  res[1] = yp[1] - y[3];
  res[2] = yp[2] - PendulumThetaAccel(y, p, yp[3]);
  res[3] = yp[3] - PendulumArmAccel(y, p, u, yp[2]);
  return kModelOk;
}
// Both accelerations are affine in each other: a = f1 - c1 b, b = f2 - c2 a.
int PendulumExplicitRhs(double, const double* y, const double* p, const double* u, double* ydot, double*, double*) {
  const double f1 = PendulumThetaAccel(y, p, 0);
  const double c1 = f1 - PendulumThetaAccel(y, p, 1);
  const double f2 = PendulumArmAccel(y, p, u, 0);
  const double c2 = f2 - PendulumArmAccel(y, p, u, 1);
  const double determinant = 1 - c1 * c2;
  ydot[0] = y[2];
  ydot[1] = y[3];
  ydot[2] = (f1 - c1 * f2) / determinant;
  ydot[3] = (f2 - c2 * f1) / determinant;
  return kModelOk;
}

// ---- failures
int FailingInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 1;
  return kModelOk;
}
int NanAfterHalfSecondRhs(double t, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = t < 0.5 ? -y[0] : std::nan("");
  return kModelOk;
}
int LoopFailsAfterHalfSecondRhs(double t, const double* y, const double*, const double*, double* ydot, double*,
                                double*) {
  ydot[0] = -y[0];
  return t < 0.5 ? kModelOk : runtime::kModelLoopSolveFailed;
}
int ZeroInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 0;
  return kModelOk;
}
int JumpRhs(double t, const double*, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = t < 0.503 ? 0 : 1e3;
  return kModelOk;
}
int StiffRelaxationRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = -1e6 * (y[0] - 1);
  return kModelOk;
}
int WrongSignJacobian(double, const double*, const double*, const double*, double* jac, double*) {
  jac[0] = 1e6;
  return kModelOk;
}
int UnsolvableInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  y[0] = 1, y[1] = 0, yp[0] = -1, yp[1] = 0;
  return kModelOk;
}
int UnsolvableResidual(double, const double* y, const double* yp, const double*, const double*, double* res, double*,
                       double*) {
  res[0] = yp[0] + y[0];
  res[1] = y[1] * y[1] + 1;
  return kModelOk;
}

// ---- blow-up, recoverable NaN and the DAE failure cases
int BlowUpRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = y[0] * y[0];
  return kModelOk;
}
int NothingToInitialize(double*, double*, double*, double*, const unsigned char*, double*) { return kModelOk; }
int NoDerivatives(double, const double*, const double*, const double*, double*, double*, double*) { return kModelOk; }
int NoResiduals(double, const double*, const double*, const double*, const double*, double*, double*, double*) {
  return kModelOk;
}
int OverflowingSecondStateInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  y[0] = 0, y[1] = 1e308;
  return kModelOk;
}
int OverflowingSecondStateRhs(double, const double*, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = 0, ydot[1] = 1e308;
  return kModelOk;
}
int OverflowingSecondStateJacobian(double, const double*, const double*, const double*, double* jac, double*) {
  std::fill(jac, jac + 4, 0.0);  // 2 x 2: neither derivative depends on the state
  return kModelOk;
}
int NanOnceInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  nan_once_evaluations = 0;
  y[0] = 1, yp[0] = -1;
  return kModelOk;
}
double NanOnDueEvaluation(double value) { return ++nan_once_evaluations == kNanOnceEvaluation ? std::nan("") : value; }
int NanOnceRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  ydot[0] = NanOnDueEvaluation(-y[0]);
  return kModelOk;
}
int DaeFailureInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  y[0] = 1, y[1] = 0, yp[0] = -1, yp[1] = 0;
  return kModelOk;
}
int SingularAlgebraicResidual(double, const double* y, const double* yp, const double*, const double*, double* res,
                              double*, double*) {
  res[0] = yp[0] + y[0];
  res[1] = y[1] * y[1];
  return kModelOk;
}
int SingularAlgebraicJacobian(double, const double* y, const double*, const double*, const double*, double cj,
                              double* jac, double*) {
  jac[0] = cj + 1, jac[1] = 0;  // column x
  jac[2] = 0, jac[3] = 2 * y[1];  // column z
  return kModelOk;
}
int DecoupledResidual(double t, const double* y, const double* yp, const double*, const double*, double* res, double*,
                      double*) {
  res[0] = yp[0] + y[0] - (t < 0.5 ? 0 : 10);
  res[1] = y[1];
  return kModelOk;
}
int SingularAfterHalfSecondJacobian(double t, const double*, const double*, const double*, const double*, double cj,
                                    double* jac, double*) {
  jac[0] = cj + 1, jac[1] = 0;
  jac[2] = 0, jac[3] = t < 0.5 ? 1 : 0;
  return kModelOk;
}
int DaeNanOnceResidual(double, const double* y, const double* yp, const double*, const double*, double* res, double*,
                       double*) {
  res[0] = NanOnDueEvaluation(yp[0] + y[0]);
  return kModelOk;
}
int NanResidualAfterHalfSecond(double t, const double* y, const double* yp, const double*, const double*, double* res,
                               double*, double*) {
  res[0] = t < 0.5 ? yp[0] + y[0] : std::nan("");
  return kModelOk;
}
int DaeDecayInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  y[0] = 1, yp[0] = -1;
  return kModelOk;
}
int DaeZeroInit(double*, double* y, double* yp, double*, const unsigned char*, double*) {
  y[0] = 0, yp[0] = 0;
  return kModelOk;
}
int DaeJumpResidual(double t, const double*, const double* yp, const double*, const double*, double* res, double*,
                    double*) {
  res[0] = yp[0] - (t < 0.503 ? 0 : 1e3);
  return kModelOk;
}
int DaeStiffRelaxationResidual(double, const double* y, const double* yp, const double*, const double*, double* res,
                               double*, double*) {
  res[0] = yp[0] + 1e6 * (y[0] - 1);
  return kModelOk;
}
int DaeWrongSignJacobian(double, const double*, const double*, const double*, const double*, double cj, double* jac,
                         double*) {
  jac[0] = cj - 1e6;  // the true dF/dx + cj dF/dx' is cj + 1e6
  return kModelOk;
}

// ---- heat equation
constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t n = kHeatPoints;
int HeatInit(double*, double* y, double*, double*, const unsigned char*, double*) {
  for (std::size_t i = 0; i < n; ++i) y[i] = std::sin(kPi * static_cast<double>(i + 1) / static_cast<double>(n + 1));
  return kModelOk;
}
int HeatRhs(double, const double* y, const double*, const double*, double* ydot, double*, double*) {
  const double scale = static_cast<double>((n + 1) * (n + 1));
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? y[i - 1] : 0.0;
    const double right = i + 1 < n ? y[i + 1] : 0.0;
    ydot[i] = scale * (left - 2 * y[i] + right);
  }
  return kModelOk;
}
// Column j holds rows j-1, j, j+1 (where they exist), in that order.
int HeatSparseJacobian(double, const double*, const double*, const double*, double* values, double*) {
  ++heat_sparse_jacobian_calls;
  const double scale = static_cast<double>((n + 1) * (n + 1));
  std::size_t k = 0;
  for (std::size_t column = 0; column < n; ++column) {
    if (column > 0) values[k++] = scale;
    values[k++] = -2 * scale;
    if (column + 1 < n) values[k++] = scale;
  }
  return kModelOk;
}

CompiledModel PendulumBase(const char* name) {
  CompiledModel model = OdeModel(name, 7, 4);
  model.input_count = 1;
  model.unknown_names = {"theta", "phi", "dtheta", "dphi"};
  model.initialize = PendulumInit;
  return model;
}

}  // namespace

CompiledModel DecayModel() {
  CompiledModel model = OdeModel("Decay", 1, 1);
  model.initialize = DecayInit;
  model.ode_rhs = DecayRhs;
  model.ode_jacobian = DecayJacobian;
  return model;
}

CompiledModel OscillatorModel() {
  CompiledModel model = OdeModel("Oscillator", 1, 2);
  model.initialize = OscillatorInit;
  model.ode_rhs = OscillatorRhs;
  model.ode_jacobian = OscillatorJacobian;
  return model;
}

CompiledModel RoberModel() {
  CompiledModel model = OdeModel("Rober", 0, 3);
  model.initialize = RoberInit;
  model.ode_rhs = RoberRhs;
  model.ode_jacobian = RoberJacobian;
  return model;
}

CompiledModel HiresModel() {
  CompiledModel model = OdeModel("Hires", 0, 8);
  model.initialize = HiresInit;
  model.ode_rhs = HiresRhs;
  model.ode_jacobian = HiresJacobian;
  return model;
}

CompiledModel VdpolModel() {
  CompiledModel model = OdeModel("Vdpol", 0, 2);
  model.initialize = VdpolInit;
  model.ode_rhs = VdpolRhs;
  model.ode_jacobian = VdpolJacobian;
  return model;
}

CompiledModel RoberDaeModel() {
  CompiledModel model = DaeModel("RoberDae", {1, 1, 0}, RoberInit, RoberResidual);
  model.dae_jacobian = RoberDaeJacobian;
  return model;
}

CompiledModel PendulumResidualModel() {
  CompiledModel model = PendulumBase("PendulumResidual");
  model.dae = true;
  model.dae_residual = PendulumResidual;
  model.differential_ids = {1, 1, 1, 1};
  return model;
}

CompiledModel NanAfterHalfSecondModel() {
  CompiledModel model = OdeModel("NanAfterHalfSecond", 0, 1);
  model.unknown_names = {"x"};
  model.initialize = FailingInit;
  model.ode_rhs = NanAfterHalfSecondRhs;
  return model;
}

CompiledModel LoopFailsAfterHalfSecondModel() {
  CompiledModel model = OdeModel("LoopFailsAfterHalfSecond", 0, 1);
  model.initialize = FailingInit;
  model.ode_rhs = LoopFailsAfterHalfSecondRhs;
  return model;
}

CompiledModel WrongJacobianModel() {
  CompiledModel model = OdeModel("WrongJacobian", 0, 1);
  model.initialize = ZeroInit;
  model.ode_rhs = StiffRelaxationRhs;
  model.ode_jacobian = WrongSignJacobian;
  return model;
}

CompiledModel JumpModel() {
  CompiledModel model = OdeModel("Jump", 0, 1);
  model.initialize = ZeroInit;
  model.ode_rhs = JumpRhs;
  return model;
}

CompiledModel UnsolvableAlgebraicModel() {
  CompiledModel model = DaeModel("UnsolvableAlgebraic", {1, 0}, UnsolvableInit, UnsolvableResidual);
  return model;
}

CompiledModel BlowUpModel() {
  CompiledModel model = OdeModel("BlowUp", 0, 1);
  model.unknown_names = {"x"};
  model.initialize = FailingInit;
  model.ode_rhs = BlowUpRhs;
  return model;
}

CompiledModel OutputsOnlyModel() {
  CompiledModel model = OdeModel("OutputsOnly", 0, 0);
  model.initialize = NothingToInitialize;
  model.ode_rhs = NoDerivatives;
  return model;
}

CompiledModel OutputsOnlyDaeModel() { return DaeModel("OutputsOnlyDae", {}, NothingToInitialize, NoResiduals); }

CompiledModel OverflowingSecondStateModel() {
  CompiledModel model = OdeModel("OverflowingSecondState", 0, 2);
  model.unknown_names = {"calm", "runaway"};
  model.initialize = OverflowingSecondStateInit;
  model.ode_rhs = OverflowingSecondStateRhs;
  model.ode_jacobian = OverflowingSecondStateJacobian;
  return model;
}

int nan_once_evaluations = 0;

CompiledModel NanOnceModel() {
  CompiledModel model = OdeModel("NanOnce", 0, 1);
  model.unknown_names = {"x"};
  model.initialize = NanOnceInit;
  model.ode_rhs = NanOnceRhs;
  return model;
}

CompiledModel SingularAlgebraicModel() {
  CompiledModel model = DaeModel("SingularAlgebraic", {1, 0}, DaeFailureInit, SingularAlgebraicResidual);
  model.unknown_names = {"x", "z"};
  model.dae_jacobian = SingularAlgebraicJacobian;
  return model;
}

CompiledModel SingularAfterHalfSecondModel() {
  CompiledModel model = DaeModel("SingularAfterHalfSecond", {1, 0}, DaeFailureInit, DecoupledResidual);
  model.unknown_names = {"x", "z"};
  model.dae_jacobian = SingularAfterHalfSecondJacobian;
  return model;
}

CompiledModel DaeNanOnceModel() {
  CompiledModel model = DaeModel("DaeNanOnce", {1}, NanOnceInit, DaeNanOnceResidual);
  model.unknown_names = {"x"};
  return model;
}

CompiledModel NanResidualAfterHalfSecondModel() {
  CompiledModel model = DaeModel("NanResidualAfterHalfSecond", {1}, DaeDecayInit, NanResidualAfterHalfSecond);
  model.unknown_names = {"x"};
  return model;
}

CompiledModel DaeJumpModel() {
  CompiledModel model = DaeModel("DaeJump", {1}, DaeZeroInit, DaeJumpResidual);
  return model;
}

CompiledModel DaeWrongJacobianModel() {
  CompiledModel model = DaeModel("DaeWrongJacobian", {1}, DaeZeroInit, DaeStiffRelaxationResidual);
  model.dae_jacobian = DaeWrongSignJacobian;
  return model;
}

int heat_sparse_jacobian_calls = 0;

CompiledModel HeatEquationModel() {
  CompiledModel model = OdeModel("HeatEquation", 0, n);
  model.initialize = HeatInit;
  model.ode_rhs = HeatRhs;
  model.ode_sparse_jacobian = HeatSparseJacobian;
  model.jacobian_pattern.column_starts.push_back(0);
  for (std::size_t column = 0; column < n; ++column) {
    if (column > 0) model.jacobian_pattern.row_indices.push_back(static_cast<std::int64_t>(column - 1));
    model.jacobian_pattern.row_indices.push_back(static_cast<std::int64_t>(column));
    if (column + 1 < n) model.jacobian_pattern.row_indices.push_back(static_cast<std::int64_t>(column + 1));
    model.jacobian_pattern.column_starts.push_back(static_cast<std::int64_t>(model.jacobian_pattern.nonzeros()));
  }
  return model;
}

CompiledModel PendulumExplicitModel() {
  CompiledModel model = PendulumBase("PendulumExplicit");
  model.ode_rhs = PendulumExplicitRhs;
  return model;
}

}  // namespace cdpm::test
