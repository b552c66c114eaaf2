#include "compiler/parse/recovery.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace cdpm::parse {
namespace {

bool IsIdentifierStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsIdentifierChar(char c) { return IsIdentifierStart(c) || (c >= '0' && c <= '9'); }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// `system` too: at depth 0 nothing else can begin with it.
constexpr std::array<std::string_view, 5> kTopLevelKeywords = {"model", "application", "system", "function", "import"};
constexpr std::array<std::string_view, 19> kStatementKeywords = {
    "const", "parameter", "input",      "output",    "var",     "state", "algebraic",   "discrete", "equations", "for",
    "when",  "reinit",    "integrator", "component", "connect", "model", "application", "function", "import"};

template <std::size_t N>
bool IsOneOf(std::string_view word, const std::array<std::string_view, N>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// After a comment starting at p, or nullptr when p does not start one.
const char* SkipComment(const char* p, const char* end) {
  if (end - p < 2 || p[0] != '/') return nullptr;
  if (p[1] == '/') {
    const char* newline = std::find(p + 2, end, '\n');
    return newline;
  }
  if (p[1] == '*') {
    std::string_view rest(p + 2, static_cast<std::size_t>(end - p - 2));
    std::size_t close = rest.find("*/");
    return close == std::string_view::npos ? end : p + 2 + close + 2;
  }
  return nullptr;
}

// After the string starting at the '"' at p; an unterminated one ends at its line's end.
const char* SkipString(const char* p, const char* end) {
  ++p;
  while (p < end && *p != '"' && *p != '\n') p += (*p == '\\' && p + 1 < end && p[1] != '\n') ? 2 : 1;
  return p < end && *p == '"' ? p + 1 : p;
}

const char* SkipWord(const char* p, const char* end) {
  while (p < end && IsIdentifierChar(*p)) ++p;
  return p;
}

// After the token at p (p is not trivia).
const char* TokenEnd(const char* p, const char* end) {
  if (p >= end) return end;
  if (IsIdentifierStart(*p)) return SkipWord(p, end);
  if (IsDigit(*p) || (*p == '.' && p + 1 < end && IsDigit(p[1]))) {
    while (p < end && (IsIdentifierChar(*p) || *p == '.')) ++p;
    return p;
  }
  if (*p == '"') return SkipString(p, end);
  return p + 1;
}

bool AtLineStart(const char* p, const char* text_floor) {
  while (p > text_floor && (p[-1] == ' ' || p[-1] == '\t' || p[-1] == '\r')) --p;
  return p == text_floor || p[-1] == '\n';
}

// The first position the scan may stop at: the error, or past the item's first
// token when the error is where the item began.
const char* ScanStart(const char* where, const char* item_begin, const char* end) {
  return where > item_begin ? where : TokenEnd(item_begin, end);
}

}  // namespace

const char* SkipAfterError(const char* where, const char* item_begin, const char* end, grammar::sync_statement) {
  const char* p = ScanStart(where, item_begin, end);
  bool line_start = AtLineStart(p, item_begin);
  int depth = 0;
  while (p < end) {
    const char c = *p;
    if (IsSpace(c)) {
      line_start = line_start || c == '\n';
      ++p;
    } else if (const char* after_comment = SkipComment(p, end)) {
      p = after_comment;
    } else if (c == '"') {
      p = SkipString(p, end);
      line_start = false;
    } else if (c == '{') {
      ++depth;
      ++p;
      line_start = false;
    } else if (c == '}') {
      if (depth == 0) return p;
      ++p;
      if (--depth == 0) return p;
    } else if (c == ';' && depth == 0) {
      return p + 1;
    } else if (IsIdentifierStart(c)) {
      const char* word_end = SkipWord(p, end);
      std::string_view word(p, static_cast<std::size_t>(word_end - p));
      if (depth == 0 && line_start && IsOneOf(word, kStatementKeywords)) return p;
      p = word_end;
      line_start = false;
    } else {
      ++p;
      line_start = false;
    }
  }
  return end;
}

const char* SkipAfterError(const char* where, const char* item_begin, const char* end, grammar::sync_top_level) {
  const char* p = ScanStart(where, item_begin, end);
  int depth = 0;
  while (p < end) {
    const char c = *p;
    if (const char* after_comment = SkipComment(p, end)) {
      p = after_comment;
    } else if (c == '"') {
      p = SkipString(p, end);
    } else if (c == '{') {
      ++depth;
      ++p;
    } else if (c == '}') {
      ++p;
      if (depth > 0 && --depth == 0) return p;
    } else if (IsIdentifierStart(c)) {
      const char* word_end = SkipWord(p, end);
      std::string_view word(p, static_cast<std::size_t>(word_end - p));
      if (depth == 0 && IsOneOf(word, kTopLevelKeywords)) return p;
      p = word_end;
    } else {
      ++p;
    }
  }
  return end;
}

const char* PreviousTokenEnd(const char* from, const char* where) {
  const char* last = nullptr;
  const char* p = from;
  while (p < where) {
    if (IsSpace(*p)) {
      ++p;
    } else if (const char* after_comment = SkipComment(p, where)) {
      p = after_comment;
    } else {
      p = TokenEnd(p, where);
      last = p;
    }
  }
  return last != nullptr ? last : where;
}

std::size_t TokenLength(const char* where, const char* end) {
  if (where >= end) return 0;
  if (end - where >= 2 && where[0] == '/' && where[1] == '*') return 2;
  return static_cast<std::size_t>(TokenEnd(where, end) - where);
}

}  // namespace cdpm::parse
