#include "compiler/diagnostics/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

namespace cdpm {
namespace {

// A quoted line wider than this is cut to a window of this width around the caret.
constexpr std::size_t kMaxQuotedWidth = 160;
constexpr std::string_view kCut = "...";
constexpr std::size_t kGutterWidth = 5;

const char* SeverityColor(Severity severity) {
  switch (severity) {
    case Severity::Note: return "\x1b[1;36m";
    case Severity::Warning: return "\x1b[1;35m";
    case Severity::Error: return "\x1b[1;31m";
  }
  return "";
}

bool IsContinuation(unsigned char byte) { return (byte & 0xC0) == 0x80; }

// Bytes of the well-formed UTF-8 character at `p` that a terminal shows as
// text (1 for printable ASCII), or 0 for a control character (C0, DEL, C1)
// or a byte that is not UTF-8: those are shown escaped.
std::size_t PrintableLength(std::string_view text, std::size_t p) {
  const auto lead = static_cast<unsigned char>(text[p]);
  if (lead < 0x80) return lead >= 0x20 && lead != 0x7F ? 1 : 0;
  std::size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 && lead <= 0xDF ? 2 : 0;
  if (length == 0 || lead > 0xF4 || p + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if (!IsContinuation(static_cast<unsigned char>(text[p + i]))) return 0;
  }
  const auto second = static_cast<unsigned char>(text[p + 1]);
  if (lead == 0xC2 && second < 0xA0) return 0;                      // C1 controls U+0080-U+009F
  if ((lead == 0xE0 && second < 0xA0) || (lead == 0xF0 && second < 0x90)) return 0;  // overlong
  if ((lead == 0xED && second > 0x9F) || (lead == 0xF4 && second > 0x8F)) return 0;  // surrogate, > U+10FFFF
  return length;
}

// One character of a quoted line as the terminal shows it.
struct ShownCharacter {
  std::size_t byte;  // where it begins in the line
  std::string text;  // itself, a tab, or an escape such as \x1b
  std::size_t width; // columns on screen
};

std::vector<ShownCharacter> ShownCharacters(std::string_view line) {
  std::vector<ShownCharacter> shown;
  for (std::size_t p = 0; p < line.size();) {
    if (line[p] == '\t') {
      shown.push_back({p, "\t", 1});
      ++p;
    } else if (std::size_t length = PrintableLength(line, p)) {
      shown.push_back({p, std::string(line.substr(p, length)), 1});
      p += length;
    } else {
      shown.push_back({p, fmt::format("\\x{:02x}", static_cast<unsigned char>(line[p])), 4});
      ++p;
    }
  }
  return shown;
}

}  // namespace

std::string EscapeControlCharacters(std::string_view text) {
  std::string escaped;
  for (const ShownCharacter& character : ShownCharacters(text)) escaped += character.text;
  return escaped;
}

namespace {

void RenderHeader(const SourceManager& sources, SourceSpan span, Severity severity, const std::string& message,
                  std::ostream& out, ConsoleStyle style) {
  if (style.color) out << "\x1b[1m";
  if (span.valid()) {
    LineColumn where = sources.ResolveBegin(span);
    out << EscapeControlCharacters(sources.file(span.file).path) << ':' << where.line << ':' << where.column << ": ";
  } else {
    out << "cdpm: ";
  }
  if (style.color) out << SeverityColor(severity);
  out << SeverityName(severity) << ": ";
  if (style.color) out << "\x1b[0m\x1b[1m";
  out << EscapeControlCharacters(message);
  if (style.color) out << "\x1b[0m";
  out << '\n';
}

// The source line, control characters escaped and cut to a window around the
// span when it is wide, and the caret line under the part of the span on that line.
void RenderSnippet(const SourceManager& sources, SourceSpan span, std::ostream& out, ConsoleStyle style) {
  if (!span.valid()) return;
  LineColumn where = sources.ResolveBegin(span);
  std::string_view whole_line = sources.LineText(span.file, where.line);
  std::size_t start_byte = std::min<std::size_t>(where.column - 1, whole_line.size());
  std::size_t span_bytes = span.end > span.begin ? span.end - span.begin : 1;
  // Only the bytes that can reach the window are looked at, so that a
  // megabyte-long line costs no more than a short one: a character takes at
  // most 4 bytes and at least one column.
  constexpr std::size_t kReach = 4 * kMaxQuotedWidth;
  std::size_t first_byte = start_byte > kReach ? start_byte - kReach : 0;
  while (first_byte > 0 && IsContinuation(static_cast<unsigned char>(whole_line[first_byte]))) --first_byte;
  std::string_view line = whole_line.substr(first_byte, start_byte - first_byte + span_bytes + kReach);
  bool cut_before = first_byte > 0;
  bool cut_after = first_byte + line.size() < whole_line.size();
  start_byte -= first_byte;
  std::size_t end_byte = std::min(line.size(), start_byte + span_bytes);
  std::vector<ShownCharacter> shown = ShownCharacters(line);
  // Characters [first_marked, past_marked) lie under the span; the caret alone when it is empty or past the end.
  auto character_at = [&](std::size_t byte) {
    return static_cast<std::size_t>(
        std::lower_bound(shown.begin(), shown.end(), byte,
                         [](const ShownCharacter& character, std::size_t b) { return character.byte < b; }) -
        shown.begin());
  };
  std::size_t first_marked = character_at(start_byte);
  std::size_t past_marked = std::max(first_marked + 1, character_at(end_byte));

  std::vector<std::size_t> column(shown.size() + 1, 0);  // where each character begins on screen
  for (std::size_t i = 0; i < shown.size(); ++i) column[i + 1] = column[i] + shown[i].width;
  std::size_t window_begin = 0;
  std::size_t window_end = shown.size();
  if (column.back() > kMaxQuotedWidth || cut_before || cut_after) {
    // Start a third of the width before the caret, so the span and what follows it show.
    std::size_t caret_column = column[std::min(first_marked, shown.size())];
    std::size_t left = caret_column > kMaxQuotedWidth / 3 ? caret_column - kMaxQuotedWidth / 3 : 0;
    while (window_begin < shown.size() && column[window_begin] < left) ++window_begin;
    window_end = window_begin;
    while (window_end < shown.size() && column[window_end + 1] - column[window_begin] <= kMaxQuotedWidth) ++window_end;
  }

  std::string number = std::to_string(where.line);
  if (number.size() < kGutterWidth) number.insert(0, kGutterWidth - number.size(), ' ');
  std::string gutter(number.size(), ' ');
  std::string text;
  std::string marker;
  if (cut_before || window_begin > 0) {
    text += kCut;
    marker += std::string(kCut.size(), ' ');
  }
  for (std::size_t i = window_begin; i < window_end; ++i) text += shown[i].text;
  if (cut_after || window_end < shown.size()) text += kCut;
  out << number << " | " << text << '\n';

  for (std::size_t i = window_begin; i < std::min(first_marked, window_end); ++i) {
    marker += shown[i].text == "\t" ? std::string("\t") : std::string(shown[i].width, ' ');
  }
  std::size_t marked_end = std::min(past_marked, std::max(window_end, first_marked + 1));
  std::size_t marked_width = 0;
  for (std::size_t i = first_marked; i < marked_end; ++i) marked_width += i < shown.size() ? shown[i].width : 1;
  marked_width = std::max<std::size_t>(1, marked_width);
  out << gutter << " | " << marker;
  if (style.color) out << "\x1b[1;32m";
  out << '^' << std::string(marked_width - 1, '~');
  if (style.color) out << "\x1b[0m";
  out << '\n';
}

nlohmann::json LocationJson(const SourceManager& sources, SourceSpan span) {
  nlohmann::json json = nlohmann::json::object();
  if (!span.valid()) return json;
  LineColumn begin = sources.ResolveBegin(span);
  LineColumn end = sources.Resolve(span.file, span.end);
  json["file"] = sources.file(span.file).path;
  json["line"] = begin.line;
  json["column"] = begin.column;
  json["end_line"] = end.line;
  json["end_column"] = end.column;
  return json;
}

}  // namespace

void RenderConsole(const SourceManager& sources, const Diagnostic& diagnostic, std::ostream& out,
                   ConsoleStyle style) {
  RenderHeader(sources, diagnostic.span, diagnostic.severity, diagnostic.message, out, style);
  RenderSnippet(sources, diagnostic.span, out, style);
  for (const DiagnosticNote& note : diagnostic.notes) {
    RenderHeader(sources, note.span, Severity::Note, note.message, out, style);
    RenderSnippet(sources, note.span, out, style);
  }
}

void RenderConsole(const DiagnosticEngine& engine, std::ostream& out, ConsoleStyle style) {
  for (const Diagnostic& diagnostic : engine.diagnostics()) RenderConsole(engine.sources(), diagnostic, out, style);
}

nlohmann::json RenderJson(const DiagnosticEngine& engine) {
  nlohmann::json list = nlohmann::json::array();
  for (const Diagnostic& diagnostic : engine.diagnostics()) {
    nlohmann::json json = LocationJson(engine.sources(), diagnostic.span);
    json["severity"] = std::string(SeverityName(diagnostic.severity));
    json["id"] = std::string(KindOf(diagnostic.id).name);
    json["message"] = diagnostic.message;
    nlohmann::json notes = nlohmann::json::array();
    for (const DiagnosticNote& note : diagnostic.notes) {
      nlohmann::json note_json = LocationJson(engine.sources(), note.span);
      note_json["message"] = note.message;
      notes.push_back(std::move(note_json));
    }
    json["notes"] = std::move(notes);
    list.push_back(std::move(json));
  }
  return list;
}

}  // namespace cdpm
