#include "runtime/catalogue/algorithm_catalogue.h"

#include <algorithm>
#include <cctype>

namespace cdpm::runtime {

namespace {

using enum PropertyId;

const std::vector<PropertyId> kNoProperties = {};
const std::vector<PropertyId> kOdeintAdaptiveProperties = {RelativeTolerance, AbsoluteTolerance, MaxTimeStep};
const std::vector<PropertyId> kSundialsProperties = {RelativeTolerance, AbsoluteTolerance, MinTimeStep,
                                                     MaxTimeStep,       MaxOrder,          MaxNumSteps};
const std::vector<PropertyId> kCvodeBdfProperties = {RelativeTolerance, AbsoluteTolerance, MinTimeStep, MaxTimeStep,
                                                     MaxOrder,          MaxNumSteps,       StabilityLimitDetection};

bool SameNameIgnoringCase(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  });
}

}  // namespace

#define CDPM_ALGORITHM(id, name_text, library_text, kind_value, min_order_value, max_order_value, implicit_value,  \
                       internal_state_value, dense_output_value, error_estimation_value, error_order_value,        \
                       uses_jacobian_value, dense_matrices_value, sparse_value, properties_value, cpu_text,        \
                       usage_text)                                                                                 \
  const AlgorithmInfo& id##Info() {                                                                                \
    static const AlgorithmInfo info = [] {                                                                         \
      AlgorithmInfo made;                                                                                          \
      made.name = name_text;                                                                                       \
      made.library = library_text;                                                                                 \
      made.kind = AlgorithmKind::kind_value;                                                                       \
      made.min_order = min_order_value;                                                                            \
      made.max_order = max_order_value;                                                                            \
      made.implicit = implicit_value;                                                                              \
      made.internal_state = internal_state_value;                                                                  \
      made.dense_output = dense_output_value;                                                                      \
      made.error_estimation = error_estimation_value;                                                              \
      made.error_estimate_order = error_order_value;                                                               \
      made.uses_jacobian = uses_jacobian_value;                                                                    \
      made.dense_matrices = dense_matrices_value;                                                                  \
      made.sparse_linear_solver = sparse_value;                                                                    \
      made.cpu_usage = cpu_text;                                                                                   \
      made.usage = usage_text;                                                                                     \
      made.properties = properties_value;                                                                          \
      return made;                                                                                                 \
    }();                                                                                                           \
    return info;                                                                                                   \
  }
#include "runtime/catalogue/algorithms.def"
#undef CDPM_ALGORITHM

AlgorithmCatalogue::AlgorithmCatalogue() {
#define CDPM_ALGORITHM(id, ...) entries_.push_back(id##Info());
#include "runtime/catalogue/algorithms.def"
#undef CDPM_ALGORITHM
}

AlgorithmCatalogue& AlgorithmCatalogue::Instance() {
  static AlgorithmCatalogue catalogue;
  return catalogue;
}

const AlgorithmInfo& AlgorithmCatalogue::Add(AlgorithmInfo info) {
  for (AlgorithmInfo& entry : entries_) {
    if (SameNameIgnoringCase(entry.name, info.name)) return entry = std::move(info);
  }
  return entries_.emplace_back(std::move(info));
}

const AlgorithmInfo* AlgorithmCatalogue::Find(std::string_view name) const {
  for (const AlgorithmInfo& entry : entries_) {
    if (SameNameIgnoringCase(entry.name, name)) return &entry;
  }
  return nullptr;
}

std::vector<const AlgorithmInfo*> AlgorithmCatalogue::All() const {
  std::vector<const AlgorithmInfo*> all;
  all.reserve(entries_.size());
  for (const AlgorithmInfo& entry : entries_) all.push_back(&entry);
  return all;
}

std::vector<std::string> AlgorithmCatalogue::Names() const {
  std::vector<std::string> names;
  for (const AlgorithmInfo& entry : entries_) names.push_back(entry.name);
  return names;
}

}  // namespace cdpm::runtime
