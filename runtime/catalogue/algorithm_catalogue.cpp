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

#define CDPM_ALGORITHM(id, name, library, kind, min_order, max_order, implicit, internal_state, dense_output,       \
                       error_estimation, error_order, uses_jacobian, dense_matrices, sparse, properties, cpu, usage) \
  const AlgorithmInfo& id##Info() {                                                                                \
    static const AlgorithmInfo info{name,         library,          AlgorithmKind::kind, min_order,     max_order,   \
                                    implicit,     internal_state,   dense_output,        error_estimation,           \
                                    error_order,  uses_jacobian,    dense_matrices,      sparse,        cpu,         \
                                    usage,        properties};                                                    \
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
