#include "compiler/analysis/analyse.h"

#include "compiler/analysis/dae_check.h"
#include "compiler/analysis/loop_plan.h"
#include "compiler/analysis/loop_report.h"
#include "compiler/analysis/node_names.h"
#include "compiler/analysis/residual_form.h"
#include "compiler/analysis/start_guesses.h"
#include "compiler/analysis/structure.h"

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
};

// A DAE's residual system is built on `working`, which grows; other models are only read.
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
  examined.structural_index = CheckDaeStructure(working, *examined.residual_system, diagnostics);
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

// Where a DAE model first says it is one: an algebraic's declaration or a `.residual`.
void ReportOdeSolverTypeForDae(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics) {
  DiagnosticBuilder error = diagnostics.Emit(model.span, DiagnosticId::OdeSolverTypeForDae, model.name);
  for (const ir::Equation& equation : model.equations) {
    if (equation.form != ir::EquationForm::Residual) continue;
    error.Note(equation.target_span, DiagnosticId::DaeFormBecause, "this '.residual' equation");
    break;
  }
  if (!model.algebraics.empty()) {
    error.Note(model.algebraics.front().span, DiagnosticId::DaeFormBecause,
               "the algebraic '" + model.algebraics.front().name + "'");
  }
  error.Note(SourceSpan{}, DiagnosticId::DaeSolverTypeRemedy);
}

}  // namespace

CheckResult Check(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics) {
  CheckResult result;
  if (IsDaeForm(model)) {
    ir::ResolvedModel working = model;
    Examined examined = Examine(working, diagnostics);
    result.model_class = examined.structure.model_class;
    result.structural_index = examined.structural_index;
    return result;
  }
  ModelStructure structure = AnalyseStructure(model);
  for (const AlgebraicLoop& loop : structure.loops) ReportLoop(model, structure.graph, loop, diagnostics);
  WarnUnusedStartGuesses(model, structure.loops, diagnostics);
  result.model_class = structure.model_class;
  result.loops = std::move(structure.loops);
  return result;
}

std::optional<AnalysedModel> Analyse(ir::ResolvedModel model, ir::SolverType solver_type,
                                     DiagnosticEngine& diagnostics) {
  AnalysedModel analysed;
  analysed.model = std::move(model);
  analysed.solver_type = solver_type;
  Examined examined = Examine(analysed.model, diagnostics);
  analysed.model_class = examined.structure.model_class;
  analysed.structural_index = examined.structural_index;
  if (examined.structural_index < 0) return std::nullopt;

  if (analysed.model_class == ModelClass::Dae) {
    if (solver_type == ir::SolverType::Ode) {
      ReportOdeSolverTypeForDae(analysed.model, diagnostics);
      return std::nullopt;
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
