#include "compiler/codegen/model_plan.h"

#include <algorithm>
#include <map>
#include <set>
#include "cdpm/check.h"

#include "compiler/analysis/node_names.h"
#include "compiler/codegen/work_layout.h"
#include "compiler/symbolic/differentiate.h"
#include "compiler/symbolic/loop_matrix.h"

namespace cdpm::codegen {

using analysis::AnalysedModel;
using analysis::NodeRef;
using ir::ExprId;
using ir::kNoExpr;
using ir::Op;

Slot ModelPlan::LeafSlot(const ir::Node& leaf) const {
  switch (leaf.op) {
    case Op::Parameter: return {Buffer::P, leaf.index};
    case Op::Input: return {Buffer::U, leaf.index};
    case Op::State: return state_value.at(leaf.index);
    case Op::Derivative: return state_derivative.at(leaf.index);
    case Op::Algebraic: return algebraic_value.at(leaf.index);
    case Op::Defined: return defined_value.at(leaf.index);
    case Op::Constant: case Op::Time:
      CDPM_UNREACHABLE("constants and time have no storage");
#include "compiler/ir/operation_cases.inc"
      CDPM_UNREACHABLE("only leaves that have storage reach LeafSlot");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

std::optional<Slot> ModelPlan::ReadSlot(ExprId id, bool derived_in_slots) const {
  const ir::Node& node = graph.node(id);
  if (node.op == Op::Constant || node.op == Op::Time) return std::nullopt;
  if (derived_in_slots && id < derived_slot.size() && derived_slot[id] != kNotDerived)
    return Slot{Buffer::P, static_cast<std::uint32_t>(shell.parameter_count + derived_slot[id])};
  if (ir::IsLeaf(node.op)) return LeafSlot(node);
  return std::nullopt;
}

namespace {

// Calls `visit` with every expression a step evaluates (kNoExpr included).
template <typename Visit>
void ForEachRoot(const Step& step, Visit&& visit) {
  visit(step.assign.value);
  visit(step.assign.cj_term);
  if (step.loop) {
    for (ExprId id : step.loop->matrix) visit(id);
    for (ExprId id : step.loop->vector) visit(id);
    for (ExprId id : step.loop->solutions) visit(id);
    visit(step.loop->determinant);
  }
  if (step.repeat) {
    for (const Assignment& assignment : step.repeat->body) {
      visit(assignment.value);
      visit(assignment.cj_term);
    }
  }
}

constexpr std::int64_t kNotAnUnknown = -1;
// Right-hand sides per factorisation of a loop's sensitivity matrix: bounds
// the stack the generated solve uses, whatever the number of states.
constexpr std::size_t kSensitivityColumnsPerSolve = 64;

// A row of the Jacobian or of a total derivative: (variable, derivative), sorted by variable.
using SparseRow = std::vector<std::pair<std::uint32_t, ExprId>>;

class Planner {
 public:
  Planner(const AnalysedModel& analysed, bool with_jacobians, const SourceManager* sources)
      : analysed_(analysed), model_(analysed.model), with_jacobians_(with_jacobians), sources_(sources) {
    plan_.graph = model_.graph;
    plan_.symbol_prefix = "cdpm_" + model_.name + "_";
  }

  ModelPlan Run() {
    DescribeInterface();
    LayOutStorage();
    if (analysed_.form == analysis::EvaluationForm::Dae) {
      PlanDaeResidual();
      if (with_jacobians_) PlanDaeJacobian();
    } else {
      PlanOdeRhs();
      if (with_jacobians_) PlanOdeJacobian();
    }
    HoistParameterExpressions();
    PlanInitialize();
    plan_.shell.parameter_storage = plan_.shell.parameter_count + plan_.derived.size();
    return std::move(plan_);
  }

 private:
  bool dae() const { return analysed_.form == analysis::EvaluationForm::Dae; }
  std::size_t n() const { return plan_.shell.unknown_count; }

  void DescribeInterface();
  void DescribeStateSets();  // index reduction's run-time state choices
  void DescribeEvents();     // event lowering's crossings and the when clauses
  std::string Location(SourceSpan span) const;
  void DescribeUnknowns();
  void IndexEquations();
  std::string EquationLocation(ir::VarKind kind, std::uint32_t index) const;
  std::string GuessHint(const NodeRef& member) const;
  void LayOutStorage();
  void PlanOdeRhs();
  void PlanOdeJacobian();
  void PlanDaeResidual();
  void PlanDaeJacobian();
  void HoistParameterExpressions();
  void PlanInitialize();

  ExprId LeafOf(const NodeRef& ref) { return plan_.graph.Leaf(analysis::LeafOp(ref), ref.index); }
  Slot SlotOf(const NodeRef& ref) const {
    switch (ref.kind) {
      case NodeRef::Kind::Derivative: return plan_.state_derivative.at(ref.index);
      case NodeRef::Kind::Defined: return plan_.defined_value.at(ref.index);
      case NodeRef::Kind::Algebraic: return plan_.algebraic_value.at(ref.index);
    }
    CDPM_UNREACHABLE("a NodeRef::Kind out of range");
  }
  const ir::Variable& MemberVariable(const NodeRef& ref) const {
    switch (ref.kind) {
      case NodeRef::Kind::Derivative: return model_.states.at(ref.index);
      case NodeRef::Kind::Defined: return model_.defined.at(ref.index);
      case NodeRef::Kind::Algebraic: return model_.algebraics.at(ref.index);
    }
    CDPM_UNREACHABLE("a NodeRef::Kind out of range");
  }
  // The start guess a Newton member's variable gives: an algebraic's start, a
  // state's `ddt`, an output's or var's start; kNoExpr for none.
  ExprId StartGuessOf(const NodeRef& ref) const {
    switch (ref.kind) {
      case NodeRef::Kind::Derivative: return model_.states.at(ref.index).ddt_guess;
      case NodeRef::Kind::Defined: return model_.defined.at(ref.index).start;
      case NodeRef::Kind::Algebraic: return model_.algebraics.at(ref.index).start;
    }
    CDPM_UNREACHABLE("a NodeRef::Kind out of range");
  }
  void Assign(std::vector<Step>& steps, Slot target, ExprId value, ExprId defines = kNoExpr,
              std::int64_t unless_preset = -1) {
    Step step;
    step.assign = {target, value, kNoExpr, defines, unless_preset};
    steps.push_back(std::move(step));
  }
  LoopSolve PlanLoop(const analysis::EvaluationBlock& block);
  void DescribeNewtonLoop(const analysis::EvaluationBlock& block, LoopSolve& loop);
  template <typename VariableOf, typename TotalOf>
  SparseRow TotalDerivative(ExprId rhs, VariableOf variable_of, TotalOf total_of);
  template <typename VariableOf, typename TotalOf>
  std::vector<SparseRow> LoopTotalDerivatives(const analysis::EvaluationBlock& block, VariableOf variable_of,
                                              TotalOf total_of);
  ExprId SensitivityLeaf();
  void EmitJacobianEntries(std::vector<std::tuple<std::uint32_t, std::uint32_t, ExprId, ExprId>> entries);

  const AnalysedModel& analysed_;
  const ir::ResolvedModel& model_;
  ModelPlan plan_;
  symbolic::Engine engine_{plan_.graph};
  std::vector<std::int64_t> output_of_defined_;
  std::vector<std::int64_t> unknown_of_state_, unknown_of_algebraic_, unknown_of_defined_;
  // ODE form of a DAE: the position in `out` of each algebraic that is a result column.
  std::vector<std::int64_t> output_of_algebraic_;
  std::uint32_t loop_count_ = 0;
  bool with_jacobians_;
  const SourceManager* sources_;
  static constexpr std::uint32_t kNoEquation = UINT32_MAX;
  std::vector<std::uint32_t> equation_of_state_, equation_of_algebraic_, equation_of_defined_;  // into model_.equations
  // Each Newton loop's first guesses: work memory offset, one expression per member.
  std::vector<std::pair<std::uint32_t, std::vector<ExprId>>> newton_starts_;
};

void Planner::DescribeInterface() {
  runtime::CompiledModel& shell = plan_.shell;
  shell.name = model_.name;
  shell.dae = dae();
  shell.parameter_count = model_.parameters.size();
  for (const ir::Variable& parameter : model_.parameters) shell.parameter_names.push_back(parameter.name);
  for (const ir::Variable& input : model_.inputs) shell.input_names.push_back(input.name);
  shell.input_count = model_.inputs.size();

  output_of_defined_.assign(model_.defined.size(), kNotAnUnknown);
  for (std::size_t k = 0; k < model_.defined.size(); ++k) {
    if (model_.defined[k].kind != ir::VarKind::Output) continue;
    output_of_defined_[k] = static_cast<std::int64_t>(shell.output_names.size());
    shell.output_names.push_back(model_.defined[k].name);
  }
  // Solved as an ODE, a DAE computes its algebraics in the evaluation: those
  // that are results follow the outputs in `out`.
  output_of_algebraic_.assign(model_.algebraics.size(), kNotAnUnknown);
  if (!dae()) {
    for (std::size_t a = 0; a < model_.algebraics.size(); ++a) {
      if (!model_.algebraics[a].in_results) continue;
      output_of_algebraic_[a] = static_cast<std::int64_t>(shell.output_names.size());
      shell.output_names.push_back(model_.algebraics[a].name);
    }
  }
  shell.output_count = shell.output_names.size();

  unknown_of_state_.assign(model_.states.size(), kNotAnUnknown);
  unknown_of_algebraic_.assign(model_.algebraics.size(), kNotAnUnknown);
  unknown_of_defined_.assign(model_.defined.size(), kNotAnUnknown);
  if (dae()) {
    for (std::size_t j = 0; j < analysed_.unknowns.size(); ++j) {
      const analysis::DaeUnknown& unknown = analysed_.unknowns[j];
      auto position = static_cast<std::int64_t>(j);
      switch (unknown.kind) {
        case analysis::DaeUnknown::Kind::State:
          unknown_of_state_.at(unknown.index) = position;
          shell.unknown_names.push_back(model_.states.at(unknown.index).name);
          break;
        case analysis::DaeUnknown::Kind::Algebraic:
          unknown_of_algebraic_.at(unknown.index) = position;
          shell.unknown_names.push_back(model_.algebraics.at(unknown.index).name);
          break;
        case analysis::DaeUnknown::Kind::Defined:
          unknown_of_defined_.at(unknown.index) = position;
          shell.unknown_names.push_back(model_.defined.at(unknown.index).name);
          break;
      }
      shell.differential_ids.push_back(unknown.differential() ? 1.0 : 0.0);
    }
  } else {
    for (std::size_t j = 0; j < model_.states.size(); ++j) {
      unknown_of_state_[j] = static_cast<std::int64_t>(j);
      shell.unknown_names.push_back(model_.states[j].name);
      shell.differential_ids.push_back(1.0);
    }
  }
  shell.unknown_count = shell.unknown_names.size();
  DescribeUnknowns();

  // Columns: states, then algebraics, then outputs, each in declaration order.
  using Column = runtime::ResultColumn;
  for (std::size_t j = 0; j < model_.states.size(); ++j) {
    if (!model_.states[j].in_results) continue;
    shell.columns.push_back({Column::Source::Unknown, static_cast<std::uint32_t>(unknown_of_state_[j]), model_.states[j].name});
  }
  for (std::size_t a = 0; a < model_.algebraics.size(); ++a) {
    if (!model_.algebraics[a].in_results) continue;
    if (dae()) {
      shell.columns.push_back(
          {Column::Source::Unknown, static_cast<std::uint32_t>(unknown_of_algebraic_[a]), model_.algebraics[a].name});
    } else {
      shell.columns.push_back(
          {Column::Source::Output, static_cast<std::uint32_t>(output_of_algebraic_[a]), model_.algebraics[a].name});
    }
  }
  for (std::size_t k = 0; k < model_.defined.size(); ++k) {
    if (output_of_defined_[k] == kNotAnUnknown || !model_.defined[k].in_results) continue;
    shell.columns.push_back({Column::Source::Output, static_cast<std::uint32_t>(output_of_defined_[k]), model_.defined[k].name});
  }
  // Then the discrete variables, held in u (the relations' memories are not results).
  for (std::size_t i = 0; i < model_.inputs.size(); ++i) {
    if (model_.inputs[i].kind != ir::VarKind::Discrete || !model_.inputs[i].in_results) continue;
    shell.columns.push_back({Column::Source::Input, static_cast<std::uint32_t>(i), model_.inputs[i].name});
    shell.discrete_inputs.push_back(static_cast<std::uint32_t>(i));
  }
  DescribeStateSets();
  DescribeEvents();
}

// "ball.cdpm:9:10", or "" without sources or a span.
std::string Planner::Location(SourceSpan span) const {
  if (sources_ == nullptr || !span.valid()) return "";
  const LineColumn where = sources_->ResolveBegin(span);
  return sources_->file(span.file).path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

// Positions in the instance's arrays: a hidden output's in `out`, a memory's
// or discrete's in u (an input's index is its u position), a reinit target's in y.
void Planner::DescribeEvents() {
  const auto output = [&](std::uint32_t defined) {
    CDPM_CHECK(output_of_defined_.at(defined) != kNotAnUnknown, "event lowering's hidden values are outputs");
    return static_cast<std::uint32_t>(output_of_defined_[defined]);
  };
  for (const ir::CrossingInfo& info : model_.crossings) {
    runtime::ZeroCrossing crossing;
    crossing.function_output = output(info.function_output);
    crossing.memory_input = info.memory_input;
    crossing.strict = info.strict;
    crossing.time_sign = info.time_sign;
    crossing.text = info.text;
    crossing.location = Location(info.span);
    plan_.shell.crossings.push_back(std::move(crossing));
  }
  for (std::size_t k = 0; k < model_.when_clauses.size(); ++k) {
    const ir::WhenClause& info = model_.when_clauses[k];
    runtime::WhenClause clause;
    clause.condition_output = output(info.condition_output);
    clause.location = Location(info.span);
    clause.text = sources_ != nullptr && info.condition_span.valid()
                      ? "when " + analysis::EquationText(*sources_, info.condition_span)
                      : "when clause " + std::to_string(k + 1);
    for (const ir::WhenAction& action : info.actions) {
      if (action.kind == ir::WhenAction::Kind::Terminate) {
        clause.terminates = true;
        clause.terminate_reason = action.reason;
        continue;
      }
      runtime::WhenAction described;
      described.value_output = output(action.value_output);
      if (action.kind == ir::WhenAction::Kind::Reinit) {
        described.kind = runtime::WhenAction::Kind::Reinit;
        CDPM_CHECK(unknown_of_state_.at(action.target) != kNotAnUnknown, "a reinit's target is a state, in y");
        described.target = static_cast<std::uint32_t>(unknown_of_state_[action.target]);
        described.target_name = model_.states[action.target].name;
      } else {
        described.kind = runtime::WhenAction::Kind::Assign;
        described.target = action.target;
        described.target_name = model_.inputs.at(action.target).name;
      }
      clause.actions.push_back(std::move(described));
    }
    plan_.shell.when_clauses.push_back(std::move(clause));
  }
}

void Planner::DescribeStateSets() {
  auto positions = [](const std::vector<std::uint32_t>& indices, const std::vector<std::int64_t>& position_of) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t index : indices) {
      CDPM_CHECK(position_of.at(index) != kNotAnUnknown, "a state set's states are unknowns and its values outputs");
      out.push_back(static_cast<std::uint32_t>(position_of[index]));
    }
    return out;
  };
  for (const ir::StateSetInfo& set : model_.state_sets) {
    runtime::StateSet described;
    described.candidate_names = set.candidate_names;
    described.constraint_names = set.constraint_names;
    described.constraint_count = set.constraint_count;
    described.state_unknowns = positions(set.states, unknown_of_state_);
    described.value_outputs = positions(set.value_outputs, output_of_defined_);
    described.derivative_outputs = positions(set.derivative_outputs, output_of_defined_);
    described.jacobian_outputs = positions(set.jacobian_outputs, output_of_defined_);
    described.selection_inputs = set.selection_inputs;
    described.dummy_preference = set.dummy_preference;
    for (std::uint32_t start : set.start_outputs) {
      described.start_outputs.push_back(start == UINT32_MAX ? runtime::kNoStart
                                                            : static_cast<std::uint32_t>(output_of_defined_.at(start)));
    }
    plan_.shell.state_sets.push_back(std::move(described));
  }
}

// Where the equation of an unknown or defined value is, for failure messages.
std::string Planner::EquationLocation(ir::VarKind kind, std::uint32_t index) const {
  if (sources_ == nullptr) return "";
  const std::vector<std::uint32_t>& of = kind == ir::VarKind::State       ? equation_of_state_
                                         : kind == ir::VarKind::Algebraic ? equation_of_algebraic_
                                                                          : equation_of_defined_;
  if (index >= of.size() || of[index] == kNoEquation) return "";
  const SourceSpan span = model_.equations[of[index]].span;
  if (!span.valid()) return "";
  const LineColumn where = sources_->ResolveBegin(span);
  return sources_->file(span.file).path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

void Planner::IndexEquations() {
  equation_of_state_.assign(model_.states.size(), kNoEquation);
  equation_of_algebraic_.assign(model_.algebraics.size(), kNoEquation);
  equation_of_defined_.assign(model_.defined.size(), kNoEquation);
  for (std::uint32_t e = 0; e < model_.equations.size(); ++e) {
    const ir::Equation& equation = model_.equations[e];
    std::vector<std::uint32_t>& of = equation.form == ir::EquationForm::Definition ? equation_of_defined_
                                     : equation.target_kind == ir::VarKind::State  ? equation_of_state_
                                                                                   : equation_of_algebraic_;
    if (equation.target < of.size()) of[equation.target] = e;
  }
}

namespace {

// A declaration as the user would write it to give `variable` a guess: `what` is "(start = ...)" or " = ...".
std::string DeclarationHint(const char* kind, const ir::Variable& variable, const char* what) {
  const std::string name = variable.array_name.empty() ? variable.name : variable.array_name + "[...]";
  return std::string(kind) + " " + name + what;
}

const char* DefinedKindName(const ir::Variable& variable) {
  return variable.kind == ir::VarKind::Output ? "output" : "var";
}

}  // namespace

// How to give a loop member its Newton start guess.
std::string Planner::GuessHint(const NodeRef& member) const {
  if (member.kind == NodeRef::Kind::Derivative) return DeclarationHint("state", model_.states.at(member.index), "(ddt = ...)");
  if (member.kind == NodeRef::Kind::Algebraic) return DeclarationHint("algebraic", model_.algebraics.at(member.index), " = ...");
  const ir::Variable& variable = model_.defined.at(member.index);
  return DeclarationHint(DefinedKindName(variable), variable, "(start = ...)");
}

void Planner::DescribeUnknowns() {
  IndexEquations();
  runtime::CompiledModel& shell = plan_.shell;
  shell.unknown_equations.assign(n(), "");
  shell.unknown_guesses.assign(n(), "");
  for (std::uint32_t j = 0; j < model_.states.size(); ++j) {
    auto position = static_cast<std::size_t>(unknown_of_state_[j]);
    shell.unknown_equations[position] = EquationLocation(ir::VarKind::State, j);
    shell.unknown_guesses[position] = DeclarationHint("state", model_.states[j], dae() ? "(ddt = ...)" : " = ...");
  }
  for (std::uint32_t a = 0; a < model_.algebraics.size(); ++a) {
    if (unknown_of_algebraic_[a] == kNotAnUnknown) continue;
    auto position = static_cast<std::size_t>(unknown_of_algebraic_[a]);
    shell.unknown_equations[position] = EquationLocation(ir::VarKind::Algebraic, a);
    shell.unknown_guesses[position] = DeclarationHint("algebraic", model_.algebraics[a], " = ...");
  }
  for (std::uint32_t k = 0; k < model_.defined.size(); ++k) {
    if (unknown_of_defined_[k] == kNotAnUnknown) continue;
    auto position = static_cast<std::size_t>(unknown_of_defined_[k]);
    shell.unknown_equations[position] = EquationLocation(model_.defined[k].kind, k);
    shell.unknown_guesses[position] = DeclarationHint(DefinedKindName(model_.defined[k]), model_.defined[k], "(start = ...)");
  }
}

void Planner::LayOutStorage() {
  auto unknown = [](Buffer buffer, std::int64_t index) { return Slot{buffer, static_cast<std::uint32_t>(index)}; };
  for (std::size_t j = 0; j < model_.states.size(); ++j) {
    std::int64_t position = unknown_of_state_[j];
    CDPM_CHECK(position != kNotAnUnknown, "every state is one of the DAE unknowns");
    plan_.state_value.push_back(unknown(Buffer::Y, position));
    plan_.state_derivative.push_back(dae() ? unknown(Buffer::Yp, position) : unknown(Buffer::F, position));
  }
  for (std::size_t a = 0; a < model_.algebraics.size(); ++a) {
    if (!dae()) {
      // The ODE form of a DAE solves it in the evaluation.
      plan_.algebraic_value.push_back(output_of_algebraic_[a] != kNotAnUnknown
                                          ? unknown(Buffer::Out, output_of_algebraic_[a])
                                          : unknown(Buffer::Scratch, static_cast<std::int64_t>(plan_.scratch_count++)));
      continue;
    }
    std::int64_t position = unknown_of_algebraic_[a];
    CDPM_CHECK(position != kNotAnUnknown, "every algebraic is one of the DAE unknowns");
    plan_.algebraic_value.push_back(unknown(Buffer::Y, position));
  }
  for (std::size_t k = 0; k < model_.defined.size(); ++k) {
    if (unknown_of_defined_[k] != kNotAnUnknown) {
      plan_.defined_value.push_back(unknown(Buffer::Y, unknown_of_defined_[k]));
    } else if (output_of_defined_[k] != kNotAnUnknown) {
      plan_.defined_value.push_back(unknown(Buffer::Out, output_of_defined_[k]));
    } else {
      plan_.defined_value.push_back(unknown(Buffer::Scratch, static_cast<std::int64_t>(plan_.scratch_count++)));
    }
  }
}

LoopSolve Planner::PlanLoop(const analysis::EvaluationBlock& block) {
  using Plan = analysis::LoopSolve;
  CDPM_CHECK(block.solve != Plan::None, "every loop block has the analysis's plan (analysis::PlanLoop)");
  LoopSolve loop;
  loop.id = loop_count_++;
  const std::size_t size = block.members.size();
  for (const NodeRef& member : block.members) loop.members.push_back(SlotOf(member));
  loop.mode = block.solve == Plan::SymbolicElimination ? LoopSolve::Mode::Elimination
              : block.solve == Plan::DenseLu           ? LoopSolve::Mode::Linear
                                                       : LoopSolve::Mode::Newton;
  loop.matrix.assign(size * size, plan_.graph.Constant(0.0));
  for (const analysis::MatrixEntry& entry : block.matrix) loop.matrix.at(entry.row * size + entry.col) = entry.value;
  loop.vector = block.vector;
  loop.solutions = block.solution;
  loop.determinant = block.determinant;
  if (loop.mode == LoopSolve::Mode::Newton) DescribeNewtonLoop(block, loop);
  return loop;
}

// A Newton loop's place in the work memory, its first guesses (a defined
// member's `start`, a `.ddt` member's state's `ddt`, else 0) and what a
// failure message says about it.
void Planner::DescribeNewtonLoop(const analysis::EvaluationBlock& block, LoopSolve& loop) {
  loop.guess_offset = static_cast<std::uint32_t>(plan_.guess_count);
  plan_.guess_count += block.members.size();
  loop.newton_number = static_cast<std::uint32_t>(plan_.shell.newton_loops.size());
  runtime::NewtonLoop& described = plan_.shell.newton_loops.emplace_back();
  std::vector<ExprId>& starts = newton_starts_.emplace_back(loop.guess_offset, std::vector<ExprId>{}).second;
  for (const NodeRef& member : block.members) {
    const ir::Variable& variable = MemberVariable(member);
    const ir::VarKind kind = member.kind == NodeRef::Kind::Derivative  ? ir::VarKind::State
                             : member.kind == NodeRef::Kind::Algebraic ? ir::VarKind::Algebraic
                                                                        : variable.kind;
    described.members.push_back(member.kind == NodeRef::Kind::Derivative ? variable.name + ".ddt" : variable.name);
    described.equations.push_back(EquationLocation(kind, member.index));
    described.guesses.push_back(GuessHint(member));
    const ExprId start = StartGuessOf(member);
    starts.push_back(start == kNoExpr ? plan_.graph.Constant(0.0) : start);
  }
}

void Planner::PlanOdeRhs() {
  std::size_t steps = 0;
  for (const analysis::EvaluationBlock& block : analysed_.blocks) steps += block.is_loop ? 1 : block.members.size();
  plan_.evaluate.reserve(steps);
  for (const analysis::EvaluationBlock& block : analysed_.blocks) {
    if (block.is_loop) {
      Step step;
      step.kind = Step::Kind::Loop;
      step.loop = std::make_shared<const LoopSolve>(PlanLoop(block));
      plan_.evaluate.push_back(std::move(step));
      continue;
    }
    for (std::size_t i = 0; i < block.members.size(); ++i)
      Assign(plan_.evaluate, SlotOf(block.members[i]), block.rhs.at(i), LeafOf(block.members[i]));
  }
}

void Planner::PlanDaeResidual() {
  for (const analysis::EvaluationBlock& block : analysed_.explicit_blocks) {
    CDPM_CHECK(!block.is_loop, "a DAE's explicit blocks are not loops");
    for (std::size_t i = 0; i < block.members.size(); ++i)
      Assign(plan_.evaluate, SlotOf(block.members[i]), block.rhs.at(i), LeafOf(block.members[i]));
  }
  for (std::size_t i = 0; i < analysed_.residuals.size(); ++i)
    Assign(plan_.evaluate, {Buffer::F, static_cast<std::uint32_t>(i)}, analysed_.residuals[i]);
  // Promoted outputs live in y; the runtime reads every output from `out`.
  for (std::size_t k = 0; k < model_.defined.size(); ++k) {
    if (unknown_of_defined_[k] == kNotAnUnknown || output_of_defined_[k] == kNotAnUnknown) continue;
    Assign(plan_.evaluate, {Buffer::Out, static_cast<std::uint32_t>(output_of_defined_[k])},
           plan_.graph.Leaf(Op::Defined, static_cast<std::uint32_t>(k)));
  }
}

template <typename VariableOf, typename TotalOf>
SparseRow Planner::TotalDerivative(ExprId rhs, VariableOf variable_of, TotalOf total_of) {
  // (variable, term) in the order found; a stable sort groups each variable's
  // terms without reordering them, and a flat vector allocates once per row.
  SparseRow terms;
  for (const symbolic::LeafPartial& partial : engine_.LeafPartials(rhs)) {
    const ir::Node leaf = plan_.graph.node(partial.leaf);
    std::int64_t variable = variable_of(leaf);
    if (variable != kNotAnUnknown) {
      terms.emplace_back(static_cast<std::uint32_t>(variable), partial.value);
    } else if (const SparseRow* total = total_of(leaf)) {
      for (const auto& [inner, derivative] : *total) terms.emplace_back(inner, engine_.Mul(partial.value, derivative));
    }
  }
  std::stable_sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  SparseRow row;
  std::vector<ExprId> parts;
  for (std::size_t first = 0; first < terms.size();) {
    std::size_t last = first;
    parts.clear();
    while (last < terms.size() && terms[last].first == terms[first].first) parts.push_back(terms[last++].second);
    ExprId sum = plan_.graph.Balanced(Op::Add, parts);
    if (!engine_.IsZero(sum)) row.emplace_back(terms[first].first, sum);
    first = last;
  }
  return row;
}

void Planner::EmitJacobianEntries(std::vector<std::tuple<std::uint32_t, std::uint32_t, ExprId, ExprId>> entries) {
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return std::make_pair(std::get<0>(a), std::get<1>(a)) < std::make_pair(std::get<0>(b), std::get<1>(b));
  });
  runtime::SparsityPattern& pattern = plan_.shell.jacobian_pattern;
  pattern.column_starts.assign(n() + 1, 0);
  pattern.row_indices.reserve(pattern.row_indices.size() + entries.size());
  plan_.dense_positions.reserve(plan_.dense_positions.size() + entries.size());
  plan_.jacobian.reserve(plan_.jacobian.size() + entries.size());
  for (const auto& [column, row, value, cj_term] : entries) {
    ++pattern.column_starts[column + 1];
    Step step;
    step.assign.target = {Buffer::Jac, static_cast<std::uint32_t>(pattern.row_indices.size())};
    pattern.row_indices.push_back(row);
    plan_.dense_positions.push_back(static_cast<std::int64_t>(column) * static_cast<std::int64_t>(n()) + row);
    step.assign.value = value;
    step.assign.cj_term = cj_term;
    plan_.jacobian.push_back(std::move(step));
  }
  for (std::size_t j = 0; j < n(); ++j) pattern.column_starts[j + 1] += pattern.column_starts[j];
  plan_.has_jacobian = true;
}

ExprId Planner::SensitivityLeaf() {
  auto index = static_cast<std::uint32_t>(plan_.defined_value.size());
  plan_.defined_value.push_back({Buffer::Scratch, static_cast<std::uint32_t>(plan_.scratch_count++)});
  return plan_.graph.Leaf(Op::Defined, index);
}

// A solved loop z = h(y, z) by implicit differentiation: (I - dh/dz) dz/dy =
// dh/dy at the solved z, where dh/dy already carries earlier blocks' totals;
// a block of residuals F(y, z) = 0 likewise: dF/dz dz/dy = -dF/dy.
// Linear steps solve for every column the loop depends on, a group of columns
// per factorisation, and fail as the loop solve does when the matrix is
// singular. The inverse of an irreducible matrix is full, so each member
// depends on every one of those columns.
template <typename VariableOf, typename TotalOf>
std::vector<SparseRow> Planner::LoopTotalDerivatives(const analysis::EvaluationBlock& block, VariableOf variable_of,
                                                     TotalOf total_of) {
  const std::size_t size = block.members.size();
  std::vector<ExprId> member_leaves;
  for (const NodeRef& member : block.members) member_leaves.push_back(LeafOf(member));
  // The loop solve's own matrix, rebuilt from the equations (hash-consing
  // returns the analysis's nodes): a hand-made plan cannot hide a singular one.
  const bool residual_block = !block.residuals.empty();
  std::vector<ExprId> matrix(size * size, engine_.Zero());
  for (const symbolic::MatrixEntry& entry :
       residual_block ? symbolic::ResidualJacobian(engine_, block.residuals, member_leaves)
                      : symbolic::IdentityMinusJacobian(engine_, block.rhs, member_leaves))
    matrix[entry.row * size + entry.col] = entry.value;
  std::vector<std::map<std::uint32_t, ExprId>> by_y(size);
  std::set<std::uint32_t> column_set;  // of y
  for (std::size_t i = 0; i < size; ++i) {
    // The members' own totals are still empty, so this is the part through y and earlier blocks.
    const ExprId row = residual_block ? block.residuals[i] : block.rhs[i];
    for (const auto& [column, value] : TotalDerivative(row, variable_of, total_of)) {
      by_y[i].emplace(column, residual_block ? engine_.Neg(value) : value);
      column_set.insert(column);
    }
  }
  std::vector<SparseRow> totals(size);
  const std::vector<std::uint32_t> columns(column_set.begin(), column_set.end());
  for (std::size_t first = 0; first < columns.size(); first += kSensitivityColumnsPerSolve) {
    Step step;
    step.kind = Step::Kind::Loop;
    LoopSolve sensitivity;
    sensitivity.mode = LoopSolve::Mode::Linear;
    sensitivity.matrix = matrix;
    const std::size_t last = std::min(columns.size(), first + kSensitivityColumnsPerSolve);
    sensitivity.columns = static_cast<std::uint32_t>(last - first);
    for (std::size_t c = first; c < last; ++c) {
      for (std::size_t i = 0; i < size; ++i) {
        auto found = by_y[i].find(columns[c]);
        sensitivity.vector.push_back(found == by_y[i].end() ? engine_.Zero() : found->second);
        ExprId leaf = SensitivityLeaf();
        sensitivity.members.push_back(plan_.LeafSlot(plan_.graph.node(leaf)));
        totals[i].emplace_back(columns[c], leaf);
      }
    }
    step.loop = std::make_shared<const LoopSolve>(std::move(sensitivity));
    plan_.jacobian.push_back(std::move(step));
  }
  return totals;
}

void Planner::PlanOdeJacobian() {
  std::vector<SparseRow> derivative_total(model_.states.size()), defined_total(model_.defined.size()),
      algebraic_total(model_.algebraics.size());
  auto variable_of = [](const ir::Node& leaf) -> std::int64_t {
    return leaf.op == Op::State ? static_cast<std::int64_t>(leaf.index) : kNotAnUnknown;
  };
  auto total_of = [&](const ir::Node& leaf) -> const SparseRow* {
    if (leaf.op == Op::Derivative) return &derivative_total.at(leaf.index);
    if (leaf.op == Op::Defined) return &defined_total.at(leaf.index);
    if (leaf.op == Op::Algebraic) return &algebraic_total.at(leaf.index);
    return nullptr;
  };
  auto total_row = [&](const NodeRef& member) -> SparseRow& {
    switch (member.kind) {
      case NodeRef::Kind::Derivative: return derivative_total.at(member.index);
      case NodeRef::Kind::Defined: return defined_total.at(member.index);
      case NodeRef::Kind::Algebraic: return algebraic_total.at(member.index);
    }
    CDPM_UNREACHABLE("a NodeRef::Kind out of range");
  };
  for (const analysis::EvaluationBlock& block : analysed_.blocks) {
    if (block.is_loop) {
      std::vector<SparseRow> totals = LoopTotalDerivatives(block, variable_of, total_of);
      for (std::size_t i = 0; i < block.members.size(); ++i) total_row(block.members[i]) = std::move(totals[i]);
      continue;
    }
    total_row(block.members.at(0)) = TotalDerivative(block.rhs.at(0), variable_of, total_of);
  }
  std::vector<std::tuple<std::uint32_t, std::uint32_t, ExprId, ExprId>> entries;
  for (std::uint32_t i = 0; i < derivative_total.size(); ++i)
    for (const auto& [column, value] : derivative_total[i]) entries.emplace_back(column, i, value, kNoExpr);
  EmitJacobianEntries(std::move(entries));
}

void Planner::PlanDaeJacobian() {
  const std::int64_t size = static_cast<std::int64_t>(n());
  std::vector<SparseRow> defined_total(model_.defined.size());
  auto variable_of = [&](const ir::Node& leaf) -> std::int64_t {
    switch (leaf.op) {
      case Op::State: return unknown_of_state_.at(leaf.index);
      case Op::Derivative: return size + unknown_of_state_.at(leaf.index);
      case Op::Algebraic: return unknown_of_algebraic_.at(leaf.index);
      case Op::Defined: return unknown_of_defined_.at(leaf.index);
      case Op::Constant: case Op::Time: case Op::Parameter: case Op::Input: return kNotAnUnknown;
#include "compiler/ir/operation_cases.inc"
        CDPM_UNREACHABLE("partials are taken with respect to leaves only");
    }
    CDPM_UNREACHABLE("an ir::Op out of range");
  };
  auto total_of = [&](const ir::Node& leaf) -> const SparseRow* {
    return leaf.op == Op::Defined ? &defined_total.at(leaf.index) : nullptr;
  };
  for (const analysis::EvaluationBlock& block : analysed_.explicit_blocks)
    defined_total.at(block.members.at(0).index) = TotalDerivative(block.rhs.at(0), variable_of, total_of);

  std::vector<std::tuple<std::uint32_t, std::uint32_t, ExprId, ExprId>> entries;
  for (std::uint32_t i = 0; i < analysed_.residuals.size(); ++i) {
    std::map<std::uint32_t, std::pair<ExprId, ExprId>> columns;  // column -> (d/dy, d/dyp)
    for (const auto& [variable, value] : TotalDerivative(analysed_.residuals[i], variable_of, total_of)) {
      bool by_yp = static_cast<std::int64_t>(variable) >= size;
      std::uint32_t column = by_yp ? variable - static_cast<std::uint32_t>(size) : variable;
      auto [it, inserted] = columns.try_emplace(column, engine_.Zero(), kNoExpr);
      (by_yp ? it->second.second : it->second.first) = value;
    }
    for (const auto& [column, parts] : columns) entries.emplace_back(column, i, parts.first, parts.second);
  }
  EmitJacobianEntries(std::move(entries));
}

void Planner::HoistParameterExpressions() {
  const ir::ExprGraph& graph = plan_.graph;
  std::vector<bool> parameter_only(graph.size(), false);
  for (ExprId id = 0; id < graph.size(); ++id) {
    const ir::Node& node = graph.node(id);
    if (node.op == Op::Constant || node.op == Op::Parameter) {
      parameter_only[id] = true;
    } else if (!ir::IsLeaf(node.op)) {
      bool all = true;
      for (int i = 0; i < ir::Arity(node.op); ++i) all = all && parameter_only[node.operands[i]];
      parameter_only[id] = all;
    }
  }
  std::vector<bool> seen(graph.size(), false);
  std::vector<ExprId> hoisted;
  auto visit = [&](ExprId root) {
    std::vector<ExprId> pending{root};
    while (!pending.empty()) {
      ExprId id = pending.back();
      pending.pop_back();
      if (id == kNoExpr || seen[id]) continue;
      seen[id] = true;
      const ir::Node& node = graph.node(id);
      if (ir::IsLeaf(node.op)) continue;
      if (parameter_only[id] && !ir::IsTruthValued(node.op)) {
        hoisted.push_back(id);
        continue;
      }
      for (int i = 0; i < ir::Arity(node.op); ++i) pending.push_back(node.operands[i]);
    }
  };
  for (const std::vector<Step>* steps : {&plan_.evaluate, &plan_.jacobian}) {
    for (const Step& step : *steps) ForEachRoot(step, visit);
  }
  std::sort(hoisted.begin(), hoisted.end());
  plan_.derived_slot.assign(graph.size(), ModelPlan::kNotDerived);
  for (ExprId id : hoisted) {
    plan_.derived_slot[id] = static_cast<std::uint32_t>(plan_.derived.size());
    plan_.derived.push_back(id);
  }
}

void Planner::PlanInitialize() {
  std::vector<std::uint32_t> order = model_.parameter_order;
  if (order.size() != model_.parameters.size()) {
    order.resize(model_.parameters.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  }
  const ExprId zero = plan_.graph.Constant(0.0);
  auto or_zero = [zero](ExprId id) { return id == kNoExpr ? zero : id; };
  for (std::uint32_t i : order) Assign(plan_.initialize, {Buffer::P, i}, or_zero(model_.parameters[i].start), kNoExpr, i);
  const auto pc = static_cast<std::uint32_t>(plan_.shell.parameter_count);
  for (std::uint32_t k = 0; k < plan_.derived.size(); ++k) Assign(plan_.initialize, {Buffer::P, pc + k}, plan_.derived[k]);

  std::vector<ExprId> start(n(), zero), ddt_guess(n(), zero);
  for (std::size_t j = 0; j < model_.states.size(); ++j) {
    start[static_cast<std::size_t>(unknown_of_state_[j])] = or_zero(model_.states[j].start);
    ddt_guess[static_cast<std::size_t>(unknown_of_state_[j])] = or_zero(model_.states[j].ddt_guess);
  }
  for (std::size_t a = 0; a < model_.algebraics.size(); ++a) {
    if (unknown_of_algebraic_[a] == kNotAnUnknown) continue;  // solved in the evaluation: a start guess
    start[static_cast<std::size_t>(unknown_of_algebraic_[a])] = or_zero(model_.algebraics[a].start);
  }
  // A defined value promoted to a DAE unknown starts at its `start`, IDACalcIC's guess.
  for (std::size_t k = 0; k < model_.defined.size(); ++k)
    if (unknown_of_defined_[k] != kNotAnUnknown)
      start[static_cast<std::size_t>(unknown_of_defined_[k])] = or_zero(model_.defined[k].start);
  // One buffer at a time, so that runs of constants become one table-driven loop.
  for (std::uint32_t j = 0; j < n(); ++j) Assign(plan_.initialize, {Buffer::Y, j}, start[j], kNoExpr, pc + j);
  for (std::uint32_t j = 0; j < n(); ++j) Assign(plan_.initialize, {Buffer::Yp, j}, ddt_guess[j], kNoExpr, pc + j);
  const auto inputs_at = pc + static_cast<std::uint32_t>(n());
  for (std::uint32_t k = 0; k < model_.inputs.size(); ++k)
    Assign(plan_.initialize, {Buffer::U, k}, or_zero(model_.inputs[k].start), kNoExpr, inputs_at + k);
  // A new start: every Newton loop starts from its members' first guesses.
  for (const auto& [offset, starts] : newton_starts_)
    for (std::uint32_t i = 0; i < starts.size(); ++i) Assign(plan_.initialize, {Buffer::Work, offset + i}, starts[i]);
}

// The node ids counted so far: a stamp per node, so that starting a new chunk
// forgets them all at once, without a hash set's allocation per node.
class SeenNodes {
 public:
  explicit SeenNodes(std::size_t nodes) : stamps_(nodes, 0) {}
  void Forget() { ++generation_; }
  bool Insert(ExprId id) {
    if (stamps_[id] == generation_) return false;
    stamps_[id] = generation_;
    return true;
  }

 private:
  std::vector<std::uint32_t> stamps_;
  std::uint32_t generation_ = 1;
};

std::size_t CountNew(const ir::ExprGraph& graph, const Step& step, SeenNodes& seen, std::vector<ExprId>& pending) {
  std::size_t count = 0;
  pending.clear();
  ForEachRoot(step, [&](ExprId root) { pending.push_back(root); });
  while (!pending.empty()) {
    ExprId id = pending.back();
    pending.pop_back();
    if (id == kNoExpr || !seen.Insert(id)) continue;
    ++count;
    const ir::Node& node = graph.node(id);
    for (int i = 0; i < ir::Arity(node.op); ++i) pending.push_back(node.operands[i]);
  }
  return count + (step.repeat ? step.repeat->body.size() : 1);  // the stores
}

}  // namespace

ModelPlan PlanModel(const AnalysedModel& analysed, bool with_jacobians, const SourceManager* sources) {
  return Planner(analysed, with_jacobians, sources).Run();
}

std::vector<std::span<const Step>> SplitIntoChunks(const ir::ExprGraph& graph, std::span<const Step> steps,
                                                   std::size_t budget) {
  std::vector<std::span<const Step>> chunks;
  SeenNodes seen(graph.size());
  std::vector<ExprId> pending;
  std::size_t first = 0, used = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (k > first && used >= budget) {
      chunks.push_back(steps.subspan(first, k - first));
      seen.Forget();
      first = k;
      used = 0;
    }
    used += CountNew(graph, steps[k], seen, pending);
  }
  if (first < steps.size()) chunks.push_back(steps.subspan(first));
  return chunks;
}

std::size_t CountNodes(const ir::ExprGraph& graph, std::span<const Step> steps) {
  SeenNodes seen(graph.size());
  std::vector<ExprId> pending;
  std::size_t count = 0;
  for (const Step& step : steps) count += CountNew(graph, step, seen, pending);
  return count;
}

}  // namespace cdpm::codegen
