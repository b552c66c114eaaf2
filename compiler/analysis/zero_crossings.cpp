#include "compiler/analysis/zero_crossings.h"

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cdpm/check.h"
#include "compiler/analysis/node_names.h"
#include "compiler/analysis/start_values.h"
#include "compiler/ir/expression_walk.h"

namespace cdpm::analysis {
namespace {

using ir::ExprId;
using ir::kNoExpr;
using ir::Op;

bool IsOrdering(Op op) { return op == Op::Less || op == Op::LessEqual || op == Op::Greater || op == Op::GreaterEqual; }

// The operations event lowering rewrites.
bool IsLowered(Op op) {
  return IsOrdering(op) || op == Op::Abs || op == Op::Sign || op == Op::Min || op == Op::Max || op == Op::NoEvent;
}

class EventLowering {
 public:
  explicit EventLowering(ir::ResolvedModel& model)
      : model_(model), graph_(model.graph), original_size_(static_cast<ExprId>(model.graph.size())) {}

  void Run() {
    MarkVarying();
    lowered_.assign(original_size_, kNoExpr);
    live_.assign(original_size_, kNoExpr);
    const std::size_t equation_count = model_.equations.size();
    for (std::size_t e = 0; e < equation_count; ++e) {
      span_ = model_.equations[e].span;
      const ExprId rhs = Rebuild(model_.equations[e].rhs, false);
      model_.equations[e].rhs = rhs;
    }
    // In a condition a kink needs no crossing of its own: the relation that
    // reads it has one. (Equations come first, so a kink they share has one.)
    in_equations_ = false;
    for (std::size_t k = 0; k < model_.when_clauses.size(); ++k) LowerWhen(k);
  }

 private:
  // varying_[id]: node `id` can change between events, because it reads a
  // state, algebraic, derivative or time, directly or through defined values.
  // A reverse breadth-first search from those leaves, over the operand edges
  // and the edge from each defined value's right-hand side to its leaf.
  void MarkVarying() {
    std::vector<ExprId> definition(model_.defined.size(), kNoExpr);
    for (const ir::Equation& equation : model_.equations) {
      if (equation.form == ir::EquationForm::Definition) definition.at(equation.target) = equation.rhs;
    }
    const auto for_each_use = [&](auto&& visit) {  // visit(used, user)
      for (ExprId id = 0; id < original_size_; ++id) {
        const ir::Node& node = graph_.node(id);
        for (int k = 0; k < ir::Arity(node.op); ++k) visit(node.operands[k], id);
        if (node.op == Op::Defined && definition.at(node.index) != kNoExpr) visit(definition[node.index], id);
      }
    };
    std::vector<std::uint32_t> starts(original_size_ + 1, 0);
    for_each_use([&](ExprId used, ExprId) { ++starts[used + 1]; });
    for (ExprId id = 0; id < original_size_; ++id) starts[id + 1] += starts[id];
    std::vector<ExprId> users(starts.back());
    std::vector<std::uint32_t> filled(starts.begin(), starts.end() - 1);
    for_each_use([&](ExprId used, ExprId user) { users[filled[used]++] = user; });

    varying_.assign(original_size_, false);
    std::vector<ExprId> pending;
    for (ExprId id = 0; id < original_size_; ++id) {
      const Op op = graph_.node(id).op;
      if (op == Op::State || op == Op::Algebraic || op == Op::Derivative || op == Op::Time) {
        varying_[id] = true;
        pending.push_back(id);
      }
    }
    while (!pending.empty()) {
      const ExprId id = pending.back();
      pending.pop_back();
      for (std::uint32_t k = starts[id]; k < starts[id + 1]; ++k) {
        if (varying_[users[k]]) continue;
        varying_[users[k]] = true;
        pending.push_back(users[k]);
      }
    }
  }

  // `root` with its switching relations replaced by their memories, or, when
  // `live` (inside noEvent, or in an action value), only without noEvent.
  // Iterative, so that a deep expression cannot overflow the stack.
  ExprId Rebuild(ExprId root, bool live) {
    struct Pending {
      ExprId id;
      bool live;
      bool expanded;
    };
    std::vector<Pending> pending{{root, live, false}};
    while (!pending.empty()) {
      Pending& top = pending.back();
      const ExprId id = top.id;
      const bool in_live = top.live;
      std::vector<ExprId>& memo = in_live ? live_ : lowered_;
      const ir::Node node = graph_.node(id);
      if (memo[id] != kNoExpr) {
        pending.pop_back();
        continue;
      }
      if (ir::IsLeaf(node.op)) {
        memo[id] = id;
        pending.pop_back();
        continue;
      }
      const bool operands_live = in_live || node.op == Op::NoEvent;
      if (!top.expanded) {
        top.expanded = true;
        // The last pushed is lowered first: crossings are numbered left to right.
        for (int k = ir::Arity(node.op) - 1; k >= 0; --k) pending.push_back({node.operands[k], operands_live, false});
        continue;
      }
      pending.pop_back();
      const std::vector<ExprId>& operand_memo = operands_live ? live_ : lowered_;
      ExprId operands[3] = {kNoExpr, kNoExpr, kNoExpr};
      for (int k = 0; k < ir::Arity(node.op); ++k) operands[k] = operand_memo[node.operands[k]];
      memo[id] = in_live ? Relive(node, operands) : Lower(id, node, operands);
    }
    return (live ? live_ : lowered_)[root];
  }

  ExprId Relive(const ir::Node& node, const ExprId (&operands)[3]) {
    if (node.op == Op::NoEvent) return operands[0];
    return graph_.Make(node.op, operands[0], operands[1], operands[2]);
  }

  // One node outside noEvent, given its operands already lowered.
  ExprId Lower(ExprId id, const ir::Node& node, const ExprId (&operands)[3]) {
    const ExprId a = operands[0], b = operands[1];
    const ExprId x = node.operands[0], y = node.operands[1];
    if (!varying_[id] || !IsLowered(node.op) || node.op == Op::NoEvent) return Relive(node, operands);
    const ExprId zero = graph_.Constant(0), one = graph_.Constant(1);
    if (IsOrdering(node.op)) return Memory(id, a, b, "");
    // abs, min and max are continuous: their kink gets a crossing, so a step
    // ends there, but their value stays live, so that sqrt(max(v, 0)) never
    // sees the held branch's negative value inside a step past the kink.
    if (node.op == Op::Abs) {
      if (in_equations_) Memory(graph_.Make(Op::GreaterEqual, x, zero), a, zero, ExprText(model_, id));
      return Relive(node, operands);
    }
    if (node.op == Op::Sign) {  // x > 0 ? 1 : (x < 0 ? -1 : 0), as ir::Apply
      const std::string context = ExprText(model_, id);
      const ExprId positive = Memory(graph_.Make(Op::Greater, x, zero), a, zero, context);
      const ExprId negative = Memory(graph_.Make(Op::Less, x, zero), a, zero, context);
      return graph_.Make(Op::Select, positive, one, graph_.Make(Op::Select, negative, graph_.Constant(-1), zero));
    }
    if (node.op == Op::Min || node.op == Op::Max) {  // the switch of ir::Apply's y < x ? y : x (y > x for max)
      const Op picks_y = node.op == Op::Min ? Op::Less : Op::Greater;
      if (in_equations_) Memory(graph_.Make(picks_y, y, x), b, a, ExprText(model_, id));
      return Relive(node, operands);
    }
    CDPM_UNREACHABLE("IsLowered lists the operations Lower rewrites");
  }

  // The memory read of the ordering `relation` (a node over the original
  // operands: its identity), whose operands lowered are `a` and `b`; the
  // first read creates its crossing. `context` names the builtin it comes
  // from, if any.
  ExprId Memory(ExprId relation, ExprId a, ExprId b, const std::string& context) {
    auto [found, inserted] = crossing_of_.try_emplace(relation, 0);
    if (!inserted) return graph_.Leaf(Op::Input, model_.crossings[found->second].memory_input);
    found->second = static_cast<std::uint32_t>(model_.crossings.size());

    const ir::Node node = graph_.node(relation);
    const Op op = node.op;
    const bool less = op == Op::Less || op == Op::LessEqual;
    ir::CrossingInfo crossing;
    crossing.strict = op == Op::Less || op == Op::Greater;
    crossing.text = ExprText(model_, relation) + (context.empty() ? "" : " in " + context);
    crossing.span = span_;
    const std::string name = "$crossing[" + std::to_string(model_.crossings.size()) + "]";
    ExprId function = kNoExpr;
    const ExprId left = node.operands[0], right = node.operands[1];
    if (graph_.node(left).op == Op::Time && !IsVarying(right)) {  // time < T: -1; time > T: +1
      crossing.time_sign = less ? -1 : 1;
      function = b;
    } else if (graph_.node(right).op == Op::Time && !IsVarying(left)) {  // T < time: +1; T > time: -1
      crossing.time_sign = less ? 1 : -1;
      function = a;
    } else {
      function = less ? Difference(b, a) : Difference(a, b);
    }
    crossing.memory_input = AddMemory(name);
    crossing.function_output = AddHiddenOutput(name + (crossing.time_sign != 0 ? ".time" : ".g"), function, span_);
    model_.crossings.push_back(std::move(crossing));
    return graph_.Leaf(Op::Input, model_.crossings.back().memory_input);
  }

  // Nodes made by lowering are constants or relations, never operands of others.
  bool IsVarying(ExprId id) const { return id < original_size_ ? varying_[id] : !graph_.IsConstant(id); }

  ExprId Difference(ExprId p, ExprId q) {
    const auto is_zero = [&](ExprId id) { return graph_.IsConstant(id) && graph_.node(id).value == 0; };
    if (is_zero(q)) return p;
    if (is_zero(p)) return graph_.Make(Op::Neg, q);
    return graph_.Make(Op::Sub, p, q);
  }

  std::uint32_t AddMemory(const std::string& name) {
    ir::Variable memory;
    memory.name = name;
    memory.kind = ir::VarKind::Discrete;
    memory.span = span_;
    memory.start = graph_.Constant(0);
    memory.in_results = false;
    model_.inputs.push_back(std::move(memory));
    return static_cast<std::uint32_t>(model_.inputs.size() - 1);
  }

  std::uint32_t AddHiddenOutput(const std::string& name, ExprId value, SourceSpan span) {
    ir::Variable output;
    output.name = name;
    output.kind = ir::VarKind::Output;
    output.span = span;
    output.in_results = false;
    model_.defined.push_back(std::move(output));
    const auto index = static_cast<std::uint32_t>(model_.defined.size() - 1);
    ir::Equation equation;
    equation.form = ir::EquationForm::Definition;
    equation.target_kind = ir::VarKind::Output;
    equation.target = index;
    equation.rhs = value;
    equation.span = span;
    equation.target_span = span;
    model_.equations.push_back(equation);
    return index;
  }

  void LowerWhen(std::size_t k) {
    ir::WhenClause& clause = model_.when_clauses[k];
    const std::string prefix = "$when[" + std::to_string(k) + "]";
    span_ = clause.condition_span.valid() ? clause.condition_span : clause.span;
    clause.condition = Rebuild(clause.condition, false);
    const ExprId truth = graph_.Make(Op::Select, clause.condition, graph_.Constant(1), graph_.Constant(0));
    clause.condition_output = AddHiddenOutput(prefix + ".condition", truth, clause.span);
    for (std::size_t j = 0; j < clause.actions.size(); ++j) {
      ir::WhenAction& action = clause.actions[j];
      if (action.kind == ir::WhenAction::Kind::Terminate) continue;
      action.value = Rebuild(action.value, true);
      action.value_output = AddHiddenOutput(prefix + ".action[" + std::to_string(j) + "]", action.value, action.span);
    }
  }

  ir::ResolvedModel& model_;
  ir::ExprGraph& graph_;
  const ExprId original_size_;  // nodes of the graph before lowering: the memo tables' size
  std::vector<bool> varying_;
  std::vector<ExprId> lowered_, live_;  // by original node: its lowered form outside and inside noEvent
  std::unordered_map<ExprId, std::uint32_t> crossing_of_;  // ordering node -> index into model_.crossings
  SourceSpan span_;  // the equation or `when` being lowered
  bool in_equations_ = true;  // false while lowering `when` conditions
};

}  // namespace

bool MayHaveEvents(const ir::ResolvedModel& model) {
  if (!model.when_clauses.empty()) return true;
  for (ExprId id = 0; id < model.graph.size(); ++id) {
    if (IsLowered(model.graph.node(id).op)) return true;
  }
  return false;
}

namespace {

// The defined values each after those it reads; values in a cycle are left
// out (StartValues takes them as 0, their Newton guess).
std::vector<std::uint32_t> DefinedOrder(const ir::ResolvedModel& model) {
  std::vector<ExprId> definition(model.defined.size(), kNoExpr);
  for (const ir::Equation& equation : model.equations) {
    if (equation.form == ir::EquationForm::Definition) definition.at(equation.target) = equation.rhs;
  }
  ir::ExprVisitedSet visited;
  visited.Reset(model.graph.size());
  std::vector<ExprId> reachable;
  auto reads = [&](std::uint32_t d) {
    std::vector<std::uint32_t> out;
    if (definition[d] == kNoExpr) return out;
    reachable.clear();
    visited.Reset(model.graph.size());
    ir::ReachableNodes(model.graph, definition[d], visited, reachable);
    for (ExprId id : reachable) {
      if (model.graph.node(id).op == Op::Defined) out.push_back(model.graph.node(id).index);
    }
    return out;
  };
  enum : std::uint8_t { kNew, kOpen, kDone };
  std::vector<std::uint8_t> state(model.defined.size(), kNew);
  std::vector<std::uint32_t> order;
  for (std::uint32_t root = 0; root < model.defined.size(); ++root) {
    if (state[root] != kNew) continue;
    std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> stack;
    stack.emplace_back(root, reads(root));
    state[root] = kOpen;
    while (!stack.empty()) {
      auto& [d, pending] = stack.back();
      if (pending.empty()) {
        state[d] = kDone;
        if (definition[d] != kNoExpr) order.push_back(d);
        stack.pop_back();
        continue;
      }
      const std::uint32_t next = pending.back();
      pending.pop_back();
      if (state[next] != kNew) continue;  // done, or a cycle
      state[next] = kOpen;
      stack.emplace_back(next, reads(next));
    }
  }
  return order;
}

// Each memory's start value: its relation's truth at the model's start values,
// repeated while one memory's start changes another's relation. The run sets
// the memories again from the real start; this only keeps its first
// evaluation on the branches the start is on (a Newton loop started on the
// wrong branch of a held relation can fail before the run has begun).
void SettleMemoryStarts(ir::ResolvedModel& model) {
  const std::vector<std::uint32_t> order = DefinedOrder(model);
  std::vector<ExprId> definition(model.defined.size(), kNoExpr);
  for (const ir::Equation& equation : model.equations) {
    if (equation.form == ir::EquationForm::Definition) definition.at(equation.target) = equation.rhs;
  }
  constexpr int kMaxPasses = 8;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    StartValues start(model, order);
    bool changed = false;
    for (const ir::CrossingInfo& crossing : model.crossings) {
      const double value = start.Value(definition.at(crossing.function_output));
      const double g = crossing.time_sign != 0 ? crossing.time_sign * (0.0 - value) : value;
      const double truth = (crossing.strict ? g > 0 : g >= 0) ? 1.0 : 0.0;
      ExprId& memory_start = model.inputs.at(crossing.memory_input).start;
      if (model.graph.node(memory_start).value == truth) continue;
      memory_start = model.graph.Constant(truth);
      changed = true;
    }
    if (!changed) return;
  }
}

}  // namespace

void LowerEvents(ir::ResolvedModel& model) {
  if (!MayHaveEvents(model)) return;
  EventLowering(model).Run();
  if (!model.crossings.empty()) SettleMemoryStarts(model);
}

bool RetargetReinits(const std::vector<ir::Variable>& states_before, ir::ResolvedModel& reduced,
                     DiagnosticEngine& diagnostics) {
  std::unordered_map<std::string, std::uint32_t> state_named;
  std::string kept;
  for (std::uint32_t j = 0; j < reduced.states.size(); ++j) {
    if (!reduced.states[j].in_results) continue;  // a state set's integrated combination
    state_named.emplace(reduced.states[j].name, j);
    kept += (kept.empty() ? "'" : ", '") + reduced.states[j].name + "'";
  }
  bool ok = true;
  for (ir::WhenClause& clause : reduced.when_clauses) {
    for (ir::WhenAction& action : clause.actions) {
      if (action.kind != ir::WhenAction::Kind::Reinit) continue;
      const std::string& name = states_before.at(action.target).name;
      auto found = state_named.find(name);
      if (found != state_named.end()) {
        action.target = found->second;
        continue;
      }
      diagnostics.Emit(action.span, DiagnosticId::ReinitOfDemotedState, name, reduced.name, name,
                       kept.empty() ? "none" : kept);
      ok = false;
    }
  }
  return ok;
}

}  // namespace cdpm::analysis
