#include "compiler/analysis/incidence.h"

#include <algorithm>

namespace cdpm::analysis {

IncidenceBuilder::IncidenceBuilder(const ir::ResolvedModel& model, const ResidualSystem& system)
    : model_(model), system_(system), seen_(system.unknowns.size(), 0), leading_(system.unknowns.size(), false),
      value_(system.unknowns.size(), false), of_defined_(model.defined.size()) {
  for (const EvaluationBlock& block : system.explicit_blocks) {
    of_defined_[block.members[0].index] = Collect(block.rhs[0]);
  }
}

void IncidenceBuilder::Add(std::uint32_t unknown, bool leading, bool value, std::vector<std::uint32_t>& found) {
  if (seen_[unknown] != epoch_) {
    seen_[unknown] = epoch_;
    leading_[unknown] = false;
    value_[unknown] = false;
    found.push_back(unknown);
  }
  leading_[unknown] = leading_[unknown] || leading;
  value_[unknown] = value_[unknown] || value;
}

std::vector<Occurrence> IncidenceBuilder::Collect(ir::ExprId root) {
  ++epoch_;
  std::vector<std::uint32_t> found;
  ir::ReachableNodes(model_.graph, root, visited_, reachable_);
  std::uint32_t algebraic_base = static_cast<std::uint32_t>(model_.states.size());
  for (ir::ExprId id : reachable_) {
    const ir::Node& node = model_.graph.node(id);
    switch (node.op) {
      case ir::Op::Derivative: Add(node.index, true, false, found); break;
      case ir::Op::State: Add(node.index, false, true, found); break;
      case ir::Op::Algebraic: Add(algebraic_base + node.index, true, false, found); break;
      case ir::Op::Defined: {
        std::uint32_t promoted = system_.unknown_of_defined[node.index];
        if (promoted != UINT32_MAX) {
          Add(promoted, true, false, found);
        } else {
          for (Occurrence occurrence : of_defined_[node.index]) {
            Add(occurrence.unknown, occurrence.leading, occurrence.value, found);
          }
        }
        break;
      }
      case ir::Op::Constant: case ir::Op::Time: case ir::Op::Parameter: case ir::Op::Input: break;
#include "compiler/ir/operation_cases.inc"
        break;
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<Occurrence> occurrences;
  for (std::uint32_t unknown : found) occurrences.push_back({unknown, leading_[unknown], value_[unknown]});
  return occurrences;
}

}  // namespace cdpm::analysis
