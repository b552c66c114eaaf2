#include "compiler/sema/when_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "compiler/sema/builtins.h"
#include "compiler/sema/limits.h"

namespace cdpm::sema {
namespace {

using ir::ExprId;
using ir::Op;

// The values of `expr` a relation admits: an interval, each end open or closed.
struct Admitted {
  ExprId expr = ir::kNoExpr;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = true, high_open = true;
};

bool Disjoint(const Admitted& a, const Admitted& b) {
  if (a.expr != b.expr) return false;
  auto below = [](const Admitted& lower, const Admitted& upper) {
    return lower.high < upper.low || (lower.high == upper.low && (lower.high_open || upper.low_open));
  };
  return below(a, b) || below(b, a);
}

class ThresholdEvaluator {
 public:
  explicit ThresholdEvaluator(const ir::ResolvedModel& model) : model_(model) {}

  // The value of an expression over literals and parameters at their defaults.
  std::optional<double> Value(ExprId id, int depth = 0) const {
    if (depth > kMaxThresholdDepth) return std::nullopt;
    const ir::Node& node = model_.graph.node(id);
    if (node.op == Op::Constant) return node.value;
    if (node.op == Op::Parameter) {
      ExprId start = model_.parameters[node.index].start;
      return start == ir::kNoExpr ? std::nullopt : Value(start, depth + 1);
    }
    if (ir::IsLeaf(node.op) || ir::IsTruthValued(node.op)) return std::nullopt;
    double operands[3] = {0, 0, 0};
    for (int i = 0; i < ir::Arity(node.op); ++i) {
      std::optional<double> operand = Value(node.operands[i], depth + 1);
      if (!operand) return std::nullopt;
      operands[i] = *operand;
    }
    double value = ir::Apply(node.op, operands[0], operands[1], operands[2]);
    return std::isnan(value) ? std::nullopt : std::optional<double>(value);
  }

 private:
  const ir::ResolvedModel& model_;
};

Op Mirrored(Op op) {  // a op b  <=>  b Mirrored(op) a
  switch (op) {
    case Op::Less: return Op::Greater;
    case Op::LessEqual: return Op::GreaterEqual;
    case Op::Greater: return Op::Less;
    case Op::GreaterEqual: return Op::LessEqual;
    default: return op;
  }
}

std::optional<Op> Negated(Op op) {  // !(a op b)  <=>  a Negated(op) b, for the orderings
  switch (op) {
    case Op::Less: return Op::GreaterEqual;
    case Op::LessEqual: return Op::Greater;
    case Op::Greater: return Op::LessEqual;
    case Op::GreaterEqual: return Op::Less;
    default: return std::nullopt;
  }
}

// The relations with a constant side among the conjuncts of a condition.
std::vector<Admitted> AdmittedByConjuncts(const ir::ResolvedModel& model, const ThresholdEvaluator& thresholds,
                                          ExprId condition) {
  std::vector<Admitted> result;
  std::vector<ExprId> pending{condition};
  while (!pending.empty()) {
    ExprId id = pending.back();
    pending.pop_back();
    const ir::Node* node = &model.graph.node(id);
    if (node->op == Op::NoEvent) {
      pending.push_back(node->operands[0]);
      continue;
    }
    if (node->op == Op::And) {
      pending.push_back(node->operands[0]);
      pending.push_back(node->operands[1]);
      continue;
    }
    bool negated = false;
    while (node->op == Op::Not || node->op == Op::NoEvent) {
      negated = negated != (node->op == Op::Not);
      node = &model.graph.node(node->operands[0]);
    }
    Op op = node->op;
    if (negated) {
      std::optional<Op> opposite = Negated(op);
      if (!opposite) continue;
      op = *opposite;
    }
    if (op != Op::Less && op != Op::LessEqual && op != Op::Greater && op != Op::GreaterEqual && op != Op::Equal) continue;
    std::optional<double> left = thresholds.Value(node->operands[0]);
    std::optional<double> right = thresholds.Value(node->operands[1]);
    if (left.has_value() == right.has_value()) continue;  // both constant, or no constant side
    Admitted admitted;
    admitted.expr = right ? node->operands[0] : node->operands[1];
    double threshold = right ? *right : *left;
    if (left) op = Mirrored(op);
    switch (op) {
      case Op::Less: admitted.high = threshold; break;
      case Op::LessEqual: admitted.high = threshold, admitted.high_open = false; break;
      case Op::Greater: admitted.low = threshold; break;
      case Op::GreaterEqual: admitted.low = threshold, admitted.low_open = false; break;
      default:
        admitted.low = admitted.high = threshold;
        admitted.low_open = admitted.high_open = false;
        break;
    }
    result.push_back(admitted);
  }
  return result;
}

bool Exclusive(const std::vector<Admitted>& a, const std::vector<Admitted>& b) {
  for (const Admitted& x : a) {
    for (const Admitted& y : b) {
      if (Disjoint(x, y)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<const Symbol*> AssignedDiscretes(const ast::Module& module, const ast::Equation& when,
                                             const ModelScope& scope) {
  std::vector<const Symbol*> assigned;
  std::vector<const ast::Equation*> pending{&when};
  while (!pending.empty()) {
    const ast::Equation* equation = pending.back();
    pending.pop_back();
    for (ast::EquationId id : equation->body) {
      const ast::Equation& item = module.equation(id);
      if (item.kind == ast::EquationKind::For) pending.push_back(&item);
      if (item.kind != ast::EquationKind::Assign) continue;
      const Symbol* symbol = scope.Find(item.target.name.text);
      if (symbol && symbol->kind == ast::DeclKind::Discrete &&
          std::find(assigned.begin(), assigned.end(), symbol) == assigned.end()) {
        assigned.push_back(symbol);
      }
    }
  }
  return assigned;
}

void ReportReadsWithoutPre(const ast::Module& module, ast::ExprId value, const std::vector<const Symbol*>& assigned,
                           DiagnosticEngine& diagnostics) {
  if (assigned.empty() || !module.Has(value)) return;
  std::vector<ast::ExprId> pending{value};
  while (!pending.empty()) {
    const ast::Expr& expr = module.expr(pending.back());
    pending.pop_back();
    if (expr.kind == ast::ExprKind::Call && expr.name == kPreName) continue;
    if (expr.kind == ast::ExprKind::Name) {
      for (const Symbol* symbol : assigned) {
        if (symbol->name() != expr.name) continue;
        diagnostics.Emit(expr.span, DiagnosticId::ReadWithoutPre, expr.name);
        return;
      }
    }
    for (ast::ExprId operand : expr.operands) {
      if (module.Has(operand)) pending.push_back(operand);
    }
  }
}

void CheckSimultaneousActions(const ir::ResolvedModel& model, DiagnosticEngine& diagnostics) {
  struct Change {
    std::uint32_t clause, action;
  };
  // By (kind, target), in order: the changes of one variable.
  std::map<std::pair<ir::WhenAction::Kind, std::uint32_t>, std::vector<Change>> changes;
  for (std::uint32_t c = 0; c < model.when_clauses.size(); ++c) {
    const std::vector<ir::WhenAction>& actions = model.when_clauses[c].actions;
    for (std::uint32_t a = 0; a < actions.size(); ++a) {
      if (actions[a].kind == ir::WhenAction::Kind::Terminate) continue;
      changes[{actions[a].kind, actions[a].target}].push_back({c, a});
    }
  }
  ThresholdEvaluator thresholds(model);
  std::vector<std::optional<std::vector<Admitted>>> admitted(model.when_clauses.size());
  auto admitted_of = [&](std::uint32_t clause) -> const std::vector<Admitted>& {
    if (!admitted[clause]) admitted[clause] = AdmittedByConjuncts(model, thresholds, model.when_clauses[clause].condition);
    return *admitted[clause];
  };
  for (const auto& [key, list] : changes) {
    bool reported = false;
    for (std::size_t i = 1; i < list.size() && !reported; ++i) {
      for (std::size_t j = 0; j < i && !reported; ++j) {
        if (list[i].clause == list[j].clause) continue;  // one block: reported as given twice
        if (Exclusive(admitted_of(list[i].clause), admitted_of(list[j].clause))) continue;
        const bool reinit = key.first == ir::WhenAction::Kind::Reinit;
        const std::string& name = reinit ? model.states[key.second].name : model.inputs[key.second].name;
        const ir::WhenAction& later = model.when_clauses[list[i].clause].actions[list[i].action];
        const ir::WhenAction& earlier = model.when_clauses[list[j].clause].actions[list[j].action];
        diagnostics.Emit(later.span, reinit ? DiagnosticId::ReinitByTwoWhens : DiagnosticId::AssignedByTwoWhens, name)
            .Note(earlier.span, DiagnosticId::NoteOtherWhen, name, reinit ? "reinitialised" : "assigned");
        reported = true;
      }
    }
  }
}

}  // namespace cdpm::sema
