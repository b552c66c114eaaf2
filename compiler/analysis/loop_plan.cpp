#include "compiler/analysis/loop_plan.h"

#include <algorithm>

#include "compiler/symbolic/loop_matrix.h"

namespace cdpm::analysis {
namespace {

ir::ExprId LeafOf(ir::ExprGraph& graph, NodeRef ref) { return graph.Leaf(LeafOp(ref), ref.index); }

// The determinant of a dense matrix of at most kMaxEliminatedLoopSize rows, by
// expansion along the first row.
ir::ExprId Determinant(symbolic::Engine& engine, const std::vector<std::vector<ir::ExprId>>& m) {
  std::size_t n = m.size();
  if (n == 1) return m[0][0];
  ir::ExprId sum = engine.Zero();
  for (std::size_t col = 0; col < n; ++col) {
    std::vector<std::vector<ir::ExprId>> minor;
    for (std::size_t r = 1; r < n; ++r) {
      std::vector<ir::ExprId> row;
      for (std::size_t c = 0; c < n; ++c) {
        if (c != col) row.push_back(m[r][c]);
      }
      minor.push_back(std::move(row));
    }
    ir::ExprId term = engine.Mul(m[0][col], Determinant(engine, minor));
    sum = col % 2 == 0 ? engine.Add(sum, term) : engine.Sub(sum, term);
  }
  return sum;
}

void EliminateSymbolically(symbolic::Engine& engine, EvaluationBlock& block) {
  std::size_t n = block.members.size();
  std::vector<std::vector<ir::ExprId>> dense(n, std::vector<ir::ExprId>(n, engine.Zero()));
  for (const MatrixEntry& entry : block.matrix) dense[entry.row][entry.col] = entry.value;
  block.determinant = Determinant(engine, dense);
  for (std::size_t col = 0; col < n; ++col) {
    std::vector<std::vector<ir::ExprId>> replaced = dense;
    for (std::size_t row = 0; row < n; ++row) replaced[row][col] = block.vector[row];
    block.solution.push_back(engine.Div(Determinant(engine, replaced), block.determinant));
  }
}

// The expression with every member replaced by 0.
ir::ExprId AtZeroMembers(symbolic::Engine& engine, ir::ExprId root, const std::vector<ir::ExprId>& sorted_leaves) {
  ir::ExprId zero = engine.Zero();
  return engine.Substitute(root, [&](ir::ExprId leaf) {
    return std::binary_search(sorted_leaves.begin(), sorted_leaves.end(), leaf) ? zero : ir::kNoExpr;
  });
}

// A block of residual equations F(w) = 0: Newton on F with Jacobian dF/dw
// or, when F is affine in w, F(w) = M w + F(0), so M w = -F(0).
void PlanResidualBlock(symbolic::Engine& engine, EvaluationBlock& block, const std::vector<ir::ExprId>& leaves) {
  block.matrix = symbolic::ResidualJacobian(engine, block.residuals, leaves);
  if (!block.linear) {
    block.solve = LoopSolve::Newton;
    block.vector = block.residuals;
    return;
  }
  std::vector<ir::ExprId> sorted_leaves = leaves;
  std::sort(sorted_leaves.begin(), sorted_leaves.end());
  for (ir::ExprId residual : block.residuals)
    block.vector.push_back(engine.Neg(AtZeroMembers(engine, residual, sorted_leaves)));
}

}  // namespace

void PlanLoop(symbolic::Engine& engine, EvaluationBlock& block) {
  ir::ExprGraph& graph = engine.graph();
  std::vector<ir::ExprId> leaves;
  for (NodeRef ref : block.members) leaves.push_back(LeafOf(graph, ref));
  if (!block.residuals.empty()) {
    PlanResidualBlock(engine, block, leaves);
    if (!block.linear) return;
  } else {
    block.matrix = symbolic::IdentityMinusJacobian(engine, block.rhs, leaves);
    if (!block.linear) {
      block.solve = LoopSolve::Newton;
      for (std::size_t i = 0; i < block.members.size(); ++i) block.vector.push_back(engine.Sub(leaves[i], block.rhs[i]));
      return;
    }
    // rhs(x) = A x + b, so (I - A) x = b with b = rhs(0).
    std::vector<ir::ExprId> sorted_leaves = leaves;
    std::sort(sorted_leaves.begin(), sorted_leaves.end());
    for (ir::ExprId rhs : block.rhs) block.vector.push_back(AtZeroMembers(engine, rhs, sorted_leaves));
  }
  if (block.members.size() <= kMaxEliminatedLoopSize) {
    block.solve = LoopSolve::SymbolicElimination;
    EliminateSymbolically(engine, block);
  } else {
    block.solve = LoopSolve::DenseLu;
  }
}

}  // namespace cdpm::analysis
