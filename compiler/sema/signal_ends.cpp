#include "compiler/sema/signal_ends.h"

#include "compiler/sema/suggest.h"

namespace cdpm::sema {

const Symbol* FindModelMember(const ModelResolution& model, const ast::Identifier& member, DiagnosticId unknown,
                              DiagnosticEngine& diagnostics) {
  const Symbol* symbol = model.scope.Find(member.text);
  if (!symbol || symbol->kind == ast::DeclKind::Const) {
    diagnostics.Emit(member.span, unknown, model.model.name, member.text,
                     SuggestionSuffix(member.text, model.scope.Names()));
    return nullptr;
  }
  return symbol;
}

std::optional<std::pair<std::int64_t, std::int64_t>> ElementRange(const Symbol& symbol, const ast::Module& module,
                                                                  ast::ExprId index, SourceSpan span,
                                                                  bool whole_array_allowed, ExprLowering& lowering,
                                                                  DiagnosticEngine& diagnostics) {
  if (symbol.size_failed) return std::nullopt;
  if (index == ast::kNoExpr) {
    if (!symbol.is_array || whole_array_allowed) return std::pair<std::int64_t, std::int64_t>{0, symbol.size};
    diagnostics.Emit(span, DiagnosticId::ArrayNeedsIndex, symbol.name(), symbol.size)
        .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
    return std::nullopt;
  }
  if (!symbol.is_array) {
    diagnostics.Emit(span, DiagnosticId::NotAnArray, symbol.name(), DeclKindWithArticle(symbol.kind));
    return std::nullopt;
  }
  std::optional<std::int64_t> element = lowering.CompileTimeInteger(module, index, "an index");
  if (!element) return std::nullopt;
  if (*element < 0 || *element >= symbol.size) {
    diagnostics.Emit(module.expr(index).span, DiagnosticId::IndexOutOfRange, *element, symbol.name(), symbol.size,
                     symbol.size - 1)
        .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
    return std::nullopt;
  }
  return std::pair<std::int64_t, std::int64_t>{*element, *element + 1};
}

bool CheckConnectDirections(const ConnectEndSymbol& from, const ConnectEndSymbol& to, DiagnosticEngine& diagnostics) {
  const ast::DeclKind from_kind = from.symbol->kind;
  bool ok = true;
  if (from_kind != ast::DeclKind::Output && from_kind != ast::DeclKind::State && from_kind != ast::DeclKind::Algebraic &&
      from_kind != ast::DeclKind::Discrete) {
    diagnostics.Emit(from.span, DiagnosticId::ConnectSourceDirection, from.text, DeclKindWithArticle(from_kind))
        .Note(from.symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, from.symbol->name());
    ok = false;
  }
  if (to.symbol->kind == ast::DeclKind::Discrete) {
    diagnostics.Emit(to.span, DiagnosticId::ConnectToDiscrete, to.text)
        .Note(to.symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, to.symbol->name());
    ok = false;
  } else if (to.symbol->kind != ast::DeclKind::Input) {
    diagnostics.Emit(to.span, DiagnosticId::ConnectDestinationDirection, to.text, DeclKindWithArticle(to.symbol->kind))
        .Note(to.symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, to.symbol->name());
    ok = false;
  }
  return ok;
}

}  // namespace cdpm::sema
