#include "compiler/analysis/analyse.h"

#include "compiler/analysis/dae_check.h"
#include "compiler/analysis/dae_ode_form.h"
#include "compiler/analysis/index_reduction.h"
#include "compiler/analysis/loop_plan.h"
#include "compiler/analysis/loop_report.h"
#include "compiler/analysis/node_names.h"
#include "compiler/analysis/residual_form.h"
#include "compiler/analysis/start_guesses.h"
#include "compiler/analysis/structure.h"
#include "compiler/analysis/zero_crossings.h"
#include "cdpm/check.h"

namespace cdpm::analysis {

std::string_view ModelClassName(ModelClass model_class) {
  switch (model_class) {
    case ModelClass::Ode: return "ODE";
    case ModelClass::OdeWithLoop: return "ODE with algebraic loop";
    case ModelClass::Dae: return "DAE";
  }
  return "ODE";
}

std::string_view SolverTypeName(ir::SolverType solver_type) {
  switch (solver_type) {
    case ir::SolverType::Auto: return "Auto";
    case ir::SolverType::Ode: return "ODE";
    case ir::SolverType::Dae: return "DAE";
  }
  return "Auto";
}

namespace {

constexpr std::size_t kShownListItems = 12;
// Loops whose plan gets its own note; the others are counted in one.
constexpr std::size_t kShownLoopNotes = 5;

// What Check finds, kept for the transformation.
struct Examined {
  ModelStructure structure;
  std::optional<ResidualSystem> residual_system;  // a DAE's, built on the working copy
  int structural_index = 0;
  std::optional<IndexReport> index_report;  // when the DAE was reduced to index 1
};

std::string Times(std::uint32_t times) { return times == 1 ? "once" : std::to_string(times) + " times"; }

std::string NameList(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k == kShownListItems) return text + ", ... (" + std::to_string(names.size()) + " in all)";
    text += (k == 0 ? "'" : ", '") + names[k] + "'";
  }
  return text;
}

void ReportReduction(const ir::ResolvedModel& model, const IndexReport& report, DiagnosticEngine& diagnostics) {
  DiagnosticBuilder note = diagnostics.Emit(model.span, DiagnosticId::IndexReduced, model.name, report.index);
  for (std::size_t k = 0; k < report.differentiated.size(); ++k) {
    const DifferentiatedEquation& differentiated = report.differentiated[k];
    const ir::Equation& equation = model.equations[differentiated.equation];
    note.Note(equation.span, DiagnosticId::EquationDifferentiated,
              EquationText(diagnostics.sources(), equation.span), Times(differentiated.times));
  }
  if (!report.dummies.empty()) note.Note(SourceSpan{}, DiagnosticId::DummyDerivatives, NameList(report.dummies));
  if (!report.fixed_states.empty()) note.Note(SourceSpan{}, DiagnosticId::FixedStates, NameList(report.fixed_states));
  for (const StateChoice& choice : report.choices) {
    note.Note(SourceSpan{}, DiagnosticId::StatesChosenWhileRunning, choice.states, NameList(choice.candidates),
              choice.states == 1 ? "is the state, chosen" : "are the states, chosen", NameList(choice.constraints));
  }
}

// A DAE of index above 1 is replaced by its index-1 reduction.
void ReduceIfNeeded(ir::ResolvedModel& working, Examined& examined, DiagnosticEngine& diagnostics) {
  std::optional<IndexReduction> reduction = ReduceIndex(working, *examined.residual_system, diagnostics);
  if (!reduction) return;
  ReportReduction(working, reduction->report, diagnostics);
  const std::vector<ir::Variable> states_before = std::move(working.states);
  working = std::move(reduction->model);
  if (!RetargetReinits(states_before, working, diagnostics)) return;
  examined.residual_system = BuildResidualSystem(working);
  int reduced = CheckDaeStructure(working, *examined.residual_system, diagnostics, true);
  if (reduced < 0) return;
  examined.structural_index = reduction->report.index;
  examined.index_report = std::move(reduction->report);
}

// A DAE's residual system is built on `working`, which grows (and is replaced
// by its reduction when its index is above 1); other models are only read.
Examined Examine(ir::ResolvedModel& working, DiagnosticEngine& diagnostics) {
  Examined examined;
  examined.structure = AnalyseStructure(working);
  if (examined.structure.model_class != ModelClass::Dae) {
    for (const AlgebraicLoop& loop : examined.structure.loops) {
      ReportLoop(working, examined.structure.graph, loop, diagnostics);
    }
    WarnUnusedStartGuesses(working, examined.structure.loops, diagnostics);
    return examined;
  }
  examined.residual_system = BuildResidualSystem(working);
  WarnUnusedStartGuesses(working, examined.residual_system->promoted_loops, diagnostics);
  examined.structural_index = CheckDaeStructure(working, *examined.residual_system, diagnostics, false);
  if (examined.structural_index == kIndexAboveOne) ReduceIfNeeded(working, examined, diagnostics);
  return examined;
}

std::vector<EvaluationBlock> OdeBlocks(const ModelStructure& structure, const ir::ResolvedModel& model) {
  std::vector<EvaluationBlock> blocks;
  const Components& components = structure.components;
  blocks.reserve(components.count());
  for (std::size_t c = 0; c < components.count(); ++c) {
    EvaluationBlock block;
    for (std::uint32_t k = components.offsets[c]; k < components.offsets[c + 1]; ++k) {
      std::uint32_t node = components.nodes[k];
      if (structure.graph.equation[node] == kNoEquation) continue;
      block.members.push_back(structure.graph.RefOf(node));
      block.rhs.push_back(model.equations[structure.graph.equation[node]].rhs);
    }
    if (block.members.empty()) continue;
    block.loop = structure.loop_of_component[c];
    block.is_loop = block.loop != UINT32_MAX;
    block.linear = block.is_loop && structure.loops[block.loop].linear;
    blocks.push_back(std::move(block));
  }
  return blocks;
}

std::string_view MethodText(LoopSolve solve) {
  switch (solve) {
    case LoopSolve::SymbolicElimination: return "symbolic elimination (it is linear)";
    case LoopSolve::DenseLu: return "a dense LU factorization (it is linear)";
    case LoopSolve::Newton: return "Newton iteration from the previous solution (it is nonlinear)";
    case LoopSolve::None: break;
  }
  return "direct evaluation";
}

void PlanLoops(AnalysedModel& analysed, DiagnosticEngine& diagnostics) {
  // Only a model with loops grows its graph (interning may rehash a large table).
  if (analysed.loops.empty()) return;
  symbolic::Engine engine(analysed.model.graph);
  std::size_t planned = 0;
  std::size_t unreported[4] = {0, 0, 0, 0};  // by LoopSolve
  for (EvaluationBlock& block : analysed.blocks) {
    if (!block.is_loop) continue;
    const AlgebraicLoop& loop = analysed.loops[block.loop];
    PlanLoop(engine, block);
    if (planned++ < kShownLoopNotes) {
      diagnostics.Emit(analysed.model.span, DiagnosticId::LoopSolvedInline,
                       CycleText(analysed.model, CycleMembers(loop)), analysed.model.name, MethodText(block.solve));
    } else {
      ++unreported[static_cast<std::size_t>(block.solve)];
    }
  }
  if (planned > kShownLoopNotes) {
    diagnostics.Emit(analysed.model.span, DiagnosticId::MoreLoopsSolvedInline, planned - kShownLoopNotes,
                     analysed.model.name, unreported[static_cast<std::size_t>(LoopSolve::SymbolicElimination)],
                     unreported[static_cast<std::size_t>(LoopSolve::DenseLu)],
                     unreported[static_cast<std::size_t>(LoopSolve::Newton)]);
  }
}

void UseResidualForm(AnalysedModel& analysed, ResidualSystem system, DiagnosticEngine& diagnostics) {
  analysed.form = EvaluationForm::Dae;
  analysed.unknowns = std::move(system.unknowns);
  analysed.residuals = std::move(system.residuals);
  analysed.explicit_blocks = std::move(system.explicit_blocks);
  for (const std::vector<NodeRef>& loop : system.promoted_loops) {
    diagnostics.Emit(analysed.model.span, DiagnosticId::DefinedPromoted, SolverTypeName(analysed.solver_type),
                     CompactList(analysed.model, loop, true, kShownListItems), analysed.model.name);
  }
}

// "'vx.ddt', 'vy.ddt', 'lam' are solved exactly (a linear block of 3, by
// symbolic elimination)", "'z' is solved by Newton iteration from the previous
// solution (nonlinear in it)".
std::string DaeBlockText(const ir::ResolvedModel& model, const EvaluationBlock& block) {
  const std::size_t size = block.members.size();
  std::string text = CompactList(model, block.members, true, kShownListItems);
  if (size == 1) {
    return text + (block.solve == LoopSolve::Newton ? " is solved by Newton iteration from the previous solution "
                                                      "(nonlinear in it)"
                                                    : " is solved exactly (linear in it)");
  }
  const std::string of = " block of " + std::to_string(size);
  switch (block.solve) {
    case LoopSolve::SymbolicElimination: return text + " are solved exactly (a linear" + of + ", by symbolic elimination)";
    case LoopSolve::DenseLu: return text + " are solved exactly (a linear" + of + ", by a dense LU factorization)";
    case LoopSolve::Newton:
      return text + " are solved by Newton iteration from the previous solution (a nonlinear" + of + ")";
    case LoopSolve::None: break;
  }
  CDPM_UNREACHABLE("every residual block has a solving plan");
}

// SolverType ODE on a DAE: y holds the states, and each evaluation solves the
// residual blocks for the derivatives, algebraics and defined values.
void UseOdeFormOfDae(AnalysedModel& analysed, DiagnosticEngine& diagnostics) {
  analysed.form = EvaluationForm::Ode;
  analysed.blocks = DaeOdeBlocks(analysed.model);
  symbolic::Engine engine(analysed.model.graph);
  std::string solved;
  std::size_t shown = 0, unshown = 0;
  std::size_t unreported[4] = {0, 0, 0, 0};  // by LoopSolve
  for (EvaluationBlock& block : analysed.blocks) {
    if (!block.is_loop) continue;
    PlanLoop(engine, block);
    if (shown++ < kShownLoopNotes) {
      solved += (solved.empty() ? "" : "; ") + DaeBlockText(analysed.model, block);
    } else {
      ++unshown;
      ++unreported[static_cast<std::size_t>(block.solve)];
    }
  }
  if (unshown > 0) {
    solved += "; and " + std::to_string(unshown) + " more blocks (" +
              std::to_string(unreported[static_cast<std::size_t>(LoopSolve::SymbolicElimination)] +
                             unreported[static_cast<std::size_t>(LoopSolve::DenseLu)]) +
              " solved exactly, " + std::to_string(unreported[static_cast<std::size_t>(LoopSolve::Newton)]) +
              " by Newton iteration)";
  }
  if (solved.empty()) solved = "every unknown is computed directly";
  diagnostics.Emit(analysed.model.span, DiagnosticId::DaeSolvedAsOde, analysed.model.name, solved);
}

CheckResult CheckLowered(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics) {
  CheckResult result;
  if (IsDaeForm(model)) {
    ir::ResolvedModel working = model;
    Examined examined = Examine(working, diagnostics);
    result.model_class = examined.structure.model_class;
    result.structural_index = examined.structural_index;
    result.index_report = std::move(examined.index_report);
    return result;
  }
  ModelStructure structure = AnalyseStructure(model);
  for (const AlgebraicLoop& loop : structure.loops) ReportLoop(model, structure.graph, loop, diagnostics);
  WarnUnusedStartGuesses(model, structure.loops, diagnostics);
  result.model_class = structure.model_class;
  result.loops = std::move(structure.loops);
  return result;
}

}  // namespace

CheckResult Check(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics) {
  if (!MayHaveEvents(model)) return CheckLowered(model, diagnostics);
  ir::ResolvedModel lowered = model;
  LowerEvents(lowered);
  CheckResult result = CheckLowered(lowered, diagnostics);
  result.crossings = std::move(lowered.crossings);
  return result;
}

std::optional<AnalysedModel> Analyse(ir::ResolvedModel model, ir::SolverType solver_type,
                                     DiagnosticEngine& diagnostics) {
  AnalysedModel analysed;
  analysed.model = std::move(model);
  analysed.solver_type = solver_type;
  LowerEvents(analysed.model);
  Examined examined = Examine(analysed.model, diagnostics);
  analysed.model_class = examined.structure.model_class;
  analysed.structural_index = examined.structural_index;
  if (examined.structural_index < 0) return std::nullopt;

  if (analysed.model_class == ModelClass::Dae) {
    if (solver_type == ir::SolverType::Ode) {
      UseOdeFormOfDae(analysed, diagnostics);
      return std::optional<AnalysedModel>(std::move(analysed));
    }
    UseResidualForm(analysed, std::move(*examined.residual_system), diagnostics);
    return std::optional<AnalysedModel>(std::move(analysed));
  }

  bool stays_ode = solver_type == ir::SolverType::Ode ||
                   (solver_type == ir::SolverType::Auto && analysed.model_class == ModelClass::Ode);
  if (stays_ode) analysed.blocks = OdeBlocks(examined.structure, analysed.model);
  analysed.loops = std::move(examined.structure.loops);
  if (stays_ode) {
    PlanLoops(analysed, diagnostics);
    return std::optional<AnalysedModel>(std::move(analysed));
  }
  diagnostics.Emit(analysed.model.span, DiagnosticId::ConvertedToResidualForm, SolverTypeName(solver_type),
                   analysed.model.name);
  UseResidualForm(analysed, BuildResidualSystem(analysed.model), diagnostics);
  return std::optional<AnalysedModel>(std::move(analysed));
}

}  // namespace cdpm::analysis
