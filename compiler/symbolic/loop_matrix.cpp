#include "compiler/symbolic/loop_matrix.h"

#include <algorithm>
#include <utility>

namespace cdpm::symbolic {

using ir::ExprId;

std::vector<MatrixEntry> IdentityMinusJacobian(Engine& engine, std::span<const ExprId> rhs,
                                               std::span<const ExprId> members) {
  // (leaf, column), sorted by leaf, to find the members a row reads.
  std::vector<std::pair<ExprId, std::uint32_t>> column_of;
  for (std::uint32_t col = 0; col < members.size(); ++col) column_of.emplace_back(members[col], col);
  std::sort(column_of.begin(), column_of.end());
  std::vector<ExprId> reachable;
  std::vector<std::uint32_t> columns;
  std::vector<MatrixEntry> entries;
  for (std::uint32_t row = 0; row < rhs.size(); ++row) {
    engine.Reachable(rhs[row], reachable);
    columns.assign(1, row);
    for (ExprId id : reachable) {
      auto found = std::lower_bound(column_of.begin(), column_of.end(), std::make_pair(id, std::uint32_t{0}));
      if (found != column_of.end() && found->first == id) columns.push_back(found->second);
    }
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    for (std::uint32_t col : columns) {
      bool reads = col != row || std::binary_search(reachable.begin(), reachable.end(), members[col]);
      ExprId derivative = reads ? engine.Derivative(rhs[row], members[col]) : engine.Zero();
      entries.push_back({row, col, col == row ? engine.Sub(engine.One(), derivative) : engine.Neg(derivative)});
    }
  }
  return entries;
}

}  // namespace cdpm::symbolic
