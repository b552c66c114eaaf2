#include "runtime/catalogue/algorithm_table.h"

#include "runtime/catalogue/property_settings.h"

namespace cdpm::runtime {

namespace {

std::string YesNo(bool value) { return value ? "Yes" : "No"; }

}  // namespace

const std::vector<std::string>& AlgorithmTableHeader() {
  static const std::vector<std::string> header = {
      "Algorithm",        "Kind",     "Order",     "Concept",    "Internal State", "Dense Output",
      "Error Estimation", "Jacobian", "CPU Usage", "Properties", "Usage",
  };
  return header;
}

std::string KindText(AlgorithmKind kind) { return kind == AlgorithmKind::Dae ? "DAE" : "ODE"; }

std::string ErrorEstimationText(const AlgorithmInfo& info) {
  if (!info.error_estimation) return "No";
  if (info.error_estimate_order == 0) return "Yes (Adaptive)";
  return "Yes (" + std::to_string(info.error_estimate_order) + ")";
}

std::vector<std::string> AlgorithmTableRow(const AlgorithmInfo& info) {
  std::string name = info.name;
  if (info.library != "cdpm") name += " (" + info.library + ")";
  return {
      name,
      KindText(info.kind),
      info.OrderText(),
      info.implicit ? "Implicit" : "Explicit",
      YesNo(info.internal_state),
      YesNo(info.dense_output),
      ErrorEstimationText(info),
      YesNo(info.uses_jacobian),
      info.cpu_usage,
      PropertyList(info),
      info.usage,
  };
}

}  // namespace cdpm::runtime
