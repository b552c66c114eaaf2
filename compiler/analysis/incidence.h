#pragma once

// Which unknowns each residual of a DAE involves, and how: through a state's
// derivative or an algebraic value (its leading variable), and through a
// state's value. Defined values computed explicitly are replaced by what
// they involve.

#include <cstdint>
#include <vector>

#include "compiler/analysis/residual_form.h"
#include "compiler/ir/expression_walk.h"

namespace cdpm::analysis {

struct Occurrence {
  std::uint32_t unknown;
  bool leading;  // the derivative of a state, or an algebraic or promoted value
  bool value;    // a state's own value
};

class IncidenceBuilder {
 public:
  IncidenceBuilder(const ir::ResolvedModel& model, const ResidualSystem& system);

  // Sorted by unknown.
  std::vector<Occurrence> Collect(ir::ExprId root);

 private:
  void Add(std::uint32_t unknown, bool leading, bool value, std::vector<std::uint32_t>& found);

  const ir::ResolvedModel& model_;
  const ResidualSystem& system_;
  std::vector<std::uint32_t> seen_;
  std::vector<bool> leading_, value_;
  std::uint32_t epoch_ = 0;
  std::vector<std::vector<Occurrence>> of_defined_;
  ir::ExprVisitedSet visited_;
  std::vector<ir::ExprId> reachable_;
};

}  // namespace cdpm::analysis
