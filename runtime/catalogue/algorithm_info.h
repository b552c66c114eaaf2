#pragma once

// What an integration algorithm declares about itself. `cdpm solvers`, the
// property checks and the SimulatorManager all read this; none switch on names.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cdpm::runtime {

enum class AlgorithmKind : std::uint8_t { Ode, Dae };

enum class PropertyId : std::uint8_t {
  RelativeTolerance, AbsoluteTolerance, MinTimeStep, MaxTimeStep, MaxOrder, MaxNumSteps, StabilityLimitDetection,
};

std::string_view PropertyName(PropertyId id);
std::optional<PropertyId> FindProperty(std::string_view name);  // exact CDPSim spelling

struct AlgorithmInfo {
  std::string name;      // canonical, such as "DormandPrince"
  std::string library;   // "cdpm", "Boost.Odeint", "SUNDIALS" or a user's
  AlgorithmKind kind = AlgorithmKind::Ode;
  int min_order = 1;
  int max_order = 1;     // equal to min_order for a fixed-order method
  bool implicit = false;
  bool internal_state = false;
  bool dense_output = false;
  bool error_estimation = false;
  int error_estimate_order = 0;  // 0 when adaptive order or no estimate
  bool uses_jacobian = false;
  // The n x n matrices of doubles it allocates for n unknowns (Jacobian, LU
  // factors, copies), 0 for none; replaced by a sparse one for a large sparse
  // model when sparse_linear_solver (see linear_algebra_memory.h).
  int dense_matrices = 0;
  bool sparse_linear_solver = false;
  std::string cpu_usage;
  std::string usage;
  std::vector<PropertyId> properties;

  bool Accepts(PropertyId id) const;
  std::string OrderText() const;  // "4" or "Variable (1-5)"
};

}  // namespace cdpm::runtime
