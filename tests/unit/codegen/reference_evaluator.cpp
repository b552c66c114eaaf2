#include "tests/unit/codegen/reference_evaluator.h"

#include <stdexcept>

namespace cdpm::testing {

ReferenceEvaluator::ReferenceEvaluator(const ir::ResolvedModel& model, EvaluationPoint point)
    : model_(model), point_(std::move(point)) {}

const ir::Equation& ReferenceEvaluator::EquationOf(ir::EquationForm form, std::uint32_t target) const {
  for (const ir::Equation& equation : model_.equations)
    if (equation.form == form && equation.target == target) return equation;
  throw std::logic_error("reference evaluator: no equation for this target");
}

double ReferenceEvaluator::Derivative(std::uint32_t state) {
  if (!point_.derivatives.empty()) return point_.derivatives.at(state);
  return Evaluate(EquationOf(ir::EquationForm::Derivative, state).rhs);
}

double ReferenceEvaluator::Defined(std::uint32_t index) {
  return Evaluate(EquationOf(ir::EquationForm::Definition, index).rhs);
}

double ReferenceEvaluator::Evaluate(ir::ExprId id) {
  if (auto found = values_.find(id); found != values_.end()) return found->second;
  const ir::Node& node = model_.graph.node(id);
  double value = 0;
  switch (node.op) {
    case ir::Op::Constant: value = node.value; break;
    case ir::Op::Time: value = point_.t; break;
    case ir::Op::Parameter: value = point_.parameters.at(node.index); break;
    case ir::Op::Input: value = point_.inputs.at(node.index); break;
    case ir::Op::State: value = point_.states.at(node.index); break;
    case ir::Op::Algebraic: value = point_.algebraics.at(node.index); break;
    case ir::Op::Derivative: value = Derivative(node.index); break;
    case ir::Op::Defined: value = Defined(node.index); break;
#include "compiler/ir/operation_cases.inc"
    {
      double operands[3] = {0, 0, 0};
      for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = Evaluate(node.operands[i]);
      value = ir::Apply(node.op, operands[0], operands[1], operands[2]);
    }
  }
  values_[id] = value;
  return value;
}

}  // namespace cdpm::testing
