#pragma once

// Finds where consecutive assignments are one computation repeated over
// evenly spaced slots, which is what a uniform `for` loop over arrays becomes
// once sema has unrolled it, and folds each such run into one Repeat step so
// that the emitter generates a loop instead of every assignment.

#include <vector>

#include "compiler/codegen/model_plan.h"

namespace cdpm::codegen {

// Runs shorter than this stay unrolled: their loop would save little code.
inline constexpr std::uint32_t kMinimumRepetitions = 8;

// `steps` are a group of `plan` that reads derived parameters from their
// slots (evaluate or Jacobian). A run is folded only when its loop computes
// exactly what the unrolled steps compute, in the same order, and does no
// more arithmetic: steps that share work with their neighbours stay apart.
std::vector<Step> RerollUniformRuns(const ModelPlan& plan, const std::vector<Step>& steps);

}  // namespace cdpm::codegen
