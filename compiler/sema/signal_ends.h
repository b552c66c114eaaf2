#pragma once

// What the connects of applications and of systems share: looking up the
// variable an end names, the elements its index picks, and the direction
// rules (a source is an output, state, algebraic or discrete; a destination
// an input).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/sema/expr_lowering.h"
#include "compiler/sema/model_resolver.h"

namespace cdpm::sema {

// The symbol `member` names in `model`; `unknown` reports it, with a suggestion, when there is none.
const Symbol* FindModelMember(const ModelResolution& model, const ast::Identifier& member, DiagnosticId unknown,
                              DiagnosticEngine& diagnostics);

// Elements [first, last) named by `member` or `member[index]`: one, or every
// element of an unindexed array when `whole_array_allowed`.
std::optional<std::pair<std::int64_t, std::int64_t>> ElementRange(const Symbol& symbol, const ast::Module& module,
                                                                  ast::ExprId index, SourceSpan span,
                                                                  bool whole_array_allowed, ExprLowering& lowering,
                                                                  DiagnosticEngine& diagnostics);

// One resolved end of a connect: the symbol, and its text for messages ("pend.T[3]").
struct ConnectEndSymbol {
  const Symbol* symbol = nullptr;
  std::string text;
  SourceSpan span;
};

// False, after reporting each, when the source cannot send or the destination cannot receive.
bool CheckConnectDirections(const ConnectEndSymbol& from, const ConnectEndSymbol& to, DiagnosticEngine& diagnostics);

}  // namespace cdpm::sema
