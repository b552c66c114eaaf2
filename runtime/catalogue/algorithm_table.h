#pragma once

// The cells of CDPSim's "Choosing an Integration Method" table, generated from
// an algorithm's metadata; `cdpm solvers` lays them out as text or JSON.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/catalogue/algorithm_info.h"

namespace cdpm::runtime {

enum class TableColumn : std::uint8_t {
  Algorithm, Kind, Order, Concept, InternalState, DenseOutput, ErrorEstimation, Jacobian, CpuUsage, Properties, Usage,
};

const std::vector<std::string>& AlgorithmTableHeader();  // one title per TableColumn
std::vector<std::string> AlgorithmTableRow(const AlgorithmInfo& info);

std::string KindText(AlgorithmKind kind);          // "ODE" or "DAE"
std::string ErrorEstimationText(const AlgorithmInfo& info);  // "No", "Yes (4)" or "Yes (Adaptive)"

}  // namespace cdpm::runtime
