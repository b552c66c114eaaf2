#include "compiler/codegen/dense_solve.h"

#include <cmath>
#include <utility>

#include "runtime/model/compiled_model.h"

extern "C" int cdpm_solve_dense(int n, int columns, double* a, double* b) {
  auto at = [a, n](int row, int column) -> double& { return a[row * n + column]; };
  auto rhs = [b, n](int row, int column) -> double& { return b[column * n + row]; };
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int row = k + 1; row < n; ++row)
      if (std::fabs(at(row, k)) > std::fabs(at(pivot, k))) pivot = row;
    if (!std::isfinite(at(pivot, k)) || at(pivot, k) == 0.0) return cdpm::runtime::kModelSingularLoop;
    if (pivot != k) {
      for (int column = 0; column < n; ++column) std::swap(at(k, column), at(pivot, column));
      for (int c = 0; c < columns; ++c) std::swap(rhs(k, c), rhs(pivot, c));
    }
    for (int row = k + 1; row < n; ++row) {
      double factor = at(row, k) / at(k, k);
      for (int column = k + 1; column < n; ++column) at(row, column) -= factor * at(k, column);
      for (int c = 0; c < columns; ++c) rhs(row, c) -= factor * rhs(k, c);
    }
  }
  for (int c = 0; c < columns; ++c) {
    for (int row = n - 1; row >= 0; --row) {
      double sum = rhs(row, c);
      for (int column = row + 1; column < n; ++column) sum -= at(row, column) * rhs(column, c);
      rhs(row, c) = sum / at(row, row);
    }
  }
  return cdpm::runtime::kModelOk;
}
