#pragma once

// After a syntax error the parser skips text (ast::SyntaxGap), so what that
// text declared or defined is missing from the module. Resolving the rest
// still finds the real errors of the statements that parsed, as Clang does,
// but an unknown name or a missing equation whose name occurs in skipped text
// is the syntax error's echo, not a second mistake: those are left out.

#include <string>
#include <unordered_set>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/sema/global_scope.h"

namespace cdpm::sema {

class SkippedText {
 public:
  SkippedText(const SourceManager& sources, const std::vector<SourceModule>& modules);

  // A whole model, function, application, system or import was skipped: the names it
  // declared are unknown, so resolving would mostly report its absence.
  bool skipped_top_level_item() const { return skipped_top_level_item_; }

  // Whether `diagnostic` reports a name that skipped text may have declared or defined.
  bool Explains(const Diagnostic& diagnostic) const;

 private:
  const SourceManager& sources_;
  std::unordered_set<std::string> words_;  // every identifier in skipped text
  bool skipped_top_level_item_ = false;
};

}  // namespace cdpm::sema
