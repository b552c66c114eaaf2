#include "tests/unit/analysis/model_builder.h"

#include <limits>

namespace cdpm::analysis::testing {

std::uint32_t ModelBuilder::StateArray(const std::string& array, std::int64_t size) {
  std::uint32_t first = static_cast<std::uint32_t>(model_.states.size());
  for (std::int64_t i = 0; i < size; ++i) {
    std::uint32_t id = State(array + "[" + std::to_string(i) + "]");
    model_.states[id].array_name = array;
    model_.states[id].element = i;
  }
  return first;
}

ir::ResolvedModel ModelBuilder::Build(SourceManager& sources) const {
  ir::ResolvedModel model = model_;
  std::string text = "model " + model.name + "\n";
  std::vector<std::uint32_t> starts;
  for (std::size_t k = 0; k < model.equations.size(); ++k) {
    starts.push_back(static_cast<std::uint32_t>(text.size()));
    text += "equation " + std::to_string(k) + "\n";
  }
  std::uint32_t declarations = static_cast<std::uint32_t>(text.size());
  text += "declarations\n";
  FileId file = sources.AddFile(model.name + ".cdpm", text);
  model.span = {file, 6, static_cast<std::uint32_t>(6 + model.name.size())};
  for (std::size_t k = 0; k < model.equations.size(); ++k) {
    model.equations[k].span = {file, starts[k], starts[k] + 8};
    model.equations[k].target_span = model.equations[k].span;
  }
  for (auto* list : {&model.states, &model.algebraics, &model.defined}) {
    for (ir::Variable& variable : *list) variable.span = {file, declarations, declarations + 12};
  }
  return model;
}

std::uint32_t LineOf(const SourceManager& sources, SourceSpan span) {
  return span.valid() ? sources.ResolveBegin(span).line : 0;
}

namespace {

// NaN for a leaf the test gave no value, so that using it shows in the result.
double ValueOf(const std::vector<double>& list, std::uint32_t index) {
  return index < list.size() ? list[index] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double Evaluate(const ir::ExprGraph& graph, ir::ExprId root, const LeafValues& values) {
  std::vector<double> value(root + 1, 0.0);
  for (ir::ExprId id = 0; id <= root; ++id) {
    const ir::Node& node = graph.node(id);
    switch (node.op) {
      case ir::Op::Constant: value[id] = node.value; break;
      case ir::Op::Time: value[id] = values.time; break;
      case ir::Op::Parameter: value[id] = ValueOf(values.parameters, node.index); break;
      case ir::Op::Input: value[id] = ValueOf(values.inputs, node.index); break;
      case ir::Op::State: value[id] = ValueOf(values.states, node.index); break;
      case ir::Op::Algebraic: value[id] = ValueOf(values.algebraics, node.index); break;
      case ir::Op::Derivative: value[id] = ValueOf(values.derivatives, node.index); break;
      case ir::Op::Defined: value[id] = ValueOf(values.defined, node.index); break;
#include "compiler/ir/operation_cases.inc"
      {
        double operands[3] = {0, 0, 0};
        for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = value[node.operands[i]];
        value[id] = ir::Apply(node.op, operands[0], operands[1], operands[2]);
      }
    }
  }
  return value[root];
}

}  // namespace cdpm::analysis::testing
