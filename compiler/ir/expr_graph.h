#pragma once

// A hash-consed expression DAG shared by analysis, differentiation, code
// generation and the reference evaluator. Identical subexpressions get one id.

#include <array>
#include <cstddef>
#include <iterator>
#include <cstdint>
#include <string_view>
#include <unordered_map>  // kept for files that rely on it through this header
#include <vector>

namespace cdpm::ir {

using ExprId = std::uint32_t;
inline constexpr ExprId kNoExpr = UINT32_MAX;

enum class Op : std::uint8_t {
#define CDPM_IR_LEAF(name, spelling) name,
#define CDPM_IR_OP(name, arity, spelling, result, derivative, builtin, min_arguments, max_arguments) name,
#include "compiler/ir/ops.def"
#undef CDPM_IR_LEAF
#undef CDPM_IR_OP
};

namespace detail {
struct OpInfo {
  int arity;
  bool truth_valued;
  std::string_view name;
};
inline constexpr OpInfo kOps[] = {
#define CDPM_IR_LEAF(name, spelling) {0, false, spelling},
#define CDPM_IR_OP(name, arity, spelling, result, derivative, builtin, min_arguments, max_arguments) \
  {arity, std::string_view(#result) == "Truth", spelling},
#include "compiler/ir/ops.def"
#undef CDPM_IR_LEAF
#undef CDPM_IR_OP
};
}  // namespace detail

inline constexpr int Arity(Op op) { return detail::kOps[static_cast<std::size_t>(op)].arity; }
inline constexpr bool IsLeaf(Op op) { return Arity(op) == 0; }
inline constexpr bool IsTruthValued(Op op) { return detail::kOps[static_cast<std::size_t>(op)].truth_valued; }
inline constexpr std::string_view OpName(Op op) { return detail::kOps[static_cast<std::size_t>(op)].name; }
inline constexpr std::size_t kOpCount = std::size(detail::kOps);

struct Node {
  Op op = Op::Constant;
  std::uint32_t index = 0;  // leaves
  std::array<ExprId, 3> operands{kNoExpr, kNoExpr, kNoExpr};
  double value = 0;  // Constant
};

// Scalar semantics of every non-leaf op; folding and every evaluator use these.
double Apply(Op op, double a, double b = 0, double c = 0);

class ExprGraph {
 public:
  ExprId Constant(double value);
  ExprId Leaf(Op op, std::uint32_t index);
  ExprId Time() { return Leaf(Op::Time, 0); }
  // Folds when every operand is a constant.
  ExprId Make(Op op, ExprId a, ExprId b = kNoExpr, ExprId c = kNoExpr);
  // A sum or product of many terms as a balanced tree, which keeps depth logarithmic.
  ExprId Balanced(Op op, const std::vector<ExprId>& terms);

  const Node& node(ExprId id) const { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }
  bool IsConstant(ExprId id) const { return nodes_[id].op == Op::Constant; }

 private:
  ExprId Intern(const Node& node);
  void GrowTable();

  std::vector<Node> nodes_;
  // Open addressing over node ids (kNoExpr marks a free slot; the size is a
  // power of two, at most half full): one flat array, no allocation per node.
  std::vector<ExprId> table_;
};

}  // namespace cdpm::ir
