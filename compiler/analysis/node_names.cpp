#include "compiler/analysis/node_names.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

#include <fmt/format.h>

#include "cdpm/check.h"

namespace cdpm::analysis {
namespace {

const char* Suffix(NodeRef ref) { return ref.kind == NodeRef::Kind::Derivative ? ".ddt" : ""; }

// Whether `b` is the array element after (step +1) or before (step -1) `a`.
bool Follows(const ir::ResolvedModel& model, NodeRef a, NodeRef b, std::int64_t step) {
  if (a.kind != b.kind) return false;
  const ir::Variable& first = NodeVariable(model, a);
  const ir::Variable& second = NodeVariable(model, b);
  return !first.array_name.empty() && first.array_name == second.array_name &&
         second.element == first.element + step;
}

// The length of the run of consecutive elements starting at refs[start] with `step`.
std::size_t RunLength(const ir::ResolvedModel& model, const std::vector<NodeRef>& refs, std::size_t start,
                      std::int64_t step) {
  std::size_t end = start + 1;
  while (end < refs.size() && Follows(model, refs[end - 1], refs[end], step)) ++end;
  return end - start;
}

}  // namespace

const ir::Variable& NodeVariable(const ir::ResolvedModel& model, NodeRef ref) {
  switch (ref.kind) {
    case NodeRef::Kind::Derivative: return model.states[ref.index];
    case NodeRef::Kind::Defined: return model.defined[ref.index];
    case NodeRef::Kind::Algebraic: return model.algebraics[ref.index];
  }
  return model.states[ref.index];
}

std::string NodeName(const ir::ResolvedModel& model, NodeRef ref) {
  return NodeVariable(model, ref).name + Suffix(ref);
}

std::string CompactList(const ir::ResolvedModel& model, const std::vector<NodeRef>& refs, bool quoted,
                        std::size_t max_items) {
  std::string text;
  const char* quote = quoted ? "'" : "";
  std::size_t items = 0;
  for (std::size_t i = 0; i < refs.size(); ++items) {
    if (!text.empty()) text += ", ";
    if (items == max_items) {
      text += "...";
      break;
    }
    std::size_t run = RunLength(model, refs, i, 1);
    text += quote;
    if (run >= 3) {
      const ir::Variable& first = NodeVariable(model, refs[i]);
      text += first.array_name + "[" + std::to_string(first.element) + ".." +
              std::to_string(first.element + static_cast<std::int64_t>(run) - 1) + "]" + Suffix(refs[i]);
      i += run;
    } else {
      text += NodeName(model, refs[i]);
      ++i;
    }
    text += quote;
  }
  return text;
}

std::string CycleText(const ir::ResolvedModel& model, const std::vector<NodeRef>& cycle) {
  std::vector<NodeRef> closed = cycle;
  if (!cycle.empty()) closed.push_back(cycle.front());
  std::string text;
  for (std::size_t i = 0; i < closed.size();) {
    if (!text.empty()) text += " -> ";
    std::size_t run = 1;
    for (std::int64_t step : {1, -1}) run = std::max(run, RunLength(model, closed, i, step));
    if (run >= 4) {
      text += NodeName(model, closed[i]) + " -> " + NodeName(model, closed[i + 1]) + " -> ... -> " +
              NodeName(model, closed[i + run - 1]);
      i += run;
    } else {
      text += NodeName(model, closed[i]);
      ++i;
    }
  }
  return text;
}

std::string EquationText(const SourceManager& sources, SourceSpan span) {
  std::string text;
  for (char c : sources.Text(span)) {
    bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (space && (text.empty() || text.back() == ' ')) continue;
    text += space ? ' ' : c;
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == ';')) text.pop_back();
  return text;
}

namespace {

// docs/language.md's precedence levels, lowest first; operands at kAtom never need parentheses.
enum Precedence : int { kSelect = 1, kOr, kAnd, kEquality, kRelation, kSum, kProduct, kUnary, kPower, kAtom };

// Without a switch: a new operation is a call (kAtom) unless listed here.
int PrecedenceOf(const ir::ExprGraph& graph, ir::ExprId id) {
  using ir::Op;
  const ir::Node& node = graph.node(id);
  const Op op = node.op;
  if (op == Op::Constant) return node.value < 0 ? kUnary : kAtom;
  if (op == Op::Select) return kSelect;
  if (op == Op::Or) return kOr;
  if (op == Op::And) return kAnd;
  if (op == Op::Equal || op == Op::NotEqual) return kEquality;
  if (op == Op::Less || op == Op::LessEqual || op == Op::Greater || op == Op::GreaterEqual) return kRelation;
  if (op == Op::Add || op == Op::Sub) return kSum;
  if (op == Op::Mul || op == Op::Div) return kProduct;
  if (op == Op::Neg || op == Op::Not) return kUnary;
  if (op == Op::Pow) return kPower;
  return kAtom;  // leaves and calls
}

class ExprPrinter {
 public:
  ExprPrinter(const ir::ResolvedModel& model, std::size_t max_length) : model_(model), max_length_(max_length) {}

  std::string Print(ir::ExprId id) {
    Write(id, 0);
    if (text_.size() > max_length_) text_ = text_.substr(0, max_length_) + "...";
    return std::move(text_);
  }

 private:
  static constexpr int kMaxDepth = 48;

  // `id` as an operand that needs parentheses below precedence `least`.
  void Operand(ir::ExprId id, int least, int depth) {
    const bool parenthesised = PrecedenceOf(model_.graph, id) < least;
    if (parenthesised) text_ += '(';
    Write(id, depth + 1);
    if (parenthesised) text_ += ')';
  }

  void Write(ir::ExprId id, int depth) {
    if (text_.size() > max_length_) return;
    if (depth > kMaxDepth) {
      text_ += "...";
      return;
    }
    const ir::Node node = model_.graph.node(id);
    const int own = PrecedenceOf(model_.graph, id);
    if (ir::IsLeaf(node.op)) {
      WriteLeaf(node);
      return;
    }
    if (node.op == ir::Op::Neg || node.op == ir::Op::Not) {
      text_ += node.op == ir::Op::Neg ? "-" : "!";
      Operand(node.operands[0], kUnary + 1, depth);
      return;
    }
    if (node.op == ir::Op::Select) {
      Operand(node.operands[0], kSelect + 1, depth);
      text_ += " ? ";
      Operand(node.operands[1], kSelect, depth);
      text_ += " : ";
      Operand(node.operands[2], kSelect, depth);
      return;
    }
    if (node.op == ir::Op::Pow) {  // right-associative
      Operand(node.operands[0], kPower + 1, depth);
      text_ += "^";
      Operand(node.operands[1], kPower, depth);
      return;
    }
    const std::string_view spelling = ir::OpName(node.op);
    if (own != kAtom) {  // a left-associative infix operator
      Operand(node.operands[0], own, depth);
      text_ += fmt::format(" {} ", spelling);
      Operand(node.operands[1], own + 1, depth);
      return;
    }
    text_ += spelling;
    text_ += '(';
    for (int k = 0; k < ir::Arity(node.op); ++k) {
      if (k > 0) text_ += ", ";
      Operand(node.operands[k], 0, depth);
    }
    text_ += ')';
  }

  void WriteLeaf(const ir::Node& leaf) {
    const auto name = [&](const std::vector<ir::Variable>& variables) {
      text_ += leaf.index < variables.size() ? variables[leaf.index].name : "?";
    };
    switch (leaf.op) {
      case ir::Op::Constant: text_ += fmt::format("{}", leaf.value); return;
      case ir::Op::Time: text_ += "time"; return;
      case ir::Op::Parameter: name(model_.parameters); return;
      case ir::Op::Input: name(model_.inputs); return;
      case ir::Op::State: name(model_.states); return;
      case ir::Op::Algebraic: name(model_.algebraics); return;
      case ir::Op::Derivative: name(model_.states); text_ += ".ddt"; return;
      case ir::Op::Defined: name(model_.defined); return;
#include "compiler/ir/operation_cases.inc"
        break;
    }
    CDPM_UNREACHABLE("WriteLeaf is called on leaves");
  }

  const ir::ResolvedModel& model_;
  std::size_t max_length_;
  std::string text_;
};

}  // namespace

std::string ExprText(const ir::ResolvedModel& model, ir::ExprId id, std::size_t max_length) {
  return ExprPrinter(model, max_length).Print(id);
}

}  // namespace cdpm::analysis
