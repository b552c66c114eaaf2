#include "compiler/sema/suggest.h"

#include <algorithm>
#include <cctype>

namespace cdpm::sema {
namespace {

constexpr std::size_t kEdit = 3;
// A misspelling is a short name's; comparing longer ones costs quadratic time for nothing.
constexpr std::size_t kMaxSuggestedLength = 256;

char Lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// Weighted cost a suggestion may be away: about a third of the letters, but
// never every letter (no 'x' for 'k'), while case-only changes always pass.
std::size_t AllowedWeight(std::string_view name) {
  std::size_t edits = std::min((name.size() + 2) / 3, name.size() > 0 ? name.size() - 1 : 0);
  return std::max(kEdit * edits, kEdit - 1);
}

std::size_t CommonPrefix(std::string_view a, std::string_view b) {
  std::size_t length = 0;
  while (length < a.size() && length < b.size() && Lower(a[length]) == Lower(b[length])) ++length;
  return length;
}

// Costs in thirds of an edit, so that case-only differences rank before real
// ones: exact 0, case differs 1, substitution, insertion, deletion or two
// neighbours swapped ('stpo' for 'stop', the commonest slip of a typist) 3.
std::size_t WeightedDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> before_previous(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = kEdit * j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = kEdit * i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : (Lower(a[i - 1]) == Lower(b[j - 1]) ? 1 : kEdit);
      current[j] = std::min({previous[j - 1] + substitution, previous[j] + kEdit, current[j - 1] + kEdit});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && a[i - 1] != a[i - 2]) {
        current[j] = std::min(current[j], before_previous[j - 2] + kEdit);
      }
    }
    std::swap(before_previous, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      current[j] = std::min({previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1), previous[j] + 1, current[j - 1] + 1});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string BestSuggestion(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.size() > kMaxSuggestedLength) return {};
  std::size_t allowed = AllowedWeight(name);
  std::size_t best_weighted = allowed + 1;
  std::size_t best_prefix = 0;
  std::string best;
  for (const std::string& candidate : candidates) {
    if (candidate == name) continue;
    std::size_t length_gap = candidate.size() > name.size() ? candidate.size() - name.size() : name.size() - candidate.size();
    if (kEdit * length_gap > allowed) continue;  // cheap rejection keeps long identifiers fast
    std::size_t weighted = WeightedDistance(name, candidate);
    std::size_t prefix = CommonPrefix(name, candidate);
    // Ties go to the longer shared beginning ('sinn' -> 'sin', not 'sign'), then alphabetically.
    bool better = weighted < best_weighted ||
                  (weighted == best_weighted && (prefix > best_prefix || (prefix == best_prefix && candidate < best)));
    if (better) {
      best_weighted = weighted;
      best_prefix = prefix;
      best = candidate;
    }
  }
  return best;
}

std::string SuggestionSuffix(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best = BestSuggestion(name, candidates);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace cdpm::sema
