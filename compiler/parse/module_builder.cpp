#include "compiler/parse/module_builder.h"

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "compiler/parse/utf8.h"

namespace cdpm::parse {
namespace {

constexpr std::size_t kMaxQuotedNumberLength = 40;

bool IsIdentifierChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// A byte that no token of the language starts with, nor continues.
bool IsInvalidSourceByte(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x7F) return true;
  if (byte < 0x20) return c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f';
  return std::string_view("$@#`'\\~").find(c) != std::string_view::npos;
}

bool ClosesBlock(DiagnosticId id) {
  switch (id) {
    case DiagnosticId::ExpectedCloseBraceForLoop:
    case DiagnosticId::ExpectedCloseBraceWhen:
    case DiagnosticId::ExpectedCloseBraceEquations:
    case DiagnosticId::ExpectedCloseBraceModel:
    case DiagnosticId::ExpectedCloseBraceIntegrator:
    case DiagnosticId::ExpectedCloseBraceComponent:
    case DiagnosticId::ExpectedCloseBraceApplication:
    case DiagnosticId::ExpectedCloseBraceSystem:
    case DiagnosticId::ExpectedCloseBraceSystemMember:
      return true;
    default:
      return false;
  }
}

// Estimates, from above, of what a text holds, so that the module's largest
// vectors are reserved once instead of being copied as they grow.
struct SizeEstimate {
  std::size_t expressions = 0;  // every node begins at an identifier, a number or an operator character
  std::size_t equations = 0;    // every assignment ends at a semicolon (loops, being few, are not counted)
};

SizeEstimate EstimateSizes(std::string_view text) {
  SizeEstimate estimate;
  bool in_word = false;
  for (char c : text) {
    bool word = IsIdentifierChar(c);
    if (word ? !in_word : std::string_view("+-*/^<>=!&|?[.").find(c) != std::string_view::npos) {
      ++estimate.expressions;
    }
    if (c == ';') ++estimate.equations;
    in_word = word;
  }
  return estimate;
}

std::string_view WordIn(const char* begin, const char* end) {
  const char* p = begin;
  while (p < end && IsIdentifierChar(*p)) ++p;
  return std::string_view(begin, static_cast<std::size_t>(p - begin));
}

// Whether the text after a word opens an argument list.
bool IsCall(const char* after_word, const char* end) {
  while (after_word < end && (*after_word == ' ' || *after_word == '\t')) ++after_word;
  return after_word < end && *after_word == '(';
}

// The word 'if', 'then' or 'else' of an 'if ... then ... else' that someone
// wrote for a conditional, when a syntax error at `where` comes from one: the
// error is at 'then', just after 'if' (which the grammar read as a name), or
// in an item that begins with 'else'; nullptr otherwise.
const char* IfThenElseWord(const char* item_begin, const char* where, const char* end) {
  if (WordIn(where, end) == "then") return where;
  if (WordIn(item_begin, end) == "else") return item_begin;
  const char* previous_end = PreviousTokenEnd(item_begin, where);
  const char* previous = previous_end;
  while (previous > item_begin && IsIdentifierChar(previous[-1])) --previous;
  bool is_if = previous_end != where && WordIn(previous, previous_end) == "if";
  return is_if ? previous : nullptr;
}

}  // namespace

std::string WordAt(const char* where, const char* end) {
  const char* p = where;
  while (p < end && IsIdentifierChar(*p)) ++p;
  return std::string(where, p);
}

ModuleBuilder::ModuleBuilder(std::string_view text, FileId file, DiagnosticEngine& diagnostics)
    : text_(text), file_(file), diagnostics_(diagnostics) {
  module_.file = file;
  SizeEstimate estimate = EstimateSizes(text);
  module_.exprs.reserve(estimate.expressions);
  module_.equations.reserve(estimate.equations);
}

ModuleBuilder::Checkpoint ModuleBuilder::Save() const {
  const ast::Model* model = module_.models.empty() ? nullptr : &module_.models.back();
  const ast::Application* application = module_.applications.empty() ? nullptr : &module_.applications.back();
  const ast::System* system = module_.systems.empty() ? nullptr : &module_.systems.back();
  return {operands_.size(),
          call_marks_.size(),
          unary_marks_.size(),
          prefix_operators_.size(),
          reductions_.size(),
          open_blocks_.size(),
          block_begins_.size(),
          open_braces_.size(),
          setting_target_,
          module_.models.size(),
          module_.applications.size(),
          model ? model->declarations.size() : 0,
          application ? application->integrators.size() : 0,
          application ? application->components.size() : 0,
          application ? application->connects.size() : 0,
          module_.systems.size(),
          system ? system->members.size() : 0,
          system ? system->connects.size() : 0};
}

void ModuleBuilder::Restore(const Checkpoint& checkpoint) {
  operands_.resize(checkpoint.operands);
  call_marks_.resize(checkpoint.call_marks);
  unary_marks_.resize(checkpoint.unary_marks);
  prefix_operators_.resize(checkpoint.prefix_operators);
  reductions_.resize(checkpoint.reductions);
  open_blocks_.resize(checkpoint.open_blocks);
  block_begins_.resize(checkpoint.block_begins);
  open_braces_.resize(checkpoint.open_braces);
  setting_target_ = checkpoint.setting_target;
  // Parts only grow while a statement is parsed, so shrinking to the saved
  // counts drops what the failed one added. A failed top-level item stays,
  // for the parser's tests: resolution stops at one (SkippedText).
  if (!module_.models.empty() && module_.models.size() == checkpoint.models) {
    std::vector<ast::Declaration>& declarations = module_.models.back().declarations;
    if (declarations.size() > checkpoint.declarations) declarations.resize(checkpoint.declarations);
  }
  if (!module_.applications.empty() && module_.applications.size() == checkpoint.applications) {
    ast::Application& application = module_.applications.back();
    if (application.integrators.size() > checkpoint.integrators) application.integrators.resize(checkpoint.integrators);
    if (application.components.size() > checkpoint.components) application.components.resize(checkpoint.components);
    if (application.connects.size() > checkpoint.connects) application.connects.resize(checkpoint.connects);
  }
  if (!module_.systems.empty() && module_.systems.size() == checkpoint.systems) {
    ast::System& system = module_.systems.back();
    if (system.members.size() > checkpoint.system_members) system.members.resize(checkpoint.system_members);
    if (system.connects.size() > checkpoint.system_connects) system.connects.resize(checkpoint.system_connects);
  }
}

void ModuleBuilder::ReportSyntaxFailure(const SyntaxFailure& failure, const char* item_begin) {
  const std::uint32_t raw_offset = Offset(failure.where);
  // One error per place: the enclosing blocks that fail at the same spot say nothing new.
  if (raw_offset == last_error_offset_) return;
  last_error_offset_ = raw_offset;

  const char* end = text_.data() + text_.size();
  const char* where = failure.where;
  DiagnosticId id = failure.id;
  std::string argument = failure.argument;
  // Words from other modelling languages, used as there: say what cdpm writes instead.
  if (id == DiagnosticId::ReservedWordAsName && argument == "der" && IsCall(where + 3, end)) {
    id = DiagnosticId::DerIsReserved;
  }
  const char* if_then_else = IfThenElseWord(item_begin, where, end);
  if (if_then_else != nullptr) {
    // The 'else' after an 'if ... then' already reported says nothing new.
    if (last_error_id_ == DiagnosticId::NoIfThenElse && WordIn(if_then_else, end) == "else") return;
    id = DiagnosticId::NoIfThenElse;
    where = if_then_else;
  }
  last_error_id_ = id;
  SourceSpan span;
  if (where < end && IsInvalidSourceByte(*where) && id != DiagnosticId::UnterminatedString &&
      id != DiagnosticId::InvalidEscape) {
    id = DiagnosticId::InvalidCharacter;
    argument = DescribeCharacter(where, end);
    std::size_t length = std::max<std::size_t>(1, Utf8SequenceLength(where, end));
    span = Span(where, where + length);
  } else if (failure.at_previous_token_end && if_then_else == nullptr) {
    const char* after = PreviousTokenEnd(item_begin, where);
    span = Span(after, after);
  } else {
    span = Span(where, where + TokenLength(where, end));
  }

  DiagnosticBuilder builder = diagnostics_.Emit(span, id, argument);
  if (ClosesBlock(id) && !open_braces_.empty()) {
    builder.Note(Span(open_braces_.back(), open_braces_.back() + 1), DiagnosticId::MatchingOpenBrace);
  }
}

void ModuleBuilder::ReportUnrecovered(const SyntaxFailure& failure) {
  ReportSyntaxFailure(failure, failure.where);
  module_.syntax_gaps.push_back({Span(failure.where, text_.data() + text_.size()), /*top_level=*/true});
}

void ModuleBuilder::CheckUtf8(const char* begin, const char* end) {
  const char* invalid = FindInvalidUtf8(begin, end);
  if (invalid == end || Offset(invalid) == last_error_offset_) return;
  last_error_offset_ = Offset(invalid);
  diagnostics_.Emit(Span(invalid, invalid + 1), DiagnosticId::InvalidUtf8, static_cast<unsigned char>(*invalid));
}

ast::Identifier ModuleBuilder::IdentifierAt(const char* begin) const {
  const char* end = text_.data() + text_.size();
  const char* p = begin;
  while (p < end && IsIdentifierChar(*p)) ++p;
  return {std::string(begin, p), Span(begin, p)};
}

std::string ModuleBuilder::StringAt(const char* string_begin, SourceSpan* span) const {
  std::string value;
  const char* p = string_begin + 1;
  while (*p != '"') {
    if (*p == '\\') ++p;
    value += *p++;
  }
  if (span != nullptr) *span = Span(string_begin, p + 1);
  return value;
}

ast::ExprId ModuleBuilder::AddExpr(ast::Expr expr) {
  module_.exprs.push_back(std::move(expr));
  auto id = ast::ExprId(static_cast<std::uint32_t>(module_.exprs.size() - 1));
  operands_.push_back(id);
  return id;
}

ast::ExprId ModuleBuilder::PopOperand() {
  ast::ExprId id = operands_.back();
  operands_.pop_back();
  return id;
}

// --- expressions ---

void ModuleBuilder::PushNumber(const char* begin, const char* end) {
  std::string lexeme(begin, end);
  ast::Expr expr;
  expr.kind = ast::ExprKind::Number;
  expr.span = Span(begin, end);
  expr.number = std::strtod(lexeme.c_str(), nullptr);
  if (std::isinf(expr.number)) {
    if (lexeme.size() > kMaxQuotedNumberLength) lexeme = lexeme.substr(0, kMaxQuotedNumberLength) + "...";
    diagnostics_.Emit(expr.span, DiagnosticId::NumberOutOfRange, lexeme);
  }
  AddExpr(std::move(expr));
}

void ModuleBuilder::PushName(const char* begin) {
  ast::Identifier name = IdentifierAt(begin);
  ast::Expr expr;
  expr.kind = ast::ExprKind::Name;
  expr.span = name.span;
  expr.name = std::move(name.text);
  AddExpr(std::move(expr));
}

void ModuleBuilder::BeginCall() { call_marks_.push_back(operands_.size()); }

void ModuleBuilder::EndCall(const char* close) {
  std::size_t mark = call_marks_.back();
  call_marks_.pop_back();
  std::vector<ast::ExprId> arguments(operands_.begin() + static_cast<std::ptrdiff_t>(mark), operands_.end());
  operands_.resize(mark);
  ast::Expr& callee = module_.exprs[operands_.back().value];
  callee.kind = ast::ExprKind::Call;
  callee.operands = ast::Operands(arguments);
  callee.span.end = Offset(close) + 1;
}

void ModuleBuilder::PushPrefixOperator(ast::UnaryOp op, const char* begin) {
  // Each prefix operator nests its operand one level deeper in the tree, which
  // later stages walk; a run of them counts against the same limit as parentheses.
  if (depth_ + (prefix_operators_.size() - unary_marks_.back()) >= kMaxNestingDepth) {
    throw SyntaxFailure{begin, DiagnosticId::NestingTooDeep, std::to_string(kMaxNestingDepth)};
  }
  prefix_operators_.push_back({op, Offset(begin)});
}

void ModuleBuilder::BeginUnary() { unary_marks_.push_back(prefix_operators_.size()); }

void ModuleBuilder::EndUnary() {
  std::size_t mark = unary_marks_.back();
  unary_marks_.pop_back();
  while (prefix_operators_.size() > mark) {
    PrefixOperator prefix = prefix_operators_.back();
    prefix_operators_.pop_back();
    ast::ExprId operand = PopOperand();
    ast::Expr expr;
    expr.kind = ast::ExprKind::Unary;
    expr.unary_op = prefix.op;
    expr.span = Span(prefix.begin, SpanOf(operand).end);
    expr.operands = {operand};
    AddExpr(std::move(expr));
  }
}

void ModuleBuilder::PushBinary(ast::BinaryOp op) {
  ast::ExprId rhs = PopOperand();
  ast::ExprId lhs = PopOperand();
  ast::Expr expr;
  expr.kind = ast::ExprKind::Binary;
  expr.binary_op = op;
  expr.span = Span(SpanOf(lhs).begin, SpanOf(rhs).end);
  expr.operands = {lhs, rhs};
  AddExpr(std::move(expr));
}

void ModuleBuilder::PushConditional() {
  ast::ExprId otherwise = PopOperand();
  ast::ExprId then = PopOperand();
  ast::ExprId condition = PopOperand();
  ast::Expr expr;
  expr.kind = ast::ExprKind::Conditional;
  expr.span = Span(SpanOf(condition).begin, SpanOf(otherwise).end);
  expr.operands = {condition, then, otherwise};
  AddExpr(std::move(expr));
}

void ModuleBuilder::PushIndex(const char* close) {
  ast::ExprId index = PopOperand();
  ast::ExprId base = PopOperand();
  ast::Expr expr;
  expr.kind = ast::ExprKind::Index;
  expr.span = Span(SpanOf(base).begin, Offset(close) + 1);
  expr.operands = {base, index};
  AddExpr(std::move(expr));
}

void ModuleBuilder::PushDdt(const char* ddt_word) {
  ast::ExprId base = PopOperand();
  ast::Expr expr;
  expr.kind = ast::ExprKind::Ddt;
  expr.span = Span(SpanOf(base).begin, Offset(ddt_word) + 3);
  expr.operands = {base};
  AddExpr(std::move(expr));
}

void ModuleBuilder::BeginReduction(const char* keyword) {
  reductions_.push_back({IdentifierAt(keyword).text, Offset(keyword), {}});
}

void ModuleBuilder::SetReductionIterator(const char* begin) { reductions_.back().iterator = IdentifierAt(begin); }

void ModuleBuilder::EndReduction(const char* close) {
  ast::ExprId body = PopOperand();
  ast::ExprId upper = PopOperand();
  ast::ExprId lower = PopOperand();
  PendingReduction reduction = std::move(reductions_.back());
  reductions_.pop_back();
  ast::Expr expr;
  expr.kind = ast::ExprKind::Reduction;
  expr.span = Span(reduction.begin, Offset(close) + 1);
  expr.name = std::move(reduction.name);
  expr.reduction = static_cast<std::uint32_t>(module_.reduction_iterators.size());
  module_.reduction_iterators.push_back(std::move(reduction.iterator));
  expr.operands = {lower, upper, body};
  AddExpr(std::move(expr));
}

// --- imports and functions ---

void ModuleBuilder::AddImport(const char* string_begin) {
  ast::Import import;
  import.path = StringAt(string_begin, &import.span);
  module_.imports.push_back(std::move(import));
}

void ModuleBuilder::SetFunctionName(const char* begin) {
  ast::Function function;
  function.name = IdentifierAt(begin);
  function.span = Span(Offset(pending_begin_), function.name.span.end);
  module_.functions.push_back(std::move(function));
}

void ModuleBuilder::AddFunctionParameter(const char* begin) {
  module_.functions.back().parameters.push_back(IdentifierAt(begin));
}

void ModuleBuilder::EndFunction(const char* semicolon) {
  ast::Function& function = module_.functions.back();
  function.body = PopOperand();
  function.span.end = Offset(semicolon) + 1;
}

// --- models and declarations ---

void ModuleBuilder::SetModelName(const char* begin) {
  ast::Model model;
  model.name = IdentifierAt(begin);
  model.span = Span(Offset(pending_begin_), model.name.span.end);
  module_.models.push_back(std::move(model));
}

void ModuleBuilder::SetModelDescription(const char* string_begin) {
  module_.models.back().description = StringAt(string_begin, nullptr);
}

void ModuleBuilder::EndModel(const char* close) { module_.models.back().span.end = Offset(close) + 1; }

void ModuleBuilder::SetDeclarationKind(ast::DeclKind kind, const char* begin) {
  declaration_kind_ = kind;
  declaration_kind_span_ = IdentifierAt(begin).span;
}

void ModuleBuilder::AddDeclaration(const char* name) {
  ast::Declaration declaration;
  declaration.kind = declaration_kind_;
  declaration.kind_span = declaration_kind_span_;
  declaration.name = IdentifierAt(name);
  declaration.span = declaration.name.span;
  module_.models.back().declarations.push_back(std::move(declaration));
}

void ModuleBuilder::SetDeclarationSize() { CurrentDeclaration().size = PopOperand(); }

void ModuleBuilder::AddAttribute(const char* name) {
  ast::Attribute attribute;
  attribute.name = IdentifierAt(name);
  attribute.span = attribute.name.span;
  CurrentDeclaration().attributes.push_back(std::move(attribute));
}

void ModuleBuilder::SetAttributeString(const char* string_begin) {
  ast::Attribute& attribute = CurrentDeclaration().attributes.back();
  SourceSpan string_span;
  attribute.is_string = true;
  attribute.string_value = StringAt(string_begin, &string_span);
  attribute.span.end = string_span.end;
}

void ModuleBuilder::SetAttributeExpression() {
  ast::Attribute& attribute = CurrentDeclaration().attributes.back();
  attribute.value = PopOperand();
  attribute.span.end = SpanOf(attribute.value).end;
}

void ModuleBuilder::SetDeclarationValue() { CurrentDeclaration().value = PopOperand(); }

void ModuleBuilder::SetDeclarationDescription(const char* string_begin) {
  CurrentDeclaration().description = StringAt(string_begin, nullptr);
}

void ModuleBuilder::EndDeclarator(const char* begin, const char* end) {
  CurrentDeclaration().span = Span(begin, PreviousTokenEnd(begin, end));
}

// --- equations ---

void ModuleBuilder::AddEquationBlock(const char* keyword) {
  module_.models.back().equation_blocks.push_back(IdentifierAt(keyword).span);
}

std::vector<ast::EquationId>& ModuleBuilder::CurrentEquationList() {
  return open_blocks_.empty() ? module_.models.back().equations : module_.equations[open_blocks_.back()].body;
}

void ModuleBuilder::SetTargetName(const char* begin) {
  target_ = ast::EquationTarget{};
  target_.name = IdentifierAt(begin);
  target_.span = target_.name.span;
}

void ModuleBuilder::SetTargetIndex(const char* close) {
  target_.index = PopOperand();
  target_.span.end = Offset(close) + 1;
}

void ModuleBuilder::SetTargetSuffix(ast::TargetSuffix suffix, const char* word_end) {
  target_.suffix = suffix;
  target_.span.end = Offset(word_end);
}

void ModuleBuilder::AddAssignment(const char* semicolon) {
  ast::Equation equation;
  equation.kind = ast::EquationKind::Assign;
  equation.target = target_;
  equation.rhs = PopOperand();
  equation.span = Span(target_.span.begin, Offset(semicolon) + 1);
  auto id = static_cast<ast::EquationId>(module_.equations.size());
  module_.equations.push_back(std::move(equation));
  CurrentEquationList().push_back(id);
}

void ModuleBuilder::SetLoopVariable(const char* begin) { loop_variable_ = IdentifierAt(begin); }

void ModuleBuilder::OpenLoopBody() {
  ast::Equation loop;
  loop.kind = ast::EquationKind::For;
  loop.iterator = loop_variable_;
  loop.upper = PopOperand();
  loop.lower = PopOperand();
  loop.span = Span(block_begins_.back(), SpanOf(loop.upper).end);
  auto id = static_cast<ast::EquationId>(module_.equations.size());
  module_.equations.push_back(std::move(loop));
  CurrentEquationList().push_back(id);
  open_blocks_.push_back(id);
}

void ModuleBuilder::CloseBlock(const char* close) {
  module_.equations[open_blocks_.back()].span.end = Offset(close) + 1;
  open_blocks_.pop_back();
  block_begins_.pop_back();
}

void ModuleBuilder::OpenWhenBody() {
  ast::Equation when;
  when.kind = ast::EquationKind::When;
  when.condition = PopOperand();
  when.span = Span(block_begins_.back(), SpanOf(when.condition).end);
  auto id = static_cast<ast::EquationId>(module_.equations.size());
  module_.equations.push_back(std::move(when));
  CurrentEquationList().push_back(id);
  open_blocks_.push_back(id);
}

void ModuleBuilder::AddReinit(const char* semicolon) {
  ast::Equation reinit;
  reinit.kind = ast::EquationKind::Reinit;
  reinit.target = target_;
  reinit.rhs = PopOperand();
  reinit.span = Span(statement_begin_, Offset(semicolon) + 1);
  auto id = static_cast<ast::EquationId>(module_.equations.size());
  module_.equations.push_back(std::move(reinit));
  CurrentEquationList().push_back(id);
}

void ModuleBuilder::SetTerminateReason(const char* string_begin) {
  terminate_reason_ = StringAt(string_begin, &terminate_reason_span_);
}

void ModuleBuilder::AddTerminate(const char* semicolon) {
  ast::Equation terminate;
  terminate.kind = ast::EquationKind::Terminate;
  terminate.reason = std::move(terminate_reason_);
  terminate.reason_span = terminate_reason_span_;
  terminate.span = Span(statement_begin_, Offset(semicolon) + 1);
  auto id = static_cast<ast::EquationId>(module_.equations.size());
  module_.equations.push_back(std::move(terminate));
  CurrentEquationList().push_back(id);
}

// --- applications ---

std::vector<ast::Setting>& ModuleBuilder::CurrentSettings() {
  if (setting_target_ == SettingTarget::System) return module_.systems.back().settings;
  if (setting_target_ == SettingTarget::SystemMember) return module_.systems.back().members.back().settings;
  ast::Application& application = module_.applications.back();
  switch (setting_target_) {
    case SettingTarget::Integrator: return application.integrators.back().properties;
    case SettingTarget::Component: return application.components.back().settings;
    case SettingTarget::Application:
    case SettingTarget::System:
    case SettingTarget::SystemMember: break;
  }
  return application.settings;
}

void ModuleBuilder::SetApplicationName(const char* begin) {
  ast::Application application;
  application.name = IdentifierAt(begin);
  application.span = Span(Offset(pending_begin_), application.name.span.end);
  module_.applications.push_back(std::move(application));
  setting_target_ = SettingTarget::Application;
}

void ModuleBuilder::EndApplication(const char* close) { module_.applications.back().span.end = Offset(close) + 1; }

template <typename Block>
void ModuleBuilder::OpenSettingBlock(std::vector<Block>& blocks, ast::Identifier Block::*name, const char* begin,
                                     SettingTarget target) {
  Block block;
  block.*name = IdentifierAt(begin);
  block.span = Span(Offset(pending_begin_), (block.*name).span.end);
  blocks.push_back(std::move(block));
  setting_target_ = target;
}

void ModuleBuilder::SetIntegratorName(const char* begin) {
  OpenSettingBlock(module_.applications.back().integrators, &ast::Integrator::algorithm, begin,
                   SettingTarget::Integrator);
}

void ModuleBuilder::SetComponentName(const char* begin) {
  OpenSettingBlock(module_.applications.back().components, &ast::Component::name, begin, SettingTarget::Component);
}

void ModuleBuilder::SetComponentModel(const char* begin) {
  module_.applications.back().components.back().model = IdentifierAt(begin);
}

void ModuleBuilder::EndSettingBlock(const char* close) {
  ast::Application& application = module_.applications.back();
  std::uint32_t end = Offset(close) + 1;
  if (setting_target_ == SettingTarget::Integrator) application.integrators.back().span.end = end;
  if (setting_target_ == SettingTarget::Component) application.components.back().span.end = end;
  setting_target_ = SettingTarget::Application;
}

void ModuleBuilder::SetSettingName(const char* begin) {
  setting_ = ast::Setting{};
  setting_.name = IdentifierAt(begin);
}

void ModuleBuilder::SetSettingIndex() { setting_.index = PopOperand(); }

void ModuleBuilder::AddSetting(const char* semicolon) {
  setting_.value = PopOperand();
  setting_.span = Span(setting_.name.span.begin, Offset(semicolon) + 1);
  CurrentSettings().push_back(setting_);
}

void ModuleBuilder::SetEndpointComponent(const char* begin) {
  endpoint_ = ast::Endpoint{};
  endpoint_.component = IdentifierAt(begin);
  endpoint_.span = endpoint_.component.span;
}

void ModuleBuilder::SetEndpointMember(const char* begin) {
  endpoint_.member = IdentifierAt(begin);
  endpoint_.span.end = endpoint_.member.span.end;
}

void ModuleBuilder::SetEndpointIndex(const char* close) {
  endpoint_.index = PopOperand();
  endpoint_.span.end = Offset(close) + 1;
}

void ModuleBuilder::EndEndpoint(bool source) { (source ? connect_.from : connect_.to) = endpoint_; }

void ModuleBuilder::AddConnect(const char* semicolon) {
  connect_.span = Span(Offset(pending_begin_), Offset(semicolon) + 1);
  module_.applications.back().connects.push_back(connect_);
}

// --- systems ---

void ModuleBuilder::SetSystemName(const char* begin) {
  ast::System system;
  system.name = IdentifierAt(begin);
  system.span = Span(Offset(pending_begin_), system.name.span.end);
  module_.systems.push_back(std::move(system));
  setting_target_ = SettingTarget::System;
}

void ModuleBuilder::EndSystem(const char* close) { module_.systems.back().span.end = Offset(close) + 1; }

void ModuleBuilder::SetSystemMemberName(const char* begin) {
  ast::SystemMember member;
  member.name = IdentifierAt(begin);
  member.span = Span(Offset(pending_begin_), member.name.span.end);
  module_.systems.back().members.push_back(std::move(member));
  setting_target_ = SettingTarget::SystemMember;
}

void ModuleBuilder::SetSystemMemberApplication(const char* begin) {
  module_.systems.back().members.back().application = IdentifierAt(begin);
}

void ModuleBuilder::EndSystemMember(const char* end) {
  module_.systems.back().members.back().span.end = Offset(end) + 1;
  setting_target_ = SettingTarget::System;
}

void ModuleBuilder::BeginSystemEndpoint(const char* begin) {
  system_endpoint_ = ast::SystemEndpoint{};
  system_endpoint_.path.push_back(IdentifierAt(begin));
  system_endpoint_.span = system_endpoint_.path.back().span;
}

void ModuleBuilder::AddSystemEndpointPart(const char* begin) {
  system_endpoint_.path.push_back(IdentifierAt(begin));
  system_endpoint_.span.end = system_endpoint_.path.back().span.end;
}

void ModuleBuilder::SetSystemEndpointIndex(const char* close) {
  system_endpoint_.index = PopOperand();
  system_endpoint_.span.end = Offset(close) + 1;
}

void ModuleBuilder::EndSystemEndpoint(bool source) {
  (source ? system_connect_.from : system_connect_.to) = std::move(system_endpoint_);
}

void ModuleBuilder::AddSystemConnect(const char* semicolon) {
  system_connect_.span = Span(Offset(pending_begin_), Offset(semicolon) + 1);
  module_.systems.back().connects.push_back(system_connect_);
}

}  // namespace cdpm::parse
