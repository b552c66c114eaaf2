#include "compiler/analysis/start_values.h"

#include <algorithm>

#include "compiler/ir/expression_walk.h"

namespace cdpm::analysis {

StartValues::StartValues(const ir::ResolvedModel& model, const std::vector<std::uint32_t>& defined_order)
    : model_(model), parameters_(model.parameters.size(), 0.0), defined_(model.defined.size(), 0.0) {
  // Defaults read only earlier parameters in this order; start values only parameters.
  for (std::uint32_t p : model.parameter_order) parameters_[p] = Value(model.parameters[p].start);
  std::vector<ir::ExprId> definition(model.defined.size(), ir::kNoExpr);
  for (const ir::Equation& equation : model.equations) {
    if (equation.form == ir::EquationForm::Definition) definition[equation.target] = equation.rhs;
  }
  for (std::uint32_t d : defined_order) defined_[d] = Value(definition[d]);
}

double StartValues::Leaf(const ir::Node& node) {
  auto start = [&](const std::vector<ir::Variable>& variables) { return Value(variables[node.index].start); };
  switch (node.op) {
    case ir::Op::Constant: return node.value;
    case ir::Op::Time: return 0.0;
    case ir::Op::Parameter: return parameters_[node.index];
    case ir::Op::Input: return start(model_.inputs);
    case ir::Op::State: return start(model_.states);
    case ir::Op::Algebraic: return start(model_.algebraics);
    case ir::Op::Derivative: return Value(model_.states[node.index].ddt_guess);
    case ir::Op::Defined: return defined_[node.index];
#include "compiler/ir/operation_cases.inc"
      break;
  }
  return 0.0;
}

double StartValues::Value(ir::ExprId root) {
  if (root == ir::kNoExpr) return 0.0;
  std::vector<ir::ExprId> order;
  ir::ReachableNodes(model_.graph, root, visited_, order);
  std::vector<double> value(order.size());
  auto position = [&](ir::ExprId id) {
    return static_cast<std::size_t>(std::lower_bound(order.begin(), order.end(), id) - order.begin());
  };
  for (std::size_t k = 0; k < order.size(); ++k) {
    const ir::Node& node = model_.graph.node(order[k]);
    if (ir::IsLeaf(node.op)) {
      value[k] = Leaf(node);
      continue;
    }
    double operands[3] = {0, 0, 0};
    for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = value[position(node.operands[i])];
    value[k] = ir::Apply(node.op, operands[0], operands[1], operands[2]);
  }
  return value[position(root)];
}

}  // namespace cdpm::analysis
