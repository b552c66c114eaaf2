#include "runtime/catalogue/algorithm_info.h"

#include <algorithm>
#include <array>
#include <string>

namespace cdpm::runtime {

namespace {

constexpr std::array<std::string_view, 7> kPropertyNames = {
    "RelativeTolerance", "AbsoluteTolerance", "MinTimeStep", "MaxTimeStep",
    "MaxOrder",          "MaxNumSteps",       "StabilityLimitDetection",
};

}  // namespace

std::string_view PropertyName(PropertyId id) { return kPropertyNames[static_cast<std::size_t>(id)]; }

std::optional<PropertyId> FindProperty(std::string_view name) {
  for (std::size_t i = 0; i < kPropertyNames.size(); ++i) {
    if (kPropertyNames[i] == name) return static_cast<PropertyId>(i);
  }
  return std::nullopt;
}

bool AlgorithmInfo::Accepts(PropertyId id) const {
  return std::find(properties.begin(), properties.end(), id) != properties.end();
}

std::string AlgorithmInfo::OrderText() const {
  if (min_order == max_order) return std::to_string(min_order);
  return "Variable (" + std::to_string(min_order) + "-" + std::to_string(max_order) + ")";
}

}  // namespace cdpm::runtime
