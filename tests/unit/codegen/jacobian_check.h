#pragma once

// Checks shared by the Jacobian tests: central finite differences and the
// agreement of the sparse form with the dense one.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "runtime/model/compiled_model.h"

namespace cdpm::testing {

// Central differences of f: R^n -> R^n, column-major like the generated code.
inline std::vector<double> FiniteDifferenceJacobian(
    const std::function<std::vector<double>(const std::vector<double>&)>& f, const std::vector<double>& at) {
  std::size_t n = at.size();
  std::vector<double> jacobian(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    double h = 1e-6 * std::fmax(1.0, std::fabs(at[j]));
    std::vector<double> up = at, down = at;
    up[j] += h;
    down[j] -= h;
    std::vector<double> f_up = f(up), f_down = f(down);
    for (std::size_t i = 0; i < n; ++i) jacobian[j * n + i] = (f_up[i] - f_down[i]) / (2 * h);
  }
  return jacobian;
}

// Every sparse value equals its dense entry (within `relative`), rows ascend
// within a column, and the dense matrix is zero outside the pattern.
inline void ExpectSparseMatchesDense(const runtime::CompiledModel& compiled, const std::vector<double>& sparse,
                                     const std::vector<double>& dense, double relative = 0) {
  const runtime::SparsityPattern& pattern = compiled.jacobian_pattern;
  std::size_t n = compiled.unknown_count;
  ASSERT_EQ(pattern.column_starts.size(), n + 1);
  std::vector<bool> covered(n * n, false);
  for (std::size_t j = 0; j < n; ++j) {
    for (auto k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k) {
      std::size_t row = static_cast<std::size_t>(pattern.row_indices[static_cast<std::size_t>(k)]);
      if (k > pattern.column_starts[j]) {
        EXPECT_LT(pattern.row_indices[static_cast<std::size_t>(k - 1)], row);
      }
      covered[j * n + row] = true;
      double value = sparse[static_cast<std::size_t>(k)];
      EXPECT_NEAR(dense[j * n + row], value, relative * std::fabs(value)) << "row " << row << ", column " << j;
    }
  }
  for (std::size_t k = 0; k < n * n; ++k)
    if (!covered[k]) {
      EXPECT_EQ(dense[k], 0.0) << "a nonzero outside the pattern at " << k;
    }
}

}  // namespace cdpm::testing
