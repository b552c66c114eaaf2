#include "compiler/analysis/start_guesses.h"

#include <algorithm>

namespace cdpm::analysis {
namespace {

bool AnyStart(const ir::ResolvedModel& model) {
  return std::any_of(model.defined.begin(), model.defined.end(),
                     [](const ir::Variable& variable) { return variable.start != ir::kNoExpr; });
}

void MarkSolved(std::span<const NodeRef> members, std::vector<bool>& solved) {
  for (const NodeRef& member : members)
    if (member.kind == NodeRef::Kind::Defined) solved.at(member.index) = true;
}

void WarnUnsolved(const ir::ResolvedModel& model, const std::vector<bool>& solved, DiagnosticEngine& diagnostics) {
  // An array's elements share their declaration's start: one warning for the array, when none of them is solved.
  std::vector<bool> declaration_solved(model.defined.size(), false);
  for (std::size_t k = 0; k < model.defined.size(); ++k) {
    const ir::Variable& variable = model.defined[k];
    if (variable.start == ir::kNoExpr || variable.array_name.empty()) continue;
    const std::size_t first = k - static_cast<std::size_t>(variable.element);
    declaration_solved[first] = declaration_solved[first] || solved[k];
  }
  for (std::size_t k = 0; k < model.defined.size(); ++k) {
    const ir::Variable& variable = model.defined[k];
    if (variable.start == ir::kNoExpr || variable.element > 0) continue;
    if (variable.array_name.empty() ? solved[k] : declaration_solved[k]) continue;
    diagnostics.Emit(variable.span, DiagnosticId::StartGuessUnused,
                     variable.array_name.empty() ? variable.name : variable.array_name);
  }
}

}  // namespace

void WarnUnusedStartGuesses(const ir::ResolvedModel& model, std::span<const AlgebraicLoop> loops,
                            DiagnosticEngine& diagnostics) {
  if (!AnyStart(model)) return;
  std::vector<bool> solved(model.defined.size(), false);
  for (const AlgebraicLoop& loop : loops) MarkSolved(loop.members, solved);
  WarnUnsolved(model, solved, diagnostics);
}

void WarnUnusedStartGuesses(const ir::ResolvedModel& model, std::span<const std::vector<NodeRef>> promoted_loops,
                            DiagnosticEngine& diagnostics) {
  if (!AnyStart(model)) return;
  std::vector<bool> solved(model.defined.size(), false);
  for (const std::vector<NodeRef>& members : promoted_loops) MarkSolved(members, solved);
  WarnUnsolved(model, solved, diagnostics);
}

}  // namespace cdpm::analysis
