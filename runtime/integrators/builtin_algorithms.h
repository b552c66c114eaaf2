#pragma once

// The factories of the built-in algorithms of runtime/catalogue/algorithms.def,
// MakeEuler() ... MakeIda(); each algorithm's own file defines its one.

#include <memory>

#include "runtime/integrators/integration_base.h"

namespace cdpm::runtime {

#define CDPM_ALGORITHM(id, ...) std::unique_ptr<IntegrationBase> Make##id();
#include "runtime/catalogue/algorithms.def"
#undef CDPM_ALGORITHM

}  // namespace cdpm::runtime
