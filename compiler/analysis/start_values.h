#pragma once

// Expressions evaluated at the model's start, before any run-time override:
// parameters at their defaults, unknowns at their start values (derivatives
// at their `ddt` guesses, 0 where none is given), inputs at their defaults,
// defined values by their equations, time 0. Index reduction picks its
// default choice of states with these; the run chooses again with the real
// values.

#include <vector>

#include "compiler/ir/expression_walk.h"
#include "compiler/ir/resolved_model.h"

namespace cdpm::analysis {

class StartValues {
 public:
  // `defined_order`: the defined values computed explicitly, each after those it reads.
  StartValues(const ir::ResolvedModel& model, const std::vector<std::uint32_t>& defined_order);

  double Value(ir::ExprId root);

 private:
  double Leaf(const ir::Node& node);

  const ir::ResolvedModel& model_;
  std::vector<double> parameters_;
  std::vector<double> defined_;  // 0 for values in loops of defined values, as their Newton guess
  ir::ExprVisitedSet visited_;
};

}  // namespace cdpm::analysis
