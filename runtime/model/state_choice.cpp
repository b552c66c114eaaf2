#include "runtime/model/state_choice.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cdpm/check.h"

namespace cdpm::runtime {

namespace {

// G with every row scaled to unit 2-norm (a zero row stays zero); nothing when an entry is not finite.
std::optional<std::vector<double>> RowScaled(std::span<const double> g, std::size_t rows, std::size_t columns) {
  CDPM_CHECK(g.size() == rows * columns, "a state set's Jacobian has the wrong size");
  std::vector<double> scaled(g.begin(), g.end());
  for (std::size_t i = 0; i < rows; ++i) {
    double norm = 0;
    for (std::size_t j = 0; j < columns; ++j) {
      const double value = scaled[i * columns + j];
      if (!std::isfinite(value)) return std::nullopt;
      norm = std::hypot(norm, value);
    }
    if (norm == 0) continue;
    for (std::size_t j = 0; j < columns; ++j) scaled[i * columns + j] /= norm;
  }
  return scaled;
}

// |det| of a square row-major matrix, by LU with partial pivoting.
double AbsDeterminant(std::vector<double> a, std::size_t size) {
  double det = 1;
  for (std::size_t k = 0; k < size; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < size; ++i) {
      if (std::abs(a[i * size + k]) > std::abs(a[pivot * size + k])) pivot = i;
    }
    const double p = a[pivot * size + k];
    if (p == 0) return 0;
    if (pivot != k) {
      for (std::size_t j = 0; j < size; ++j) std::swap(a[k * size + j], a[pivot * size + j]);
    }
    det *= std::abs(p);
    for (std::size_t i = k + 1; i < size; ++i) {
      const double factor = a[i * size + k] / p;
      for (std::size_t j = k; j < size; ++j) a[i * size + j] -= factor * a[k * size + j];
    }
  }
  return det;
}

double QualityOfScaled(const std::vector<double>& scaled, std::size_t rows, std::size_t columns,
                       std::span<const std::size_t> dummies) {
  std::vector<double> block(rows * rows);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t d = 0; d < rows; ++d) block[i * rows + d] = scaled[i * columns + dummies[d]];
  }
  return AbsDeterminant(std::move(block), rows);
}

struct Pivot {
  std::size_t row = 0;
  std::size_t column = 0;
  double magnitude = 0;
};

// The pivot of one elimination step among the free rows and columns (the contract in state_choice.h).
std::optional<Pivot> ChoosePivot(const std::vector<double>& a, std::size_t columns, const std::vector<bool>& row_used,
                                 const std::vector<bool>& column_used, std::span<const int> preference) {
  double largest = 0;
  for (std::size_t i = 0; i < row_used.size(); ++i) {
    if (row_used[i]) continue;
    for (std::size_t j = 0; j < columns; ++j) {
      if (!column_used[j]) largest = std::max(largest, std::abs(a[i * columns + j]));
    }
  }
  if (largest == 0) return std::nullopt;
  std::optional<Pivot> best;
  for (std::size_t j = 0; j < columns; ++j) {
    if (column_used[j]) continue;
    for (std::size_t i = 0; i < row_used.size(); ++i) {
      const double magnitude = std::abs(a[i * columns + j]);
      if (row_used[i] || magnitude < kComparablePivot * largest) continue;
      const bool better = !best || preference[j] > preference[best->column] ||
                          (preference[j] == preference[best->column] && magnitude > best->magnitude);
      if (better) best = Pivot{i, j, magnitude};
    }
  }
  return best;
}

}  // namespace

double ChoiceQuality(std::span<const double> g, std::size_t rows, std::size_t columns,
                     std::span<const std::size_t> dummies) {
  CDPM_CHECK(dummies.size() == rows, "a choice of dummies has the wrong size");
  const std::optional<std::vector<double>> scaled = RowScaled(g, rows, columns);
  return scaled ? QualityOfScaled(*scaled, rows, columns, dummies) : 0;
}

StateChoice ChooseStates(std::span<const double> g, std::size_t rows, std::size_t columns,
                         std::span<const int> dummy_preference) {
  CDPM_CHECK(rows <= columns && dummy_preference.size() == columns, "a state set's sizes do not fit");
  StateChoice choice;
  std::vector<bool> column_used(columns, false);
  std::optional<std::vector<double>> scaled = RowScaled(g, rows, columns);
  if (scaled) {
    std::vector<double> a = *scaled;
    std::vector<bool> row_used(rows, false);
    for (std::size_t step = 0; step < rows; ++step) {
      const std::optional<Pivot> pivot = ChoosePivot(a, columns, row_used, column_used, dummy_preference);
      if (!pivot) break;
      row_used[pivot->row] = true;
      column_used[pivot->column] = true;
      choice.dummies.push_back(pivot->column);
      const double p = a[pivot->row * columns + pivot->column];
      for (std::size_t i = 0; i < rows; ++i) {
        if (row_used[i]) continue;
        const double factor = a[i * columns + pivot->column] / p;
        for (std::size_t j = 0; j < columns; ++j) a[i * columns + j] -= factor * a[pivot->row * columns + j];
      }
    }
  }
  for (std::size_t j = 0; j < columns && choice.dummies.size() < rows; ++j) {
    if (!column_used[j]) {
      column_used[j] = true;
      choice.dummies.push_back(j);
    }
  }
  std::sort(choice.dummies.begin(), choice.dummies.end());
  for (std::size_t j = 0; j < columns; ++j) {
    if (!std::binary_search(choice.dummies.begin(), choice.dummies.end(), j)) choice.states.push_back(j);
  }
  choice.quality = scaled ? QualityOfScaled(*scaled, rows, columns, choice.dummies) : 0;
  return choice;
}

}  // namespace cdpm::runtime
