#include "compiler/symbolic/loop_matrix.h"

#include <algorithm>
#include <utility>

namespace cdpm::symbolic {

using ir::ExprId;

namespace {

// The entries of rows[row]'s derivatives by the members it reads (and the
// diagonal), each turned into a matrix entry by entry(row, col, derivative).
template <typename Entry>
std::vector<MatrixEntry> MemberDerivatives(Engine& engine, std::span<const ExprId> rows,
                                           std::span<const ExprId> members, Entry entry) {
  // (leaf, column), sorted by leaf, to find the members a row reads.
  std::vector<std::pair<ExprId, std::uint32_t>> column_of;
  for (std::uint32_t col = 0; col < members.size(); ++col) column_of.emplace_back(members[col], col);
  std::sort(column_of.begin(), column_of.end());
  std::vector<ExprId> reachable;
  std::vector<std::uint32_t> columns;
  std::vector<MatrixEntry> entries;
  for (std::uint32_t row = 0; row < rows.size(); ++row) {
    engine.Reachable(rows[row], reachable);
    columns.assign(1, row);
    for (ExprId id : reachable) {
      auto found = std::lower_bound(column_of.begin(), column_of.end(), std::make_pair(id, std::uint32_t{0}));
      if (found != column_of.end() && found->first == id) columns.push_back(found->second);
    }
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    for (std::uint32_t col : columns) {
      bool reads = col != row || std::binary_search(reachable.begin(), reachable.end(), members[col]);
      ExprId derivative = reads ? engine.Derivative(rows[row], members[col]) : engine.Zero();
      entries.push_back({row, col, entry(row, col, derivative)});
    }
  }
  return entries;
}

}  // namespace

std::vector<MatrixEntry> IdentityMinusJacobian(Engine& engine, std::span<const ExprId> rhs,
                                               std::span<const ExprId> members) {
  return MemberDerivatives(engine, rhs, members, [&](std::uint32_t row, std::uint32_t col, ExprId derivative) {
    return col == row ? engine.Sub(engine.One(), derivative) : engine.Neg(derivative);
  });
}

std::vector<MatrixEntry> ResidualJacobian(Engine& engine, std::span<const ExprId> residuals,
                                          std::span<const ExprId> members) {
  return MemberDerivatives(engine, residuals, members, [](std::uint32_t, std::uint32_t, ExprId derivative) {
    return derivative;
  });
}

}  // namespace cdpm::symbolic
