#include "tests/unit/parse/parse_test_support.h"

#include <fmt/format.h>

#include <memory>

#include "compiler/parse/parser.h"

namespace cdpm::parse::testing {
namespace {

const char* BinarySymbol(ast::BinaryOp op) {
  switch (op) {
    case ast::BinaryOp::Add: return "+";
    case ast::BinaryOp::Sub: return "-";
    case ast::BinaryOp::Mul: return "*";
    case ast::BinaryOp::Div: return "/";
    case ast::BinaryOp::Pow: return "^";
    case ast::BinaryOp::Less: return "<";
    case ast::BinaryOp::LessEqual: return "<=";
    case ast::BinaryOp::Greater: return ">";
    case ast::BinaryOp::GreaterEqual: return ">=";
    case ast::BinaryOp::Equal: return "==";
    case ast::BinaryOp::NotEqual: return "!=";
    case ast::BinaryOp::And: return "&&";
    case ast::BinaryOp::Or: return "||";
  }
  return "?";
}

const char* UnarySymbol(ast::UnaryOp op) {
  switch (op) {
    case ast::UnaryOp::Negate: return "-";
    case ast::UnaryOp::Plus: return "+";
    case ast::UnaryOp::Not: return "!";
  }
  return "?";
}

}  // namespace

std::vector<std::string> Parsed::Messages() const {
  std::vector<std::string> messages;
  for (const Diagnostic& diagnostic : diagnostics.diagnostics()) {
    LineColumn where = diagnostic.span.valid() ? sources.ResolveBegin(diagnostic.span) : LineColumn{};
    messages.push_back(fmt::format("{}:{}: {}", where.line, where.column, diagnostic.message));
  }
  return messages;
}

std::string Parsed::Text(SourceSpan span) const { return std::string(sources.Text(span)); }

std::string Parsed::Show(ast::ExprId id) const {
  const ast::Expr& expr = module.expr(id);
  auto operand = [&](std::size_t i) { return Show(expr.operands[i]); };
  switch (expr.kind) {
    case ast::ExprKind::Number: return fmt::format("{}", expr.number);
    case ast::ExprKind::Name: return expr.name;
    case ast::ExprKind::Unary: return fmt::format("({}{})", UnarySymbol(expr.unary_op), operand(0));
    case ast::ExprKind::Binary:
      return fmt::format("({} {} {})", operand(0), BinarySymbol(expr.binary_op), operand(1));
    case ast::ExprKind::Conditional: return fmt::format("({} ? {} : {})", operand(0), operand(1), operand(2));
    case ast::ExprKind::Call: {
      std::string arguments;
      for (std::size_t i = 0; i < expr.operands.size(); ++i) arguments += (i ? ", " : "") + operand(i);
      return fmt::format("{}({})", expr.name, arguments);
    }
    case ast::ExprKind::Index: return fmt::format("{}[{}]", operand(0), operand(1));
    case ast::ExprKind::Ddt: return fmt::format("{}.ddt", operand(0));
    case ast::ExprKind::Reduction:
      return fmt::format("{}({} in {}..{}, {})", expr.name, module.reduction_iterator(expr).text, operand(0),
                         operand(1), operand(2));
  }
  return "?";
}

std::unique_ptr<Parsed> ParseText(std::string text) {
  auto parsed = std::make_unique<Parsed>();
  FileId file = parsed->sources.AddFile("test.cdpm", std::move(text));
  parsed->module = Parse(parsed->sources, file, parsed->diagnostics);
  return parsed;
}

}  // namespace cdpm::parse::testing
