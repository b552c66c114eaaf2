#include "runtime/output/selected_columns.h"

#include <utility>

#include "cdpm/check.h"

namespace cdpm::runtime {

SelectedColumns::SelectedColumns(SimulationObserver& inner, std::vector<std::size_t> columns)
    : inner_(inner), columns_(std::move(columns)) {}

void SelectedColumns::OnStart(const ResultLayout& layout, double stop_time) {
  selected_ = {};
  for (std::size_t column : columns_) {
    CDPM_CHECK(column < layout.names.size(), "a selected column is outside the results");
    selected_.names.push_back(layout.names[column]);
    selected_.values.push_back(layout.values[column]);
  }
  inner_.OnStart(selected_, stop_time);
}

// Greedy matching with one backtrack point, the last '*': linear in practice
// and never exponential, whatever the pattern.
bool MatchesColumnPattern(const std::string& pattern, const std::string& text) {
  std::size_t p = 0, t = 0;
  std::size_t star = std::string::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace cdpm::runtime
