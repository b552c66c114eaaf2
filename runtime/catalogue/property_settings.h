#pragma once

// Setting CDPSim properties by name, as `--set Name=Value`, an application's
// integrator block and the semantic checker do. Each function returns the
// error message, lower-case and without a final period, or nothing on success.

#include <optional>
#include <string>
#include <string_view>

#include "runtime/catalogue/algorithm_info.h"

namespace cdpm::runtime {

// CDPSim's properties with their defaults (see docs/solvers.md).
struct Properties {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double min_time_step = 0;  // 0: the solver's own default
  double max_time_step = 0;  // 0: the SimulatorManager's maximum
  int max_order = 0;         // 0, or above the method's maximum: the maximum
  long max_num_steps = 500;
  bool stability_limit_detection = false;
};

// Checks a value against the property's range (tolerances > 0, MaxOrder an
// integer >= 0, MaxNumSteps an integer > 0, StabilityLimitDetection 0 or 1, ...).
std::optional<std::string> CheckPropertyValue(PropertyId id, double value);

// The error for setting `property_name` on an algorithm that lacks it; it
// names the properties the algorithm has.
std::string MissingPropertyMessage(const AlgorithmInfo& info, std::string_view property_name);

// Looks the property up, checks that `info` accepts it and that the value is
// in range, then stores it in `properties`.
std::optional<std::string> ApplyProperty(const AlgorithmInfo& info, std::string_view property_name, double value,
                                         Properties& properties);

// Every property the algorithm accepts, comma-separated ("none" if it has none).
std::string PropertyList(const AlgorithmInfo& info);

}  // namespace cdpm::runtime
