#pragma once

// The catalogue of integration algorithms: what each one declares about
// itself (algorithm_info.h), by name, without the code that runs it. Sema,
// the link step, `cdpm solvers` and the integrator registry all read it; it
// needs neither SUNDIALS nor Boost. The built-in algorithms are listed in
// algorithms.def; a user's algorithm is added by the integrator registry
// when it registers its factory.

#include <deque>
#include <string_view>
#include <vector>

#include "runtime/catalogue/algorithm_info.h"

namespace cdpm::runtime {

// The algorithms of an application that names no integrator of that kind.
inline constexpr std::string_view kDefaultOdeAlgorithm = "RungeKutta4";
inline constexpr std::string_view kDefaultDaeAlgorithm = "IDA";

// Beyond 2^53 steps, step indices stop being exact doubles: the longest run in TimeSteps.
inline constexpr double kMaxTimeSteps = 9007199254740992.0;

class AlgorithmCatalogue {
 public:
  static AlgorithmCatalogue& Instance();

  // Adds `info`, or replaces the entry of the same name (ignoring case);
  // entries never move, so the reference stays valid.
  const AlgorithmInfo& Add(AlgorithmInfo info);
  const AlgorithmInfo* Find(std::string_view name) const;  // case-insensitive
  std::vector<const AlgorithmInfo*> All() const;           // in the order added
  std::vector<std::string> Names() const;

 private:
  AlgorithmCatalogue();
  std::deque<AlgorithmInfo> entries_;
};

// The built-in algorithms' entries, one accessor each (EulerInfo(), ..., IdaInfo()).
#define CDPM_ALGORITHM(id, ...) const AlgorithmInfo& id##Info();
#include "runtime/catalogue/algorithms.def"
#undef CDPM_ALGORITHM

}  // namespace cdpm::runtime
