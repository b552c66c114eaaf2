#include "compiler/sema/follow_on_errors.h"

#include <string_view>

namespace cdpm::sema {
namespace {

bool IdentifierStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IdentifierPart(char c) { return IdentifierStart(c) || (c >= '0' && c <= '9'); }

// The diagnostics whose span is a name that may be missing because its
// declaration or definition was skipped.
bool NamesAMissingThing(DiagnosticId id) {
  switch (id) {
    case DiagnosticId::UnknownVariable:
    case DiagnosticId::UnknownVariableInFunction:
    case DiagnosticId::UnknownFunction:
    case DiagnosticId::UnknownModel:
    case DiagnosticId::UnknownComponent:
    case DiagnosticId::UnknownMember:
    case DiagnosticId::UnknownOverride:
    case DiagnosticId::UnknownSystemApplication:
    case DiagnosticId::UnknownSystemMember:
    case DiagnosticId::UnknownApplicationComponent:
    case DiagnosticId::MissingStateEquation:
    case DiagnosticId::MissingAlgebraicEquation:
    case DiagnosticId::MissingDefinition: return true;
    default: return false;
  }
}

}  // namespace

SkippedText::SkippedText(const SourceManager& sources, const std::vector<SourceModule>& modules) : sources_(sources) {
  for (const SourceModule& source : modules) {
    for (const ast::SyntaxGap& gap : source.module->syntax_gaps) {
      skipped_top_level_item_ = skipped_top_level_item_ || gap.top_level;
      const std::string_view text = sources.Text(gap.span);
      for (std::size_t i = 0; i < text.size();) {
        if (!IdentifierStart(text[i]) || (i > 0 && IdentifierPart(text[i - 1]))) {
          ++i;
          continue;
        }
        std::size_t end = i;
        while (end < text.size() && IdentifierPart(text[end])) ++end;
        words_.emplace(text.substr(i, end - i));
        i = end;
      }
    }
  }
}

bool SkippedText::Explains(const Diagnostic& diagnostic) const {
  if (!NamesAMissingThing(diagnostic.id) || !diagnostic.span.valid()) return false;
  const std::string_view text = sources_.Text(diagnostic.span);
  std::size_t end = 0;
  while (end < text.size() && IdentifierPart(text[end])) ++end;
  return end > 0 && words_.count(std::string(text.substr(0, end))) > 0;
}

}  // namespace cdpm::sema
