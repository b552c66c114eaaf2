#include "compiler/sema/model_scope.h"

namespace cdpm::sema {

std::string_view DeclKindName(ast::DeclKind kind) {
  switch (kind) {
    case ast::DeclKind::Const: return "const";
    case ast::DeclKind::Parameter: return "parameter";
    case ast::DeclKind::Input: return "input";
    case ast::DeclKind::Output: return "output";
    case ast::DeclKind::Var: return "var";
    case ast::DeclKind::State: return "state";
    case ast::DeclKind::Algebraic: return "algebraic";
    case ast::DeclKind::Discrete: return "discrete";
  }
  return "var";
}

std::string_view DeclKindWithArticle(ast::DeclKind kind) {
  switch (kind) {
    case ast::DeclKind::Const: return "a const";
    case ast::DeclKind::Parameter: return "a parameter";
    case ast::DeclKind::Input: return "an input";
    case ast::DeclKind::Output: return "an output";
    case ast::DeclKind::Var: return "a var";
    case ast::DeclKind::State: return "a state";
    case ast::DeclKind::Algebraic: return "an algebraic";
    case ast::DeclKind::Discrete: return "a discrete";
  }
  return "a var";
}

std::optional<ir::VarKind> VarKindOf(ast::DeclKind kind) {
  switch (kind) {
    case ast::DeclKind::Const: return std::nullopt;
    case ast::DeclKind::Parameter: return ir::VarKind::Parameter;
    case ast::DeclKind::Input: return ir::VarKind::Input;
    case ast::DeclKind::Output: return ir::VarKind::Output;
    case ast::DeclKind::Var: return ir::VarKind::Var;
    case ast::DeclKind::State: return ir::VarKind::State;
    case ast::DeclKind::Algebraic: return ir::VarKind::Algebraic;
    case ast::DeclKind::Discrete: return ir::VarKind::Discrete;
  }
  return std::nullopt;
}

std::string ElementName(const Symbol& symbol, std::int64_t element) {
  if (!symbol.is_array) return symbol.name();
  return symbol.name() + "[" + std::to_string(element) + "]";
}

}  // namespace cdpm::sema
