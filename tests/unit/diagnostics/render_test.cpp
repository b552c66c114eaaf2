#include <gtest/gtest.h>

#include <sstream>

#include "compiler/diagnostics/render.h"

namespace cdpm {
namespace {

constexpr const char* kSource =
    "model M {\n"
    "  state theta;\n"
    "  equations {\n"
    "    dtheta.ddt = g*sin(thetta);\n"
    "  }\n"
    "}\n";

SourceSpan SpanOf(const SourceManager& sources, FileId file, std::string_view text) {
  auto begin = static_cast<std::uint32_t>(sources.file(file).text.find(text));
  return {file, begin, begin + static_cast<std::uint32_t>(text.size())};
}

// The layout of the CLI contract's example: header, source line, caret and tildes.
TEST(RenderConsole, MatchesTheContractLayout) {
  SourceManager sources;
  FileId file = sources.AddFile("pend.cdpm", kSource);
  DiagnosticEngine engine(sources);
  engine.EmitText(SpanOf(sources, file, "thetta"), DiagnosticId::CannotReadFile,
                  "unknown variable 'thetta'; did you mean 'theta'?");
  std::ostringstream out;
  RenderConsole(engine, out);
  EXPECT_EQ(out.str(),
            "pend.cdpm:4:24: error: unknown variable 'thetta'; did you mean 'theta'?\n"
            "    4 |     dtheta.ddt = g*sin(thetta);\n"
            "      |                        ^~~~~~\n");
}

// Control characters, C1 controls and stray bytes are written as escapes; UTF-8 text and tabs stay.
TEST(EscapeControlCharacters, EscapesWhatATerminalWouldObey) {
  EXPECT_EQ(EscapeControlCharacters("a\x1b[2J\x07" "b\tc\x7f"), "a\\x1b[2J\\x07b\tc\\x7f");
  EXPECT_EQ(EscapeControlCharacters("\xc2\x9b \xff \xc3\xa9"), "\\xc2\\x9b \\xff \xc3\xa9");
}

// The caret stays under its token when escapes before it widen the line, and UTF-8 counts one column.
TEST(RenderConsole, CaretFollowsEscapesAndUtf8) {
  SourceManager sources;
  FileId file = sources.AddFile("m.cdpm", "x = \"\x1b\xc3\xa9\" + y;\n");
  DiagnosticEngine engine(sources);
  engine.EmitText(SpanOf(sources, file, "y"), DiagnosticId::CannotReadFile, "unknown variable 'y'");
  std::ostringstream out;
  RenderConsole(engine, out);
  EXPECT_EQ(out.str(),
            "m.cdpm:1:13: error: unknown variable 'y'\n"
            "    1 | x = \"\\x1b\xc3\xa9\" + y;\n"
            "      |               ^\n");
}

TEST(RenderConsole, NotesFollowWithTheirOwnLocation) {
  SourceManager sources;
  FileId file = sources.AddFile("m.cdpm", kSource);
  DiagnosticEngine engine(sources);
  engine.EmitText(SpanOf(sources, file, "thetta"), DiagnosticId::CannotReadFile, "first")
      .NoteText(SpanOf(sources, file, "theta;"), "declared here")
      .NoteText({}, "no location");
  std::ostringstream out;
  RenderConsole(engine, out);
  EXPECT_NE(out.str().find("m.cdpm:2:9: note: declared here\n    2 |   state theta;\n      |         ^~~~~~\n"),
            std::string::npos);
  EXPECT_NE(out.str().find("cdpm: note: no location\n"), std::string::npos);
}

TEST(DiagnosticEngine, StopsAtTheErrorLimit) {
  SourceManager sources;
  DiagnosticEngine engine(sources, 3);
  for (int i = 0; i < 10; ++i) engine.EmitText({}, DiagnosticId::CannotReadFile, "e");
  ASSERT_EQ(engine.diagnostics().size(), 4u);
  EXPECT_EQ(engine.diagnostics().back().id, DiagnosticId::TooManyErrors);
  EXPECT_TRUE(engine.limit_reached());
}

TEST(RenderJson, GivesOneBasedLinesAndColumns) {
  SourceManager sources;
  FileId file = sources.AddFile("pend.cdpm", kSource);
  DiagnosticEngine engine(sources);
  engine.EmitText(SpanOf(sources, file, "thetta"), DiagnosticId::CannotReadFile, "m");
  nlohmann::json json = RenderJson(engine);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["line"], 4);
  EXPECT_EQ(json[0]["column"], 24);
  EXPECT_EQ(json[0]["severity"], "error");
  EXPECT_EQ(json[0]["file"], "pend.cdpm");
}

}  // namespace
}  // namespace cdpm
