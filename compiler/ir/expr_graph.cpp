#include "compiler/ir/expr_graph.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include "cdpm/check.h"

namespace cdpm::ir {

double Apply(Op op, double a, double b, double c) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Pow: return std::pow(a, b);
    case Op::Neg: return -a;
    case Op::Less: return a < b;
    case Op::LessEqual: return a <= b;
    case Op::Greater: return a > b;
    case Op::GreaterEqual: return a >= b;
    case Op::Equal: return a == b;
    case Op::NotEqual: return a != b;
    case Op::And: return a != 0 && b != 0;
    case Op::Or: return a != 0 || b != 0;
    case Op::Not: return a == 0;
    case Op::Select: return a != 0 ? b : c;
    case Op::NoEvent: return a;
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Log10: return std::log10(a);
    case Op::Log2: return std::log2(a);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Cbrt: return std::cbrt(a);
    case Op::Abs: return std::fabs(a);
    case Op::Sign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::Floor: return std::floor(a);
    case Op::Ceil: return std::ceil(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Hypot: return std::hypot(a, b);
    // NaN-propagating in the first operand, as `b < a ? b : a` is in C.
    case Op::Min: return b < a ? b : a;
    case Op::Max: return b > a ? b : a;
    case Op::Fmod: return std::fmod(a, b);
    case Op::Constant: case Op::Time: case Op::Parameter: case Op::Input: case Op::State: case Op::Algebraic:
    case Op::Derivative: case Op::Defined:
      CDPM_UNREACHABLE("ir::Apply is called on operations, never on leaves");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

namespace {

// The splitmix64 finalizer: every input bit affects the low bits the table uses.
std::uint64_t Mix(std::uint64_t value) {
  value += 0x9E3779B97F4A7C15ull;
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

std::uint64_t HashNode(const Node& node) {
  std::uint64_t hash = Mix(static_cast<std::uint64_t>(node.op) << 32 | node.index);
  hash = Mix(hash ^ (static_cast<std::uint64_t>(node.operands[0]) << 32 | node.operands[1]));
  hash = Mix(hash ^ node.operands[2]);
  return Mix(hash ^ std::bit_cast<std::uint64_t>(node.value));
}

bool SameNode(const Node& a, const Node& b) {
  return a.op == b.op && a.index == b.index && a.operands == b.operands &&
         std::bit_cast<std::uint64_t>(a.value) == std::bit_cast<std::uint64_t>(b.value);
}

}  // namespace

void ExprGraph::GrowTable() {
  std::vector<ExprId> grown(std::max<std::size_t>(64, table_.size() * 2), kNoExpr);
  std::size_t mask = grown.size() - 1;
  for (ExprId id = 0; id < nodes_.size(); ++id) {
    std::size_t slot = HashNode(nodes_[id]) & mask;
    while (grown[slot] != kNoExpr) slot = (slot + 1) & mask;
    grown[slot] = id;
  }
  table_ = std::move(grown);
}

ExprId ExprGraph::Intern(const Node& node) {
  if (2 * (nodes_.size() + 1) > table_.size()) GrowTable();
  std::size_t mask = table_.size() - 1;
  for (std::size_t slot = HashNode(node) & mask;; slot = (slot + 1) & mask) {
    ExprId id = table_[slot];
    if (id == kNoExpr) {
      table_[slot] = static_cast<ExprId>(nodes_.size());
      nodes_.push_back(node);
      return table_[slot];
    }
    if (SameNode(nodes_[id], node)) return id;
  }
}

ExprId ExprGraph::Constant(double value) {
  Node node;
  node.op = Op::Constant;
  node.value = value;
  return Intern(node);
}

ExprId ExprGraph::Leaf(Op op, std::uint32_t index) {
  Node node;
  node.op = op;
  node.index = index;
  return Intern(node);
}

ExprId ExprGraph::Make(Op op, ExprId a, ExprId b, ExprId c) {
  const std::array<ExprId, 3> operands{a, b, c};
  const int arity = Arity(op);
  bool all_constant = true;
  for (int i = 0; i < arity; ++i) all_constant = all_constant && IsConstant(operands[i]);
  if (all_constant) {
    double args[3] = {0, 0, 0};
    for (int i = 0; i < arity; ++i) args[i] = nodes_[operands[i]].value;
    return Constant(Apply(op, args[0], args[1], args[2]));
  }
  Node node;
  node.op = op;
  node.operands = operands;
  return Intern(node);
}

ExprId ExprGraph::Balanced(Op op, const std::vector<ExprId>& terms) {
  if (terms.empty()) return Constant(op == Op::Mul ? 1.0 : 0.0);
  std::vector<ExprId> level = terms;
  while (level.size() > 1) {
    std::vector<ExprId> next;
    next.reserve((level.size() + 1) / 2);
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) next.push_back(Make(op, level[i], level[i + 1]));
    if (level.size() % 2 == 1) next.push_back(level.back());
    level = std::move(next);
  }
  return level.front();
}

}  // namespace cdpm::ir
