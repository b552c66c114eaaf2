#include "runtime/catalogue/property_settings.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace cdpm::runtime {

namespace {

bool IsInteger(double value) { return std::isfinite(value) && std::floor(value) == value; }

// Built by size rather than operator+, which GCC 12 misreports under -Wrestrict at -O2.
std::string Quoted(std::string_view text) {
  std::string quoted(text.size() + 2, '\'');
  text.copy(quoted.data() + 1, text.size());
  return quoted;
}

std::string ValueText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

std::optional<std::string> CheckPropertyValue(PropertyId id, double value) {
  const std::string name = Quoted(PropertyName(id));
  if (!std::isfinite(value)) return name + " must be a finite number";
  switch (id) {
    case PropertyId::RelativeTolerance:
    case PropertyId::AbsoluteTolerance:
      if (value <= 0) return name + " must be greater than 0, not " + ValueText(value);
      return std::nullopt;
    case PropertyId::MinTimeStep:
    case PropertyId::MaxTimeStep:
      if (value < 0) return name + " must be 0 or greater (0 selects the default), not " + ValueText(value);
      return std::nullopt;
    case PropertyId::MaxOrder:
      if (!IsInteger(value) || value < 0 || value > std::numeric_limits<int>::max()) {
        return name + " must be a whole number 0 or greater (0 selects the method's maximum), not " + ValueText(value);
      }
      return std::nullopt;
    case PropertyId::MaxNumSteps:
      if (!IsInteger(value) || value <= 0 || value > static_cast<double>(std::numeric_limits<long>::max() / 2)) {
        return name + " must be a whole number greater than 0, not " + ValueText(value);
      }
      return std::nullopt;
    case PropertyId::StabilityLimitDetection:
      if (value != 0 && value != 1) return name + " must be 0 (false) or 1 (true), not " + ValueText(value);
      return std::nullopt;
  }
  return name + " is not a known property";
}

std::string PropertyList(const AlgorithmInfo& info) {
  if (info.properties.empty()) return "none";
  std::string list;
  for (PropertyId id : info.properties) {
    if (!list.empty()) list += ", ";
    list += PropertyName(id);
  }
  return list;
}

std::string MissingPropertyMessage(const AlgorithmInfo& info, std::string_view property_name) {
  std::string message = "algorithm " + Quoted(info.name) + " has no property " + Quoted(property_name);
  if (info.properties.empty()) return message + "; it has no settable properties";
  return message + "; its properties are " + PropertyList(info);
}

std::optional<std::string> ApplyProperty(const AlgorithmInfo& info, std::string_view property_name, double value,
                                         Properties& properties) {
  const std::optional<PropertyId> id = FindProperty(property_name);
  if (!id || !info.Accepts(*id)) return MissingPropertyMessage(info, property_name);
  if (std::optional<std::string> error = CheckPropertyValue(*id, value)) return error;
  switch (*id) {
    case PropertyId::RelativeTolerance: properties.relative_tolerance = value; break;
    case PropertyId::AbsoluteTolerance: properties.absolute_tolerance = value; break;
    case PropertyId::MinTimeStep: properties.min_time_step = value; break;
    case PropertyId::MaxTimeStep: properties.max_time_step = value; break;
    case PropertyId::MaxOrder: properties.max_order = static_cast<int>(value); break;
    case PropertyId::MaxNumSteps: properties.max_num_steps = static_cast<long>(value); break;
    case PropertyId::StabilityLimitDetection: properties.stability_limit_detection = value != 0; break;
  }
  return std::nullopt;
}

}  // namespace cdpm::runtime
