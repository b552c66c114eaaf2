#include "compiler/analysis/residual_form.h"

#include "compiler/symbolic/simplify.h"

namespace cdpm::analysis {

const ir::Variable& UnknownVariable(const ir::ResolvedModel& model, DaeUnknown unknown) {
  switch (unknown.kind) {
    case DaeUnknown::Kind::State: return model.states[unknown.index];
    case DaeUnknown::Kind::Algebraic: return model.algebraics[unknown.index];
    case DaeUnknown::Kind::Defined: return model.defined[unknown.index];
  }
  return model.states[unknown.index];
}

namespace {

void AddUnknowns(ResidualSystem& system, DaeUnknown::Kind kind, std::size_t count) {
  for (std::uint32_t i = 0; i < count; ++i) {
    system.unknowns.push_back({kind, i});
    system.residuals.push_back(ir::kNoExpr);
    system.equation_of.push_back(kNoEquation);
  }
}

// Promotes every defined value in a loop of defined values and orders the rest.
void SplitDefined(const ir::ResolvedModel& model, ResidualSystem& system) {
  DependencyGraph graph = BuildDependencyGraph(model, false);
  Components components = StronglyConnectedComponents(graph);
  system.unknown_of_defined.assign(model.defined.size(), UINT32_MAX);
  for (std::size_t c = 0; c < components.count(); ++c) {
    std::uint32_t first = components.nodes[components.offsets[c]];
    if (graph.equation[first] == kNoEquation) continue;
    if (!IsLoop(graph, components, c)) {
      const ir::Equation& equation = model.equations[graph.equation[first]];
      EvaluationBlock block;
      block.members.push_back(graph.RefOf(first));
      block.rhs.push_back(equation.rhs);
      system.explicit_blocks.push_back(std::move(block));
      continue;
    }
    std::vector<NodeRef> loop;
    for (std::uint32_t k = components.offsets[c]; k < components.offsets[c + 1]; ++k) {
      NodeRef ref = graph.RefOf(components.nodes[k]);
      loop.push_back(ref);
      system.unknown_of_defined[ref.index] = 0;  // numbered below, in declaration order
    }
    system.promoted_loops.push_back(std::move(loop));
  }
}

}  // namespace

ResidualSystem BuildResidualSystem(ir::ResolvedModel& model) {
  ResidualSystem system;
  SplitDefined(model, system);
  AddUnknowns(system, DaeUnknown::Kind::State, model.states.size());
  AddUnknowns(system, DaeUnknown::Kind::Algebraic, model.algebraics.size());
  for (std::uint32_t d = 0; d < model.defined.size(); ++d) {
    if (system.unknown_of_defined[d] == UINT32_MAX) continue;
    system.unknown_of_defined[d] = static_cast<std::uint32_t>(system.unknowns.size());
    system.unknowns.push_back({DaeUnknown::Kind::Defined, d});
    system.residuals.push_back(ir::kNoExpr);
    system.equation_of.push_back(kNoEquation);
  }

  symbolic::Simplifier simplify(model.graph);
  std::uint32_t algebraic_base = static_cast<std::uint32_t>(model.states.size());
  for (std::uint32_t e = 0; e < model.equations.size(); ++e) {
    const ir::Equation& equation = model.equations[e];
    std::uint32_t unknown = UINT32_MAX;
    ir::ExprId residual = ir::kNoExpr;
    switch (equation.form) {
      case ir::EquationForm::Derivative:
        unknown = equation.target;
        residual = simplify.Sub(model.graph.Leaf(ir::Op::Derivative, equation.target), equation.rhs);
        break;
      case ir::EquationForm::Residual:
        unknown = equation.target_kind == ir::VarKind::Algebraic ? algebraic_base + equation.target : equation.target;
        residual = equation.rhs;
        break;
      case ir::EquationForm::Definition:
        unknown = system.unknown_of_defined[equation.target];
        if (unknown != UINT32_MAX) {
          residual = simplify.Sub(model.graph.Leaf(ir::Op::Defined, equation.target), equation.rhs);
        }
        break;
    }
    if (unknown == UINT32_MAX) continue;
    system.residuals[unknown] = residual;
    system.equation_of[unknown] = e;
  }
  return system;
}

}  // namespace cdpm::analysis
