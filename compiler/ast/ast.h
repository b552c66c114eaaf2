#pragma once

// The parser's output: one Module per file. Nodes live in the module's vectors
// and refer to each other by index, so a module is a plain value.

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "cdpm/typed_id.h"
#include "compiler/diagnostics/source_manager.h"

namespace cdpm::ast {

using ExprId = TypedId<struct AstExprTag>;  // into Module::exprs
using EquationId = std::uint32_t;
inline constexpr ExprId kNoExpr{UINT32_MAX};

enum class ExprKind : std::uint8_t {
  Number,     // number
  Name,       // name (also `time`, `pi`, and application words such as `false` or `DAE`)
  Unary,      // unary_op operands[0]
  Binary,     // operands[0] binary_op operands[1]
  Conditional,  // operands[0] ? operands[1] : operands[2]
  Call,       // name(operands...)
  Index,      // operands[0][operands[1]]
  Ddt,        // operands[0].ddt
  Reduction,  // name(iterator in operands[0]..operands[1], operands[2]); name is "sum" or "prod"
};

enum class UnaryOp : std::uint8_t { Negate, Plus, Not };
enum class BinaryOp : std::uint8_t { Add, Sub, Mul, Div, Pow, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, And, Or };

struct Identifier {
  std::string text;
  SourceSpan span;
};

// An expression's operands: up to three held inline (every kind but a call
// with more arguments), so that most nodes own no heap allocation.
class Operands {
 public:
  Operands() = default;
  Operands(std::initializer_list<ExprId> ids) { Assign(ids.begin(), ids.end()); }
  explicit Operands(const std::vector<ExprId>& ids) { Assign(ids.data(), ids.data() + ids.size()); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const ExprId* begin() const { return size_ <= kInline ? inline_.data() : overflow_.data(); }
  const ExprId* end() const { return begin() + size_; }
  std::reverse_iterator<const ExprId*> rbegin() const { return std::reverse_iterator<const ExprId*>(end()); }
  std::reverse_iterator<const ExprId*> rend() const { return std::reverse_iterator<const ExprId*>(begin()); }
  ExprId operator[](std::size_t i) const { return begin()[i]; }

 private:
  static constexpr std::size_t kInline = 3;

  void Assign(const ExprId* first, const ExprId* last) {
    size_ = static_cast<std::uint32_t>(last - first);
    if (size_ <= kInline) {
      std::copy(first, last, inline_.begin());
    } else {
      overflow_.assign(first, last);
    }
  }

  std::array<ExprId, kInline> inline_{};
  std::uint32_t size_ = 0;
  std::vector<ExprId> overflow_;  // used only beyond kInline operands
};

struct Expr {
  ExprKind kind = ExprKind::Number;
  UnaryOp unary_op = UnaryOp::Negate;
  BinaryOp binary_op = BinaryOp::Add;
  std::uint32_t reduction = UINT32_MAX;  // Reduction: its index in Module::reduction_iterators
  SourceSpan span;
  double number = 0;
  std::string name;  // Name, Call, Reduction
  Operands operands;
};

struct Import {
  std::string path;  // unescaped string contents
  SourceSpan span;   // the string literal
};

struct Function {
  Identifier name;
  std::vector<Identifier> parameters;
  ExprId body = kNoExpr;
  SourceSpan span;
};

enum class DeclKind : std::uint8_t { Const, Parameter, Input, Output, Var, State, Algebraic, Discrete };

struct Attribute {
  Identifier name;
  ExprId value = kNoExpr;   // a number-valued attribute
  bool is_string = false;   // a string-valued attribute such as unit = "m/s"
  std::string string_value;
  SourceSpan span;
};

// One declared name: `state T[N](start = 300, unit = "K") = 300 "temperature"`.
struct Declaration {
  DeclKind kind = DeclKind::Var;
  SourceSpan kind_span;
  Identifier name;
  ExprId size = kNoExpr;
  std::vector<Attribute> attributes;
  ExprId value = kNoExpr;
  std::string description;
  SourceSpan span;
};

enum class TargetSuffix : std::uint8_t { None, Ddt, Residual };

struct EquationTarget {
  Identifier name;
  ExprId index = kNoExpr;
  TargetSuffix suffix = TargetSuffix::None;
  SourceSpan span;
};

// An item of the equations block. `when` blocks and their statements share
// this node so that `for` nests around and inside them alike; sema decides
// which statement belongs where.
enum class EquationKind : std::uint8_t {
  Assign,     // target = rhs;
  For,        // for iterator in lower..upper { body }
  When,       // when condition { body }
  Reinit,     // reinit(target, rhs);
  Terminate,  // terminate("reason");
};

struct Equation {
  EquationKind kind = EquationKind::Assign;
  SourceSpan span;
  EquationTarget target;          // Assign, Reinit
  ExprId rhs = kNoExpr;           // Assign, Reinit
  Identifier iterator;            // For
  ExprId lower = kNoExpr;         // For: lower..upper, half-open
  ExprId upper = kNoExpr;
  ExprId condition = kNoExpr;     // When
  std::vector<EquationId> body;   // For, When
  std::string reason;             // Terminate: the unescaped string
  SourceSpan reason_span;         // Terminate: the string literal
};

struct Model {
  Identifier name;
  std::string description;
  std::vector<Declaration> declarations;
  std::vector<EquationId> equations;  // the top level of the equations block
  std::vector<SourceSpan> equation_blocks;  // every `equations { }` seen; more than one is an error
  SourceSpan span;
};

// `name = value;` or `name[index] = value;` inside an application, integrator or component.
struct Setting {
  Identifier name;
  ExprId index = kNoExpr;
  ExprId value = kNoExpr;
  SourceSpan span;
};

struct Integrator {
  Identifier algorithm;
  std::vector<Setting> properties;
  SourceSpan span;
};

struct Component {
  Identifier name;
  Identifier model;
  std::vector<Setting> settings;
  SourceSpan span;
};

// `component.member` or `component.member[index]`.
struct Endpoint {
  Identifier component;
  Identifier member;
  ExprId index = kNoExpr;
  SourceSpan span;
};

struct Connect {
  Endpoint from;
  Endpoint to;
  SourceSpan span;
};

struct Application {
  Identifier name;
  std::vector<Setting> settings;
  std::vector<Integrator> integrators;
  std::vector<Component> components;
  std::vector<Connect> connects;
  SourceSpan span;
};

// `plant.motor.speed[2]` in a system's connect: names joined by dots (sema
// asks for member.component.variable) and an optional index.
struct SystemEndpoint {
  std::vector<Identifier> path;
  ExprId index = kNoExpr;
  SourceSpan span;
};

struct SystemConnect {
  SystemEndpoint from;
  SystemEndpoint to;
  SourceSpan span;
};

// `application plant : Plant;` or `application plant : Plant { rank = 1; }`.
struct SystemMember {
  Identifier name;
  Identifier application;
  std::vector<Setting> settings;
  SourceSpan span;
};

struct System {
  Identifier name;
  std::vector<Setting> settings;
  std::vector<SystemMember> members;
  std::vector<SystemConnect> connects;
  SourceSpan span;
};

// Text the parser skipped after a syntax error: what it would have declared
// or defined is unknown, so names in it may be missing from the module.
struct SyntaxGap {
  SourceSpan span;
  bool top_level = false;  // a whole model, function, application, system or import
};

struct Module {
  FileId file = kNoFile;
  std::vector<SyntaxGap> syntax_gaps;
  std::vector<Expr> exprs;
  // The iterator of each reduction, kept out of Expr since no other node needs one.
  std::vector<Identifier> reduction_iterators;
  std::vector<Equation> equations;
  std::vector<Import> imports;
  std::vector<Function> functions;
  std::vector<Model> models;
  std::vector<Application> applications;
  std::vector<System> systems;

  const Expr& expr(ExprId id) const { return exprs[id.value]; }
  bool Has(ExprId id) const { return id.value < exprs.size(); }
  const Identifier& reduction_iterator(const Expr& reduction) const { return reduction_iterators[reduction.reduction]; }
  const Equation& equation(EquationId id) const { return equations[id]; }
};

}  // namespace cdpm::ast
