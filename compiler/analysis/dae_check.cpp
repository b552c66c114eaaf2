#include "compiler/analysis/dae_check.h"

#include <algorithm>
#include <string>

#include "compiler/analysis/incidence.h"
#include "compiler/analysis/matching.h"

namespace cdpm::analysis {
namespace {

constexpr std::size_t kShownNotes = 5;

BipartiteGraph MakeBipartite(const std::vector<std::vector<Occurrence>>& incidence, std::size_t unknowns,
                             bool leading_only) {
  BipartiteGraph graph;
  graph.left_count = static_cast<std::uint32_t>(incidence.size());
  graph.right_count = static_cast<std::uint32_t>(unknowns);
  for (const std::vector<Occurrence>& row : incidence) {
    for (Occurrence occurrence : row) {
      if (!leading_only || occurrence.leading) graph.adjacent.push_back(occurrence.unknown);
    }
    graph.offsets.push_back(static_cast<std::uint32_t>(graph.adjacent.size()));
  }
  return graph;
}

class StructureReporter {
 public:
  StructureReporter(const ir::ResolvedModel& model, const ResidualSystem& system,
                    const std::vector<std::vector<Occurrence>>& incidence)
      : model_(model), system_(system), incidence_(incidence) {}

  std::string EquationName(std::uint32_t residual) const {
    std::uint32_t e = system_.equation_of[residual];
    const std::string& name = UnknownVariable(model_, system_.unknowns[residual]).name;
    if (e == kNoEquation) return name;
    switch (model_.equations[e].form) {
      case ir::EquationForm::Derivative: return name + ".ddt";
      case ir::EquationForm::Residual: return name + ".residual";
      case ir::EquationForm::Definition: return name;
    }
    return name;
  }

  SourceSpan EquationSpan(std::uint32_t residual) const {
    std::uint32_t e = system_.equation_of[residual];
    return e == kNoEquation ? SourceSpan{} : model_.equations[e].span;
  }

  std::string UnknownName(std::uint32_t unknown) const {
    return UnknownVariable(model_, system_.unknowns[unknown]).name;
  }

  std::string UnknownList(const std::vector<std::uint32_t>& unknowns) const {
    return List(unknowns, [&](std::uint32_t u) { return UnknownName(u); });
  }
  std::string EquationList(const std::vector<std::uint32_t>& residuals) const {
    return List(residuals, [&](std::uint32_t r) { return EquationName(r); });
  }
  // What a residual reads, naming derivatives as `x.ddt` and state values as `x`.
  std::string OccurrenceList(std::uint32_t residual) const {
    std::vector<std::uint32_t> positions(incidence_[residual].size());
    for (std::uint32_t i = 0; i < positions.size(); ++i) positions[i] = i;
    return List(positions, [&](std::uint32_t i) {
      Occurrence occurrence = incidence_[residual][i];
      const DaeUnknown& unknown = system_.unknowns[occurrence.unknown];
      std::string name = UnknownName(occurrence.unknown);
      return unknown.differential() && occurrence.leading ? name + ".ddt" : name;
    });
  }

  void ReportSingular(const DeterminationParts& parts, DiagnosticEngine& diagnostics) const {
    std::string detail;
    if (!parts.overdetermined_left.empty()) {
      std::size_t equations = parts.overdetermined_left.size(), unknowns = parts.overdetermined_right.size();
      detail += Count(equations, "equation") + (equations == 1 ? " involves " : " involve ") +
                (unknowns == 0 ? std::string("no unknown") : "only " + Count(unknowns, "unknown"));
    }
    if (!parts.underdetermined_right.empty()) {
      std::size_t unknowns = parts.underdetermined_right.size(), equations = parts.underdetermined_left.size();
      if (!detail.empty()) detail += ", and ";
      detail += Count(unknowns, "unknown") + (unknowns == 1 ? " appears " : " appear ") +
                (equations == 0 ? std::string("in no equation") : "only in " + Count(equations, "equation"));
    }
    DiagnosticBuilder error = diagnostics.Emit(model_.span, DiagnosticId::StructurallySingular, model_.name, detail);
    const std::vector<std::uint32_t>& over = parts.overdetermined_left;
    for (std::size_t k = 0; k < over.size() && k < kShownNotes; ++k) {
      std::size_t unknowns = parts.overdetermined_right.size();
      error.Note(EquationSpan(over[k]), DiagnosticId::OverdeterminedEquation, EquationName(over[k]), over.size(),
                 unknowns, unknowns == 1 ? "unknown" : "unknowns",
                 unknowns == 0 ? std::string("none") : UnknownList(parts.overdetermined_right));
    }
    NoteRest(error, over, kShownNotes, [&](const std::vector<std::uint32_t>& rest) { return EquationList(rest); });
    const std::vector<std::uint32_t>& under = parts.underdetermined_right;
    for (std::size_t k = 0; k < under.size() && k < kShownNotes; ++k) {
      std::string reason = parts.underdetermined_left.empty()
                               ? std::string("it appears in none")
                               : "the equations it appears in (" + EquationList(parts.underdetermined_left) +
                                     ") cannot determine all of " + UnknownList(under);
      error.Note(UnknownVariable(model_, system_.unknowns[under[k]]).span, DiagnosticId::UndeterminedUnknown,
                 UnknownName(under[k]), reason);
    }
    NoteRest(error, under, kShownNotes, [&](const std::vector<std::uint32_t>& rest) { return UnknownList(rest); });
    error.Note(SourceSpan{}, DiagnosticId::SingularRemedy);
  }

  void ReportIndexAboveOne(const DeterminationParts& parts, DiagnosticEngine& diagnostics) const {
    DiagnosticBuilder error = diagnostics.Emit(model_.span, DiagnosticId::IndexAboveOne, model_.name);
    const std::vector<std::uint32_t>& constraints = parts.overdetermined_left;
    for (std::size_t k = 0; k < constraints.size() && k < kShownNotes; ++k) {
      std::string reads = incidence_[constraints[k]].empty() ? std::string("nothing") : OccurrenceList(constraints[k]);
      error.Note(EquationSpan(constraints[k]), DiagnosticId::ConstraintEquation, EquationName(constraints[k]), reads);
    }
    NoteRest(error, constraints, kShownNotes,
             [&](const std::vector<std::uint32_t>& rest) { return EquationList(rest); });
    error.Note(SourceSpan{}, DiagnosticId::IndexRemedy);
  }

 private:
  static constexpr std::size_t kShownListItems = 12;

  template <typename Name>
  static std::string List(const std::vector<std::uint32_t>& items, Name name) {
    std::string text;
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (k > 0) text += ", ";
      if (k == kShownListItems) return text + "... (" + std::to_string(items.size()) + " in all)";
      text += '\'';
      text += name(items[k]);
      text += '\'';
    }
    return text;
  }

  static std::string Count(std::size_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  }

  template <typename ListOf>
  static void NoteRest(DiagnosticBuilder& error, const std::vector<std::uint32_t>& items, std::size_t shown,
                       ListOf list_of) {
    if (items.size() <= shown) return;
    std::vector<std::uint32_t> rest(items.begin() + static_cast<std::ptrdiff_t>(shown), items.end());
    error.Note(SourceSpan{}, DiagnosticId::MoreNotShown, rest.size(), list_of(rest));
  }

  const ir::ResolvedModel& model_;
  const ResidualSystem& system_;
  const std::vector<std::vector<Occurrence>>& incidence_;
};

}  // namespace

int CheckDaeStructure(const ir::ResolvedModel& model, const ResidualSystem& system, DiagnosticEngine& diagnostics,
                      bool report_index_above_one) {
  IncidenceBuilder builder(model, system);
  std::vector<std::vector<Occurrence>> incidence;
  std::vector<std::uint32_t> equation_rows;  // residual positions that have an equation
  for (std::uint32_t r = 0; r < system.residuals.size(); ++r) {
    if (system.residuals[r] == ir::kNoExpr) continue;
    equation_rows.push_back(r);
    incidence.push_back(builder.Collect(system.residuals[r]));
  }
  std::vector<std::vector<Occurrence>> by_residual(system.residuals.size());
  for (std::size_t k = 0; k < equation_rows.size(); ++k) by_residual[equation_rows[k]] = incidence[k];
  StructureReporter reporter(model, system, by_residual);
  auto to_residuals = [&](std::vector<std::uint32_t> rows) {
    for (std::uint32_t& row : rows) row = equation_rows[row];
    return rows;
  };

  for (bool leading_only : {false, true}) {
    BipartiteGraph graph = MakeBipartite(incidence, system.unknowns.size(), leading_only);
    Matching matching = MaximumMatching(graph);
    if (matching.perfect()) continue;
    DeterminationParts parts = DulmageMendelsohn(graph, matching);
    parts.overdetermined_left = to_residuals(parts.overdetermined_left);
    parts.underdetermined_left = to_residuals(parts.underdetermined_left);
    if (!leading_only) {
      reporter.ReportSingular(parts, diagnostics);
      return kStructurallySingular;
    }
    if (report_index_above_one) reporter.ReportIndexAboveOne(parts, diagnostics);
    return kIndexAboveOne;
  }
  bool has_algebraic = std::any_of(system.unknowns.begin(), system.unknowns.end(),
                                   [](const DaeUnknown& unknown) { return !unknown.differential(); });
  return has_algebraic ? 1 : 0;
}

}  // namespace cdpm::analysis
