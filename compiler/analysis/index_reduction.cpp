#include "compiler/analysis/index_reduction.h"

#include <algorithm>
#include <unordered_map>

#include "cdpm/check.h"
#include "compiler/analysis/dummy_derivatives.h"
#include "compiler/analysis/incidence.h"
#include "compiler/analysis/matching.h"
#include "compiler/analysis/node_names.h"
#include "compiler/analysis/pantelides.h"
#include "compiler/analysis/start_values.h"
#include "compiler/symbolic/differentiate.h"
#include "runtime/model/state_choice.h"

namespace cdpm::analysis {
namespace {

// Pantelides may differentiate each equation at most this many times: a model
// needing more is far beyond any physical index (mechanics is 3).
constexpr std::uint32_t kMaxDifferentiations = 8;

std::string DerivativeName(const std::string& name, std::uint32_t order) {
  std::string text = name;
  for (std::uint32_t k = 0; k < order; ++k) text += ".ddt";
  return text;
}

class Reducer {
 public:
  Reducer(const ir::ResolvedModel& working, const ResidualSystem& system, DiagnosticEngine& diagnostics)
      : working_(working), system_(system), diagnostics_(diagnostics) {}

  std::optional<IndexReduction> Run() {
    BuildGraph();
    PantelidesResult pantelides = RunPantelides(graph_, kMaxDifferentiations * graph_.equation_count());
    std::uint32_t deepest = 0;
    for (std::uint32_t e = 0; e < graph_.equation_count(); ++e) deepest = std::max(deepest, graph_.Level(e));
    if (!pantelides.converged || deepest > kMaxDifferentiations) {
      diagnostics_.Emit(working_.span, DiagnosticId::IndexTooHigh, working_.name, kMaxDifferentiations);
      return std::nullopt;
    }
    std::optional<DummySelection> selection = SelectDummyDerivatives(graph_);
    if (!selection) {
      diagnostics_.Emit(working_.span, DiagnosticId::NoRegularStateChoice, working_.name);
      return std::nullopt;
    }
    selection_ = std::move(*selection);
    reduction_.model = working_;
    reduction_.report.index = static_cast<int>(deepest) + 1;
    symbolic::Engine engine(reduction_.model.graph);
    if (!DifferentiateEquations(engine)) return Failed();
    if (!LayOutUnknowns()) return std::nullopt;
    BuildEquations(engine);
    if (!AssignEquations()) return Failed();
    Report(pantelides);
    return std::move(reduction_);
  }

 private:
  std::optional<IndexReduction> Failed() {
    diagnostics_.Emit(working_.span, DiagnosticId::IndexReductionFailed, working_.name);
    return std::nullopt;
  }

  // Variables: every unknown, each state's derivative; equations: the residuals.
  void BuildGraph() {
    variable_of_unknown_.resize(system_.unknowns.size());
    for (std::uint32_t u = 0; u < system_.unknowns.size(); ++u) {
      variable_of_unknown_[u] = graph_.AddVariable(u, 0);
      if (system_.unknowns[u].differential()) graph_.Differentiate(variable_of_unknown_[u]);
    }
    IncidenceBuilder incidence(working_, system_);
    for (std::uint32_t r = 0; r < system_.residuals.size(); ++r) {
      if (system_.residuals[r] == ir::kNoExpr) continue;
      std::vector<std::uint32_t> row;
      for (Occurrence occurrence : incidence.Collect(system_.residuals[r])) {
        std::uint32_t value = variable_of_unknown_[occurrence.unknown];
        bool state = system_.unknowns[occurrence.unknown].differential();
        if (!state || occurrence.value) row.push_back(value);
        if (state && occurrence.leading) row.push_back(graph_.derivative_of_variable[value]);
      }
      std::sort(row.begin(), row.end());
      graph_.incidence.push_back(std::move(row));
      graph_.derivative_of_equation.push_back(kNoDerivative);
      graph_.integral_of_equation.push_back(kNoDerivative);
      row_of_equation_.push_back(r);
    }
  }

  const std::string& UnknownName(std::uint32_t unknown) const {
    return UnknownVariable(working_, system_.unknowns[unknown]).name;
  }
  std::string VariableName(std::uint32_t v) const {
    return DerivativeName(UnknownName(graph_.unknown_of_variable[v]), graph_.order_of_variable[v]);
  }
  // The model equation `e` comes from, by differentiation.
  std::uint32_t RootOf(std::uint32_t e) const {
    while (graph_.integral_of_equation[e] != kNoDerivative) e = graph_.integral_of_equation[e];
    return e;
  }
  // "lam.residual = x^2 + y^2 - L^2", or "d2/dt2 (lam.residual = x^2 + y^2 - L^2)" for its second derivative.
  std::string EquationName(std::uint32_t e) const {
    std::string text = EquationText(diagnostics_.sources(), EquationSpan(e));
    std::uint32_t level = graph_.Level(e);
    if (level == 0) return text;
    std::string order = level == 1 ? "" : std::to_string(level);
    return "d" + order + "/dt" + order + " (" + text + ")";
  }
  SourceSpan EquationSpan(std::uint32_t e) const {
    return working_.equations[system_.equation_of[row_of_equation_[RootOf(e)]]].span;
  }

  // The differentiated residuals, over leaves of the working model extended
  // by one Algebraic leaf per derivative Pantelides introduced.
  bool DifferentiateEquations(symbolic::Engine& engine) {
    ir::ExprGraph& graph = engine.graph();
    const std::uint32_t algebraic_base = static_cast<std::uint32_t>(working_.algebraics.size());
    std::uint32_t introduced = 0;
    working_leaf_.resize(graph_.variable_count());
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      const DaeUnknown& unknown = system_.unknowns[graph_.unknown_of_variable[v]];
      std::uint32_t order = graph_.order_of_variable[v];
      ir::ExprId leaf = ir::kNoExpr;
      if (order == 0) {
        switch (unknown.kind) {
          case DaeUnknown::Kind::State: leaf = graph.Leaf(ir::Op::State, unknown.index); break;
          case DaeUnknown::Kind::Algebraic: leaf = graph.Leaf(ir::Op::Algebraic, unknown.index); break;
          case DaeUnknown::Kind::Defined: leaf = graph.Leaf(ir::Op::Defined, unknown.index); break;
        }
      } else if (order == 1 && unknown.differential()) {
        leaf = graph.Leaf(ir::Op::Derivative, unknown.index);
      } else {
        leaf = graph.Leaf(ir::Op::Algebraic, algebraic_base + introduced++);
      }
      working_leaf_[v] = leaf;
      variable_of_leaf_[leaf] = v;
    }
    bool missing = false;
    // Explicitly computed defined values, in evaluation order: d/dt of each,
    // where every leaf it reads has a derivative in the graph.
    std::vector<ir::ExprId> defined_derivative(working_.defined.size(), ir::kNoExpr);
    auto derivative_of = [&](ir::ExprId leaf) -> ir::ExprId {
      const ir::Node& node = graph.node(leaf);
      if (node.op == ir::Op::Defined && system_.unknown_of_defined[node.index] == UINT32_MAX) {
        if (defined_derivative[node.index] == ir::kNoExpr) missing = true;
        return defined_derivative[node.index] == ir::kNoExpr ? engine.Zero() : defined_derivative[node.index];
      }
      auto found = variable_of_leaf_.find(leaf);
      if (found == variable_of_leaf_.end() || graph_.derivative_of_variable[found->second] == kNoDerivative) {
        missing = true;
        return engine.Zero();
      }
      return working_leaf_[graph_.derivative_of_variable[found->second]];
    };
    for (const EvaluationBlock& block : system_.explicit_blocks) {
      missing = false;
      ir::ExprId derivative = engine.TimeDerivative(block.rhs[0], derivative_of);
      if (!missing) defined_derivative[block.members[0].index] = derivative;
    }
    expression_.resize(graph_.equation_count());
    for (std::uint32_t e = 0; e < graph_.equation_count(); ++e) {
      std::uint32_t integral = graph_.integral_of_equation[e];
      if (integral == kNoDerivative) {
        expression_[e] = system_.residuals[row_of_equation_[e]];
        continue;
      }
      missing = false;
      expression_[e] = engine.TimeDerivative(expression_[integral], derivative_of);
      if (missing) return false;
    }
    return true;
  }

  bool Integrated(std::uint32_t v) const { return selection_.Integrated(graph_, v); }

  // The reduced model's unknowns: the integrated variables are states (the
  // model's own first, then derivatives integrated too, then state-set
  // states); the rest are algebraic (demoted states first, then the model's
  // algebraics, then the derivatives index reduction introduced).
  ir::Variable ReducedVariable(std::uint32_t v, ir::VarKind kind, bool in_results) const {
    const ir::Variable& base = UnknownVariable(working_, system_.unknowns[graph_.unknown_of_variable[v]]);
    const std::uint32_t order = graph_.order_of_variable[v];
    ir::Variable variable;
    if (order == 0) {
      variable = base;
      if (kind != ir::VarKind::State) variable.ddt_guess = ir::kNoExpr;
    } else {
      variable.name = VariableName(v);
      variable.span = base.span;
      if (order == 1) variable.start = base.ddt_guess;
    }
    variable.kind = kind;
    variable.in_results = in_results;
    return variable;
  }

  bool LayOutUnknowns() {
    ir::ResolvedModel& model = reduction_.model;
    model.states.clear();
    model.algebraics.clear();
    state_of_variable_.assign(graph_.variable_count(), UINT32_MAX);
    algebraic_of_variable_.assign(graph_.variable_count(), UINT32_MAX);
    const std::size_t state_count = working_.states.size();
    auto add_state = [&](std::uint32_t v, bool in_results) {
      state_of_variable_[v] = static_cast<std::uint32_t>(model.states.size());
      model.states.push_back(ReducedVariable(v, ir::VarKind::State, in_results));
    };
    auto add_algebraic = [&](std::uint32_t v, bool in_results) {
      algebraic_of_variable_[v] = static_cast<std::uint32_t>(model.algebraics.size());
      model.algebraics.push_back(ReducedVariable(v, ir::VarKind::Algebraic, in_results));
    };
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      bool promoted = system_.unknowns[graph_.unknown_of_variable[v]].kind == DaeUnknown::Kind::Defined;
      if (promoted && graph_.order_of_variable[v] == 0 && Integrated(v)) {
        diagnostics_.Emit(UnknownVariable(working_, system_.unknowns[graph_.unknown_of_variable[v]]).span,
                          DiagnosticId::IndexReductionIntegratesDefined, VariableName(v), working_.name);
        return false;
      }
    }
    for (std::uint32_t u = 0; u < state_count; ++u) {
      if (Integrated(variable_of_unknown_[u])) add_state(variable_of_unknown_[u], true);
    }
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      if (graph_.order_of_variable[v] == 0 && graph_.unknown_of_variable[v] < state_count) continue;
      if (Integrated(v)) add_state(v, graph_.order_of_variable[v] == 0);
    }
    for (std::uint32_t s = 0; s < selection_.sets.size(); ++s) {
      const DerivativeSet& set = selection_.sets[s];
      ir::StateSetInfo info;
      info.constraint_count = static_cast<std::uint32_t>(set.equations.size());
      for (std::size_t i = 0; i < set.state_count(); ++i) {
        info.states.push_back(static_cast<std::uint32_t>(model.states.size()));
        ir::Variable variable;
        variable.name = "stateset" + std::to_string(s + 1) + ".s[" + std::to_string(i) + "]";
        variable.kind = ir::VarKind::State;
        variable.span = working_.span;
        variable.in_results = false;
        model.states.push_back(std::move(variable));
      }
      model.state_sets.push_back(std::move(info));
    }
    // Demoted states, then the model's algebraics and promoted values, then introduced derivatives.
    for (int pass = 0; pass < 3; ++pass) {
      for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
        if (Integrated(v) || LeafIsStateDerivative(v)) continue;
        std::uint32_t unknown = graph_.unknown_of_variable[v];
        bool own = graph_.order_of_variable[v] == 0;
        if (own && system_.unknowns[unknown].kind == DaeUnknown::Kind::Defined) continue;
        int wanted = !own ? 2 : unknown < state_count ? 0 : 1;
        if (pass == wanted) add_algebraic(v, own);
      }
    }
    return true;
  }

  // v is the derivative of an integrated variable: its leaf is that state's Derivative.
  bool LeafIsStateDerivative(std::uint32_t v) const {
    std::uint32_t integral = graph_.integral_of_variable[v];
    return integral != kNoDerivative && Integrated(integral) && !Integrated(v);
  }

  ir::ExprId ReducedLeaf(ir::ExprGraph& graph, std::uint32_t v) const {
    if (Integrated(v)) return graph.Leaf(ir::Op::State, state_of_variable_[v]);
    if (LeafIsStateDerivative(v)) {
      return graph.Leaf(ir::Op::Derivative, state_of_variable_[graph_.integral_of_variable[v]]);
    }
    const DaeUnknown& unknown = system_.unknowns[graph_.unknown_of_variable[v]];
    if (graph_.order_of_variable[v] == 0 && unknown.kind == DaeUnknown::Kind::Defined) {
      return graph.Leaf(ir::Op::Defined, unknown.index);
    }
    return graph.Leaf(ir::Op::Algebraic, algebraic_of_variable_[v]);
  }

  void AddResidual(ir::ExprId residual, SourceSpan span) {
    ir::Equation equation;
    equation.form = ir::EquationForm::Residual;
    equation.rhs = residual;
    equation.span = span;
    equation.target_span = span;
    reduction_.model.equations.push_back(equation);
  }

  std::uint32_t AddOutput(const std::string& name, ir::ExprId value) {
    ir::ResolvedModel& model = reduction_.model;
    ir::Variable variable;
    variable.name = name;
    variable.kind = ir::VarKind::Output;
    variable.span = model.span;
    variable.in_results = false;
    std::uint32_t index = static_cast<std::uint32_t>(model.defined.size());
    model.defined.push_back(std::move(variable));
    ir::Equation equation;
    equation.form = ir::EquationForm::Definition;
    equation.target_kind = ir::VarKind::Output;
    equation.target = index;
    equation.rhs = value;
    equation.span = model.span;
    equation.target_span = model.span;
    model.equations.push_back(equation);
    return index;
  }

  std::uint32_t AddInput(const std::string& name, double start, symbolic::Engine& engine) {
    ir::ResolvedModel& model = reduction_.model;
    ir::Variable variable;
    variable.name = name;
    variable.kind = ir::VarKind::Input;
    variable.span = model.span;
    variable.in_results = false;
    variable.start = engine.Number(start);
    model.inputs.push_back(std::move(variable));
    return static_cast<std::uint32_t>(model.inputs.size() - 1);
  }

  void BuildEquations(symbolic::Engine& engine) {
    ir::ResolvedModel& model = reduction_.model;
    ir::ExprGraph& graph = engine.graph();
    std::unordered_map<ir::ExprId, ir::ExprId> reduced_leaf;
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) reduced_leaf[working_leaf_[v]] = ReducedLeaf(graph, v);
    auto remap = [&](ir::ExprId root) {
      return engine.Substitute(root, [&](ir::ExprId leaf) {
        auto found = reduced_leaf.find(leaf);
        return found == reduced_leaf.end() ? ir::kNoExpr : found->second;
      });
    };
    model.equations.clear();
    for (const ir::Equation& equation : working_.equations) {
      if (equation.form != ir::EquationForm::Definition) continue;
      ir::Equation definition = equation;
      definition.rhs = remap(equation.rhs);
      model.equations.push_back(definition);
    }
    reduced_expression_.resize(graph_.equation_count());
    for (std::uint32_t e = 0; e < graph_.equation_count(); ++e) {
      reduced_expression_[e] = remap(expression_[e]);
      bool definition = graph_.integral_of_equation[e] == kNoDerivative &&
                        system_.unknowns[row_of_equation_[e]].kind == DaeUnknown::Kind::Defined;
      if (!definition) AddResidual(reduced_expression_[e], EquationSpan(e));
    }
    // An integrated derivative is a state of its own, equal to its integral's derivative.
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      std::uint32_t integral = graph_.integral_of_variable[v];
      if (!Integrated(v) || integral == kNoDerivative) continue;
      CDPM_CHECK(Integrated(integral), "the integral of an integrated derivative is integrated too");
      AddResidual(engine.Sub(graph.Leaf(ir::Op::Derivative, state_of_variable_[integral]),
                             graph.Leaf(ir::Op::State, state_of_variable_[v])),
                  UnknownVariable(working_, system_.unknowns[graph_.unknown_of_variable[v]]).span);
    }
    std::vector<std::uint32_t> explicit_order;
    for (const EvaluationBlock& block : system_.explicit_blocks) explicit_order.push_back(block.members[0].index);
    StartValues start(model, explicit_order);
    for (std::uint32_t s = 0; s < selection_.sets.size(); ++s) BuildStateSet(engine, start, s);
  }

  // s_i = sum_j A_ij value(c_j) and s_i' = sum_j A_ij c_j, and the outputs the run chooses by.
  void BuildStateSet(symbolic::Engine& engine, StartValues& start, std::uint32_t s) {
    ir::ResolvedModel& model = reduction_.model;
    ir::ExprGraph& graph = engine.graph();
    const DerivativeSet& set = selection_.sets[s];
    ir::StateSetInfo& info = model.state_sets[s];
    const std::string prefix = "stateset" + std::to_string(s + 1);
    const std::size_t n = set.candidates.size(), k = set.state_count();
    std::vector<ir::ExprId> values, derivatives;
    for (std::uint32_t c : set.candidates) {
      std::uint32_t integral = graph_.integral_of_variable[c];
      info.candidate_names.push_back(VariableName(integral));
      // Rather dummies: higher derivatives, then unknowns the user gave no start value,
      // so that the states the run starts from are the values the user gave.
      bool given = graph_.order_of_variable[integral] == 0 &&
                   UnknownVariable(working_, system_.unknowns[graph_.unknown_of_variable[integral]]).start_given;
      info.dummy_preference.push_back(static_cast<int>(2 * graph_.order_of_variable[c]) + (given ? 0 : 1));
      values.push_back(ReducedLeaf(graph, integral));
      derivatives.push_back(ReducedLeaf(graph, c));
    }
    for (std::uint32_t e : set.equations) info.constraint_names.push_back(EquationName(e));
    // G, and the choice of states at the start values: the model's own A,
    // which the run starts from and then chooses again with the real values.
    std::vector<ir::ExprId> jacobian;
    std::vector<double> jacobian_at_start;
    for (std::uint32_t e : set.equations) {
      for (std::size_t j = 0; j < n; ++j) {
        jacobian.push_back(engine.Derivative(reduced_expression_[e], derivatives[j]));
        jacobian_at_start.push_back(start.Value(jacobian.back()));
      }
    }
    runtime::StateChoice choice =
        runtime::ChooseStates(jacobian_at_start, set.equations.size(), n, info.dummy_preference);
    for (std::size_t i = 0; i < k; ++i) model.states[info.states[i]].start = StartOf(graph, values[choice.states[i]]);
    for (std::size_t i = 0; i < k; ++i) {
      ir::ExprId value_sum = engine.Zero(), derivative_sum = engine.Zero();
      for (std::size_t j = 0; j < n; ++j) {
        std::uint32_t input = AddInput(prefix + ".A[" + std::to_string(i) + "," + std::to_string(j) + "]",
                                       choice.states[i] == j ? 1.0 : 0.0, engine);
        info.selection_inputs.push_back(input);
        ir::ExprId a = graph.Leaf(ir::Op::Input, input);
        value_sum = engine.Add(value_sum, engine.Mul(a, values[j]));
        derivative_sum = engine.Add(derivative_sum, engine.Mul(a, derivatives[j]));
      }
      ir::ExprId state = graph.Leaf(ir::Op::State, info.states[i]);
      AddResidual(engine.Sub(state, value_sum), model.span);
      AddResidual(engine.Sub(graph.Leaf(ir::Op::Derivative, info.states[i]), derivative_sum), model.span);
    }
    for (std::size_t j = 0; j < n; ++j) {
      std::uint32_t integral = graph_.integral_of_variable[set.candidates[j]];
      // A state's start value is the user's to keep; an algebraic's is a guess.
      bool state = system_.unknowns[graph_.unknown_of_variable[integral]].differential();
      bool written = UnknownVariable(working_, system_.unknowns[graph_.unknown_of_variable[integral]]).start_given;
      ir::ExprId given =
          graph_.order_of_variable[integral] == 0 && state && written ? StartOf(graph, values[j]) : ir::kNoExpr;
      info.start_outputs.push_back(given == ir::kNoExpr ? UINT32_MAX
                                                        : AddOutput(prefix + ".start[" + std::to_string(j) + "]", given));
      info.value_outputs.push_back(AddOutput(prefix + ".value[" + std::to_string(j) + "]", values[j]));
      info.derivative_outputs.push_back(AddOutput(prefix + ".derivative[" + std::to_string(j) + "]", derivatives[j]));
    }
    for (std::size_t r = 0; r < set.equations.size(); ++r) {
      for (std::size_t j = 0; j < n; ++j) {
        info.jacobian_outputs.push_back(AddOutput(prefix + ".G[" + std::to_string(r) + "," + std::to_string(j) + "]",
                                                  jacobian[r * n + j]));
      }
    }
  }

  // The start value of the unknown a reduced leaf stands for.
  ir::ExprId StartOf(const ir::ExprGraph& graph, ir::ExprId leaf) const {
    const ir::Node& node = graph.node(leaf);
    const ir::ResolvedModel& model = reduction_.model;
    switch (node.op) {
      case ir::Op::State: return model.states[node.index].start;
      case ir::Op::Derivative: return model.states[node.index].ddt_guess;
      case ir::Op::Algebraic: return model.algebraics[node.index].start;
      case ir::Op::Constant: case ir::Op::Time: case ir::Op::Parameter: case ir::Op::Input: case ir::Op::Defined:
#include "compiler/ir/operation_cases.inc"
        break;
    }
    return ir::kNoExpr;
  }

  // Each residual equation belongs to one unknown (a state through its
  // derivative, or an algebraic): a perfect matching on the leaves they read.
  bool AssignEquations() {
    ir::ResolvedModel& model = reduction_.model;
    const std::uint32_t states = static_cast<std::uint32_t>(model.states.size());
    const std::uint32_t unknowns = states + static_cast<std::uint32_t>(model.algebraics.size());
    // What each defined value involves, through the defined values it reads.
    std::vector<std::vector<std::uint32_t>> defined_involves(model.defined.size());
    std::vector<std::uint32_t> definition_of(model.defined.size(), UINT32_MAX);
    for (std::uint32_t e = 0; e < model.equations.size(); ++e) {
      if (model.equations[e].form == ir::EquationForm::Definition) definition_of[model.equations[e].target] = e;
    }
    ir::ExprVisitedSet visited;
    std::vector<ir::ExprId> reachable;
    auto leading = [&](ir::ExprId root, std::vector<std::uint32_t>& out, bool follow_defined) {
      ir::ReachableNodes(model.graph, root, visited, reachable);
      std::vector<ir::ExprId> nodes = reachable;
      for (ir::ExprId id : nodes) {
        const ir::Node& node = model.graph.node(id);
        if (node.op == ir::Op::Derivative) out.push_back(node.index);
        if (node.op == ir::Op::Algebraic) out.push_back(states + node.index);
        if (node.op == ir::Op::Defined && follow_defined) {
          const std::vector<std::uint32_t>& involved = defined_involves[node.index];
          out.insert(out.end(), involved.begin(), involved.end());
        }
      }
    };
    for (const EvaluationBlock& block : system_.explicit_blocks) {
      std::uint32_t d = block.members[0].index;
      leading(model.equations[definition_of[d]].rhs, defined_involves[d], true);
    }
    BipartiteGraph bipartite;
    bipartite.right_count = unknowns;
    std::vector<std::uint32_t> residual_equations;
    for (std::uint32_t e = 0; e < model.equations.size(); ++e) {
      if (model.equations[e].form != ir::EquationForm::Residual) continue;
      residual_equations.push_back(e);
      std::vector<std::uint32_t> row;
      leading(model.equations[e].rhs, row, true);
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      bipartite.adjacent.insert(bipartite.adjacent.end(), row.begin(), row.end());
      bipartite.offsets.push_back(static_cast<std::uint32_t>(bipartite.adjacent.size()));
    }
    bipartite.left_count = static_cast<std::uint32_t>(residual_equations.size());
    Matching matching = MaximumMatching(bipartite);
    if (!matching.perfect()) return false;
    for (std::uint32_t k = 0; k < residual_equations.size(); ++k) {
      ir::Equation& equation = model.equations[residual_equations[k]];
      std::uint32_t unknown = matching.right_of_left[k];
      equation.target_kind = unknown < states ? ir::VarKind::State : ir::VarKind::Algebraic;
      equation.target = unknown < states ? unknown : unknown - states;
    }
    return true;
  }

  void Report(const PantelidesResult& pantelides) {
    for (std::uint32_t e = 0; e < row_of_equation_.size(); ++e) {
      std::uint32_t times = 0;
      for (std::uint32_t at = graph_.derivative_of_equation[e]; at != kNoDerivative; at = graph_.derivative_of_equation[at]) {
        ++times;
      }
      if (times > 0) reduction_.report.differentiated.push_back({system_.equation_of[row_of_equation_[e]], times});
    }
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      if (selection_.dummy[v]) reduction_.report.dummies.push_back(VariableName(v));
    }
    for (const ir::Variable& state : reduction_.model.states) {
      if (state.in_results) reduction_.report.fixed_states.push_back(state.name);
    }
    for (const ir::StateSetInfo& set : reduction_.model.state_sets) {
      reduction_.report.choices.push_back({set.candidate_names, set.constraint_names, set.states.size()});
    }
    reduction_.report.explanation = Explain(pantelides);
  }

  std::string Explain(const PantelidesResult& pantelides) const {
    auto variables = [&](const std::vector<std::uint32_t>& items) {
      std::string text;
      for (std::uint32_t v : items) text += (text.empty() ? "" : ", ") + VariableName(v);
      return text;
    };
    auto equations = [&](const std::vector<std::uint32_t>& items) {
      std::string text;
      for (std::uint32_t e : items) text += (text.empty() ? "'" : ", '") + EquationName(e) + "'";
      return text;
    };
    std::string text = "  index reduction of model " + working_.name + " (Pantelides, then dummy derivatives):\n";
    text += "    unknowns: ";
    std::vector<std::uint32_t> originals;
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      bool own = graph_.order_of_variable[v] == 0 ||
                 (graph_.order_of_variable[v] == 1 && system_.unknowns[graph_.unknown_of_variable[v]].differential());
      if (own) originals.push_back(v);
    }
    text += variables(originals) + "\n";
    for (std::size_t k = 0; k < pantelides.steps.size(); ++k) {
      const PantelidesStep& step = pantelides.steps[k];
      text += "    step " + std::to_string(k + 1) + ": '" + EquationName(step.equation) +
              "' finds no highest derivative left to determine";
      text += step.variables.empty() ? " (it involves none)" : " (it competes for " + variables(step.variables) + ")";
      text += "; differentiate " + equations(step.equations);
      if (!step.variables.empty()) text += ", and so " + variables(step.variables) + " gain a derivative";
      text += "\n";
    }
    text += "    matching of every equation to the highest derivative it determines:\n";
    for (std::uint32_t v = 0; v < graph_.variable_count(); ++v) {
      std::uint32_t e = pantelides.equation_of_variable[v];
      if (e == kNoDerivative) continue;
      text += "      '" + EquationName(e) + "' -> " + VariableName(v) + "\n";
    }
    for (const DerivativeSet& group : selection_.fixed) {
      text += "    " + equations(group.equations) + ": as many derivatives as equations, so " +
              variables(group.candidates) + " are dummy derivatives (solved as algebraic unknowns)\n";
    }
    for (const DerivativeSet& group : selection_.sets) {
      std::vector<std::uint32_t> integrals;
      for (std::uint32_t c : group.candidates) integrals.push_back(graph_.integral_of_variable[c]);
      text += "    " + equations(group.equations) + " determine " + std::to_string(group.equations.size()) + " of " +
              variables(group.candidates) + "; which ones depends on the solution, so " +
              std::to_string(group.state_count()) + " of " + variables(integrals) +
              (group.state_count() == 1 ? " is chosen as the state" : " are chosen as the states") + " while the model runs\n";
    }
    std::string fixed;
    for (const ir::Variable& state : reduction_.model.states) {
      if (state.in_results) fixed += (fixed.empty() ? "" : ", ") + state.name;
    }
    text += "    states in every choice: " + (fixed.empty() ? std::string("none") : fixed) + "\n";
    text += "    structural index " + std::to_string(reduction_.report.index) + "\n";
    return text;
  }

  const ir::ResolvedModel& working_;
  const ResidualSystem& system_;
  DiagnosticEngine& diagnostics_;
  DerivativeGraph graph_;
  DummySelection selection_;
  IndexReduction reduction_;
  std::vector<std::uint32_t> variable_of_unknown_;
  std::vector<std::uint32_t> row_of_equation_;  // model equations of the graph: their residual row
  std::vector<ir::ExprId> working_leaf_;       // per variable
  std::unordered_map<ir::ExprId, std::uint32_t> variable_of_leaf_;
  std::vector<ir::ExprId> expression_;          // per graph equation, over working leaves
  std::vector<ir::ExprId> reduced_expression_;  // the same over the reduced model's leaves
  std::vector<std::uint32_t> state_of_variable_, algebraic_of_variable_;
};

}  // namespace

std::optional<IndexReduction> ReduceIndex(const ir::ResolvedModel& working, const ResidualSystem& system,
                                          DiagnosticEngine& diagnostics) {
  return Reducer(working, system, diagnostics).Run();
}

}  // namespace cdpm::analysis
