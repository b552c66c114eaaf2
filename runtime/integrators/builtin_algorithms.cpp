#include "runtime/integrators/builtin_algorithms.h"

namespace cdpm::runtime {

namespace {

using enum PropertyId;

const std::vector<PropertyId> kOdeintAdaptiveProperties = {RelativeTolerance, AbsoluteTolerance, MaxTimeStep};
const std::vector<PropertyId> kSundialsProperties = {RelativeTolerance, AbsoluteTolerance, MinTimeStep,
                                                     MaxTimeStep,       MaxOrder,          MaxNumSteps};
const std::vector<PropertyId> kCvodeBdfProperties = {RelativeTolerance, AbsoluteTolerance, MinTimeStep, MaxTimeStep,
                                                     MaxOrder,          MaxNumSteps,       StabilityLimitDetection};

struct Capabilities {
  int min_order;
  int max_order;
  bool implicit;
  bool internal_state;
  bool dense_output;
  bool error_estimation;
  int error_estimate_order;
  bool uses_jacobian;
};

AlgorithmInfo MakeInfo(std::string name, std::string library, AlgorithmKind kind, Capabilities capabilities,
                       std::string cpu_usage, std::string usage, std::vector<PropertyId> properties) {
  AlgorithmInfo info;
  info.name = std::move(name);
  info.library = std::move(library);
  info.kind = kind;
  info.min_order = capabilities.min_order;
  info.max_order = capabilities.max_order;
  info.implicit = capabilities.implicit;
  info.internal_state = capabilities.internal_state;
  info.dense_output = capabilities.dense_output;
  info.error_estimation = capabilities.error_estimation;
  info.error_estimate_order = capabilities.error_estimate_order;
  info.uses_jacobian = capabilities.uses_jacobian;
  info.cpu_usage = std::move(cpu_usage);
  info.usage = std::move(usage);
  info.properties = std::move(properties);
  return info;
}

// The dense matrices an implicit algorithm allocates (see AlgorithmInfo).
AlgorithmInfo WithDenseMatrices(AlgorithmInfo info, int dense_matrices, bool sparse_linear_solver) {
  info.dense_matrices = dense_matrices;
  info.sparse_linear_solver = sparse_linear_solver;
  return info;
}

// Rosenbrock4: the model's Jacobian, odeint's iteration matrix factored in
// place, and the temporary uBLAS makes when it adds the identity to it.
constexpr int kRosenbrock4DenseMatrices = 3;
// CVODE: the iteration matrix and the saved Jacobian it reuses between setups.
constexpr int kCvodeDenseMatrices = 2;
// IDA: the iteration matrix only.
constexpr int kIdaDenseMatrices = 1;

}  // namespace

const AlgorithmInfo& EulerInfo() {
  static const AlgorithmInfo info =
      MakeInfo("Euler", "cdpm", AlgorithmKind::Ode, {1, 1, false, false, false, false, 0, false}, "Very low",
               "Useful for testing, very simple but not accurate for most purposes.", {});
  return info;
}

const AlgorithmInfo& HeunInfo() {
  static const AlgorithmInfo info =
      MakeInfo("Heun", "cdpm", AlgorithmKind::Ode, {2, 2, false, false, false, false, 0, false}, "Low",
               "Improved Euler; a good step up from the simplest method.", {});
  return info;
}

const AlgorithmInfo& RungeKutta4Info() {
  static const AlgorithmInfo info =
      MakeInfo("RungeKutta4", "cdpm", AlgorithmKind::Ode, {4, 4, false, false, false, false, 0, false}, "Moderate",
               "The default in CDPSim; a good trade-off between speed and accuracy.", {});
  return info;
}

const AlgorithmInfo& BulirschStoerInfo() {
  static const AlgorithmInfo info =
      MakeInfo("BulirschStoer", "Boost.Odeint", AlgorithmKind::Ode, {1, 16, false, false, true, true, 0, false},
               "High", "Very good if high precision is required.", kOdeintAdaptiveProperties);
  return info;
}

const AlgorithmInfo& CashKarpInfo() {
  static const AlgorithmInfo info =
      MakeInfo("CashKarp", "Boost.Odeint", AlgorithmKind::Ode, {5, 5, false, false, false, true, 4, false},
               "Moderate", "Non-stiff systems; good balance of accuracy and performance.", kOdeintAdaptiveProperties);
  return info;
}

const AlgorithmInfo& DormandPrinceInfo() {
  static const AlgorithmInfo info = MakeInfo(
      "DormandPrince", "Boost.Odeint", AlgorithmKind::Ode, {5, 5, false, true, true, true, 4, false}, "Moderate",
      "Non-stiff systems; widely used due to effective error control and moderate overhead.",
      kOdeintAdaptiveProperties);
  return info;
}

const AlgorithmInfo& Fehlberg78Info() {
  static const AlgorithmInfo info = MakeInfo(
      "Fehlberg78", "Boost.Odeint", AlgorithmKind::Ode, {8, 8, false, false, false, true, 7, false}, "Very high",
      "Non-stiff, smooth models; more computational effort per step but can reduce total steps needed for "
      "high-accuracy solutions; ideal when very high accuracy is essential.",
      kOdeintAdaptiveProperties);
  return info;
}

const AlgorithmInfo& Rosenbrock4Info() {
  static const AlgorithmInfo info = WithDenseMatrices(
      MakeInfo(
          "Rosenbrock4", "Boost.Odeint", AlgorithmKind::Ode, {4, 4, true, false, true, true, 0, true}, "Very high",
          "Good for stiff problems; more expensive per step due to Jacobian evaluations but stable for stiff problems.",
          kOdeintAdaptiveProperties),
      kRosenbrock4DenseMatrices, false);
  return info;
}

const AlgorithmInfo& CvodeAdamsInfo() {
  static const AlgorithmInfo info = WithDenseMatrices(
      MakeInfo("CvodeAdams", "SUNDIALS", AlgorithmKind::Ode, {1, 12, true, true, true, true, 0, true}, "Moderate",
               "Non-stiff ODEs; variable order and adaptive steps for efficient integration.", kSundialsProperties),
      kCvodeDenseMatrices, true);
  return info;
}

const AlgorithmInfo& CvodeBdfInfo() {
  static const AlgorithmInfo info = WithDenseMatrices(
      MakeInfo("CvodeBDF", "SUNDIALS", AlgorithmKind::Ode, {1, 5, true, true, true, true, 0, true}, "Moderate",
               "Stiff ODEs; robustness and adaptive order make it suitable for difficult problems.",
               kCvodeBdfProperties),
      kCvodeDenseMatrices, true);
  return info;
}

const AlgorithmInfo& IdaInfo() {
  static const AlgorithmInfo info = WithDenseMatrices(
      MakeInfo("IDA", "SUNDIALS", AlgorithmKind::Dae, {1, 5, true, true, true, true, 0, true}, "Moderate",
               "Problems where ODE solvers fail due to algebraic loops or other constraints.", kSundialsProperties),
      kIdaDenseMatrices, true);
  return info;
}

void RegisterBuiltinAlgorithms(AlgorithmRegistry& registry) {
  registry.Register(EulerInfo(), MakeEuler);
  registry.Register(HeunInfo(), MakeHeun);
  registry.Register(RungeKutta4Info(), MakeRungeKutta4);
  registry.Register(BulirschStoerInfo(), MakeBulirschStoer);
  registry.Register(CashKarpInfo(), MakeCashKarp);
  registry.Register(DormandPrinceInfo(), MakeDormandPrince);
  registry.Register(Fehlberg78Info(), MakeFehlberg78);
  registry.Register(Rosenbrock4Info(), MakeRosenbrock4);
  registry.Register(CvodeAdamsInfo(), MakeCvodeAdams);
  registry.Register(CvodeBdfInfo(), MakeCvodeBdf);
  registry.Register(IdaInfo(), MakeIda);
}

}  // namespace cdpm::runtime
