#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "compiler/diagnostics/diagnostic_kinds.h"
#include "compiler/diagnostics/source_manager.h"

namespace cdpm {

struct DiagnosticNote {
  SourceSpan span;  // may be invalid: a note with no location
  std::string message;
};

struct Diagnostic {
  DiagnosticId id;
  Severity severity;
  SourceSpan span;  // may be invalid: a diagnostic about no one place
  std::string message;
  std::vector<DiagnosticNote> notes;
};

// Returned by DiagnosticEngine::Emit so that notes can be chained on.
class DiagnosticBuilder {
 public:
  static constexpr std::size_t kDropped = SIZE_MAX;

  DiagnosticBuilder(std::vector<Diagnostic>& diagnostics, std::size_t index)
      : diagnostics_(diagnostics), index_(index) {}

  template <typename... Args>
  DiagnosticBuilder& Note(SourceSpan span, DiagnosticId id, Args&&... args);
  DiagnosticBuilder& NoteText(SourceSpan span, std::string message);

 private:
  std::vector<Diagnostic>& diagnostics_;
  std::size_t index_;  // kDropped once the error limit is reached
};

// Collects diagnostics in emission order; rendering is left to consumers.
class DiagnosticEngine {
 public:
  static constexpr std::size_t kDefaultErrorLimit = 100;

  explicit DiagnosticEngine(const SourceManager& sources, std::size_t error_limit = kDefaultErrorLimit)
      : sources_(sources), error_limit_(error_limit) {}

  template <typename... Args>
  DiagnosticBuilder Emit(SourceSpan span, DiagnosticId id, Args&&... args) {
    return EmitText(span, id, Format(id, std::forward<Args>(args)...));
  }
  DiagnosticBuilder EmitText(SourceSpan span, DiagnosticId id, std::string message);
  // A diagnostic another engine collected, with its notes, under this engine's error limit.
  DiagnosticBuilder PassOn(const Diagnostic& diagnostic);

  template <typename... Args>
  static std::string Format(DiagnosticId id, Args&&... args) {
    return fmt::format(fmt::runtime(KindOf(id).text), std::forward<Args>(args)...);
  }

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  const SourceManager& sources() const { return sources_; }
  std::size_t error_count() const { return error_count_; }
  std::size_t warning_count() const { return warning_count_; }
  bool has_errors() const { return error_count_ > 0; }
  bool limit_reached() const { return limit_reached_; }

 private:
  const SourceManager& sources_;
  std::size_t error_limit_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t error_count_ = 0;
  std::size_t warning_count_ = 0;
  bool limit_reached_ = false;
};

template <typename... Args>
DiagnosticBuilder& DiagnosticBuilder::Note(SourceSpan span, DiagnosticId id, Args&&... args) {
  return NoteText(span, DiagnosticEngine::Format(id, std::forward<Args>(args)...));
}

}  // namespace cdpm
