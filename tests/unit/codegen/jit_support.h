#pragma once

// Shared pieces of the code generation tests: compiling with failures turned
// into test failures, and comparisons at the 1-ulp level.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "compiler/jit/compile_model.h"

namespace cdpm::testing {

inline runtime::CompiledModel CompileOrFail(const analysis::AnalysedModel& analysed,
                                            const jit::CompileOptions& options = {}) {
  auto compiled = jit::CompileModel(analysed, options);
  if (!compiled) {
    ADD_FAILURE() << llvm::toString(compiled.takeError());
    return {};
  }
  return std::move(*compiled);
}

// Equal, both NaN, or within one unit in the last place.
inline bool WithinOneUlp(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= std::numeric_limits<double>::epsilon() * std::fmax(std::fabs(a), std::fabs(b));
}

}  // namespace cdpm::testing
