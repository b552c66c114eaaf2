#include "compiler/sema/expr_lowering.h"

#include <cmath>
#include <cstring>
#include <numbers>

#include "compiler/sema/limits.h"
#include "compiler/sema/suggest.h"

namespace cdpm::sema {
namespace {

using ir::Op;

Op BinaryOpOf(ast::BinaryOp op) {
  switch (op) {
    case ast::BinaryOp::Add: return Op::Add;
    case ast::BinaryOp::Sub: return Op::Sub;
    case ast::BinaryOp::Mul: return Op::Mul;
    case ast::BinaryOp::Div: return Op::Div;
    case ast::BinaryOp::Pow: return Op::Pow;
    case ast::BinaryOp::Less: return Op::Less;
    case ast::BinaryOp::LessEqual: return Op::LessEqual;
    case ast::BinaryOp::Greater: return Op::Greater;
    case ast::BinaryOp::GreaterEqual: return Op::GreaterEqual;
    case ast::BinaryOp::Equal: return Op::Equal;
    case ast::BinaryOp::NotEqual: return Op::NotEqual;
    case ast::BinaryOp::And: return Op::And;
    case ast::BinaryOp::Or: return Op::Or;
  }
  return Op::Add;
}

bool IsLogic(ast::BinaryOp op) { return op == ast::BinaryOp::And || op == ast::BinaryOp::Or; }
bool IsComparison(ast::BinaryOp op) { return IsTruthValued(BinaryOpOf(op)) && !IsLogic(op); }

std::string_view ContextUse(Context context) {
  switch (context) {
    case Context::Const: return "a const value";
    case Context::CompileTime: return "an array size, loop bound or index";
    case Context::Start: return "a default, start value or attribute";
    case Context::Equation: return "an equation";
    case Context::Setting: return "an application setting";
  }
  return "an expression";
}

// Depth guard for the recursive lowering; the counter unwinds with the stack.
class DepthScope {
 public:
  explicit DepthScope(int& depth) : depth_(depth) { ++depth_; }
  ~DepthScope() { --depth_; }
  DepthScope(const DepthScope&) = delete;
  DepthScope& operator=(const DepthScope&) = delete;

 private:
  int& depth_;
};

std::string FormatNumber(double value) { return fmt::format("{}", value); }

std::size_t OperandCount(ast::ExprKind kind) {
  switch (kind) {
    case ast::ExprKind::Number:
    case ast::ExprKind::Name: return 0;
    case ast::ExprKind::Unary:
    case ast::ExprKind::Ddt: return 1;
    case ast::ExprKind::Binary:
    case ast::ExprKind::Index: return 2;
    case ast::ExprKind::Conditional:
    case ast::ExprKind::Reduction: return 3;
    case ast::ExprKind::Call: return SIZE_MAX;
  }
  return 0;
}

// After a syntax error the parser keeps what it could; a node missing an
// operand is skipped quietly, since its error is already reported.
bool WellFormed(const ast::Module& module, const ast::Expr& expr) {
  std::size_t expected = OperandCount(expr.kind);
  if (expected != SIZE_MAX && expr.operands.size() != expected) return false;
  for (ast::ExprId operand : expr.operands) {
    if (!module.Has(operand)) return false;
  }
  return true;
}

}  // namespace

ExprLowering::ExprLowering(ir::ExprGraph& graph, GlobalScope& globals, DiagnosticEngine& diagnostics,
                           ModelScope* model, std::int64_t node_budget)
    : graph_(graph), globals_(globals), diagnostics_(diagnostics), model_(model), node_budget_(node_budget) {}

Value ExprLowering::Lower(const ast::Module& module, ast::ExprId expr, Context context) {
  if (expr == ast::kNoExpr || !module.Has(expr)) return Error();
  DepthScope depth(depth_);
  const ast::Expr& node = module.expr(expr);
  if (depth_ > kMaxNestingDepth) {
    if (!depth_reported_) diagnostics_.Emit(node.span, DiagnosticId::ExpressionTooDeep, kMaxNestingDepth);
    depth_reported_ = true;
    return Error();
  }
  if (!ChargeBudget(node.span)) return Error();
  return LowerNode(module, node, context);
}

Value ExprLowering::LowerNumber(const ast::Module& module, ast::ExprId expr, Context context) {
  Value value = Lower(module, expr, context);
  if (!RequireNumber(value, module.Has(expr) ? module.expr(expr).span : SourceSpan{})) return Error();
  return value;
}

bool ExprLowering::ChargeBudget(SourceSpan span) {
  if (budget_exceeded_) return false;
  if (++lowered_nodes_ <= node_budget_) return true;
  budget_exceeded_ = true;
  if (!model_ && !frames_.empty()) {  // checking a function body: blame the function, not a node deep inside
    const ast::Identifier& function = frames_.front().function->function->name;
    diagnostics_.Emit(function.span, DiagnosticId::FunctionExpansionLimit, function.text, node_budget_);
  } else {
    diagnostics_.Emit(span, DiagnosticId::ExpansionLimit, node_budget_);
  }
  return false;
}

Value ExprLowering::LowerNode(const ast::Module& module, const ast::Expr& expr, Context context) {
  if (!WellFormed(module, expr)) return Error();
  switch (expr.kind) {
    case ast::ExprKind::Number: return Number(graph_.Constant(expr.number));
    case ast::ExprKind::Name: return LowerName(module, expr, context);
    case ast::ExprKind::Unary: return LowerUnary(module, expr, context);
    case ast::ExprKind::Binary: return LowerBinary(module, expr, context);
    case ast::ExprKind::Conditional: return LowerConditional(module, expr, context);
    case ast::ExprKind::Call: return LowerCall(module, expr, context);
    case ast::ExprKind::Index: return LowerIndex(module, expr, context);
    case ast::ExprKind::Ddt: return LowerDdt(module, expr, context);
    case ast::ExprKind::Reduction: return LowerReduction(module, expr, context);
  }
  return Error();
}

bool ExprLowering::RequireNumber(const Value& value, SourceSpan span) {
  if (value.type == ValueType::Truth) diagnostics_.Emit(span, DiagnosticId::TruthAsNumber);
  return value.type == ValueType::Number;
}

bool ExprLowering::RequireTruth(const Value& value, SourceSpan span) {
  if (value.type == ValueType::Number) diagnostics_.Emit(span, DiagnosticId::NumberAsCondition);
  return value.type == ValueType::Truth;
}

const ExprLowering::LoopVariable* ExprLowering::FindLoopVariable(std::string_view name) const {
  std::size_t base = frames_.empty() ? 0 : frames_.back().loop_base;
  for (std::size_t i = loop_variables_.size(); i > base; --i) {
    if (loop_variables_[i - 1].name == name) return &loop_variables_[i - 1];
  }
  return nullptr;
}

std::vector<std::string> ExprLowering::VisibleNames() const {
  std::vector<std::string> names{"pi"};
  std::size_t base = frames_.empty() ? 0 : frames_.back().loop_base;
  for (std::size_t i = base; i < loop_variables_.size(); ++i) names.emplace_back(loop_variables_[i].name);
  if (const Frame* frame = CurrentFrame()) {
    for (const ast::Identifier& parameter : frame->function->function->parameters) names.push_back(parameter.text);
    return names;
  }
  names.emplace_back("time");
  if (model_) {
    std::vector<std::string> declared = model_->Names();
    names.insert(names.end(), declared.begin(), declared.end());
  }
  return names;
}

Value ExprLowering::LowerName(const ast::Module& module, const ast::Expr& expr, Context context) {
  (void)module;
  if (const LoopVariable* loop = FindLoopVariable(expr.name)) return Number(graph_.Constant(double(loop->value)));
  if (expr.name == "pi") return Number(graph_.Constant(std::numbers::pi));
  if (const Frame* frame = CurrentFrame()) {
    const auto& parameters = frame->function->function->parameters;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      if (parameters[i].text == expr.name) return frame->arguments[i];
    }
    diagnostics_.Emit(expr.span, DiagnosticId::UnknownVariableInFunction, expr.name,
                      frame->function->function->name.text, SuggestionSuffix(expr.name, VisibleNames()));
    return Error();
  }
  if (expr.name == "time") {
    if (context == Context::Equation) return Number(graph_.Time());
    diagnostics_.Emit(expr.span, DiagnosticId::TimeNotAllowed, ContextUse(context));
    return Error();
  }
  Symbol* symbol = model_ ? model_->Find(expr.name) : nullptr;
  if (!symbol) {
    diagnostics_.Emit(expr.span, DiagnosticId::UnknownVariable, expr.name, SuggestionSuffix(expr.name, VisibleNames()));
    return Error();
  }
  if (symbol->size_failed) return Error();
  if (symbol->is_array) {
    diagnostics_.Emit(expr.span, DiagnosticId::ArrayNeedsIndex, expr.name, symbol->size)
        .Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, expr.name);
    return Error();
  }
  return LowerSymbolElement(ElementRef{symbol, 0}, expr.span, context);
}

std::optional<double> ExprLowering::ConstValue(Symbol& symbol) {
  switch (symbol.const_state) {
    case ConstState::Done: return symbol.const_value;
    case ConstState::Failed: return std::nullopt;
    case ConstState::Evaluating:
      diagnostics_.Emit(symbol.declaration->name.span, DiagnosticId::ConstCycle, ConstCycleText(symbol));
      symbol.const_state = ConstState::Failed;
      return std::nullopt;
    case ConstState::Pending: break;
  }
  if (symbol.declaration->value == ast::kNoExpr) {
    symbol.const_state = ConstState::Failed;  // reported with the declaration
    return std::nullopt;
  }
  symbol.const_state = ConstState::Evaluating;
  evaluating_consts_.push_back(&symbol);
  std::vector<LoopVariable> outer_loops;  // a const's value sees no loop variables
  outer_loops.swap(loop_variables_);
  Value value = LowerNumber(*model_->module, symbol.declaration->value, Context::Const);
  outer_loops.swap(loop_variables_);
  evaluating_consts_.pop_back();
  if (symbol.const_state == ConstState::Failed || !value.ok()) {
    symbol.const_state = ConstState::Failed;
    return std::nullopt;
  }
  symbol.const_value = graph_.node(value.id).value;
  symbol.const_state = ConstState::Done;
  return symbol.const_value;
}

std::string ExprLowering::ConstCycleText(const Symbol& repeated) const {
  std::string text;
  bool in_cycle = false;
  for (const Symbol* symbol : evaluating_consts_) {
    in_cycle = in_cycle || symbol == &repeated;
    if (in_cycle) text += symbol->name() + " -> ";
  }
  return text + repeated.name();
}

Value ExprLowering::LowerSymbolElement(const ElementRef& ref, SourceSpan span, Context context) {
  Symbol& symbol = *ref.symbol;
  std::uint32_t index = symbol.first + static_cast<std::uint32_t>(ref.element);
  if (symbol.kind == ast::DeclKind::Const) {
    std::optional<double> value = ConstValue(symbol);
    return value ? Number(graph_.Constant(*value)) : Error();
  }
  bool allowed = context == Context::Equation || (context == Context::Start && symbol.kind == ast::DeclKind::Parameter);
  if (!allowed) {
    DiagnosticId id = context == Context::Const         ? DiagnosticId::NotAllowedInConst
                      : context == Context::CompileTime ? DiagnosticId::NotCompileTime
                                                        : DiagnosticId::NotAllowedInStart;
    diagnostics_.Emit(span, id, symbol.name(), DeclKindWithArticle(symbol.kind))
        .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
    return Error();
  }
  switch (symbol.kind) {
    case ast::DeclKind::Parameter: return Number(graph_.Leaf(Op::Parameter, index));
    case ast::DeclKind::Input:
    case ast::DeclKind::Discrete: return Number(graph_.Leaf(Op::Input, index));
    case ast::DeclKind::State: return Number(graph_.Leaf(Op::State, index));
    case ast::DeclKind::Algebraic: return Number(graph_.Leaf(Op::Algebraic, index));
    case ast::DeclKind::Output:
    case ast::DeclKind::Var: return Number(graph_.Leaf(Op::Defined, index));
    case ast::DeclKind::Const: break;
  }
  return Error();
}

std::optional<ElementRef> ExprLowering::ResolveElement(const ast::Module& module, const ast::Identifier& name,
                                                       ast::ExprId index, SourceSpan whole) {
  Symbol* symbol = model_ ? model_->Find(name.text) : nullptr;
  if (!symbol) {
    diagnostics_.Emit(name.span, DiagnosticId::UnknownVariable, name.text, SuggestionSuffix(name.text, VisibleNames()));
    return std::nullopt;
  }
  if (symbol->size_failed) return std::nullopt;
  if (index == ast::kNoExpr) {
    if (!symbol->is_array) return ElementRef{symbol, 0};
    diagnostics_.Emit(whole, DiagnosticId::ArrayNeedsIndex, name.text, symbol->size)
        .Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name.text);
    return std::nullopt;
  }
  if (!symbol->is_array) {
    diagnostics_.Emit(whole, DiagnosticId::NotAnArray, name.text, DeclKindWithArticle(symbol->kind))
        .Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name.text);
    return std::nullopt;
  }
  std::optional<std::int64_t> element = CompileTimeInteger(module, index, "an index");
  if (!element) return std::nullopt;
  if (*element < 0 || *element >= symbol->size) {
    diagnostics_.Emit(module.expr(index).span, DiagnosticId::IndexOutOfRange, *element, name.text, symbol->size,
                      symbol->size - 1)
        .Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name.text);
    return std::nullopt;
  }
  return ElementRef{symbol, *element};
}

Value ExprLowering::LowerIndex(const ast::Module& module, const ast::Expr& expr, Context context) {
  const ast::Expr& base = module.expr(expr.operands[0]);
  if (base.kind != ast::ExprKind::Name) {
    diagnostics_.Emit(base.span, DiagnosticId::IndexNeedsArrayName);
    return Error();
  }
  if (CurrentFrame() || FindLoopVariable(base.name) || base.name == "pi" || base.name == "time") {
    Value scalar = LowerName(module, base, context);  // reports unknown names the usual way
    if (scalar.ok()) diagnostics_.Emit(expr.span, DiagnosticId::NotAnArray, base.name, "a scalar");
    return Error();
  }
  std::optional<ElementRef> ref = ResolveElement(module, ast::Identifier{base.name, base.span}, expr.operands[1], expr.span);
  if (!ref) return Error();
  return LowerSymbolElement(*ref, expr.span, context);
}

Value ExprLowering::LowerDdt(const ast::Module& module, const ast::Expr& expr, Context context) {
  const ast::Expr& base = module.expr(expr.operands[0]);
  ast::Identifier name;
  ast::ExprId index = ast::kNoExpr;
  if (base.kind == ast::ExprKind::Name) {
    name = {base.name, base.span};
  } else if (base.kind == ast::ExprKind::Index && module.expr(base.operands[0]).kind == ast::ExprKind::Name) {
    name = {module.expr(base.operands[0]).name, module.expr(base.operands[0]).span};
    index = base.operands[1];
  } else {
    diagnostics_.Emit(base.span, DiagnosticId::DdtNeedsState);
    return Error();
  }
  if (CurrentFrame() || FindLoopVariable(name.text) || name.text == "time" || name.text == "pi") {
    Value scalar = Lower(module, expr.operands[0], context);
    if (scalar.ok()) diagnostics_.Emit(expr.span, DiagnosticId::DdtNeedsState);
    return Error();
  }
  std::optional<ElementRef> ref = ResolveElement(module, name, index, base.span);
  if (!ref) return Error();
  const Symbol& symbol = *ref->symbol;
  if (symbol.kind != ast::DeclKind::State) {
    diagnostics_.Emit(expr.span, DiagnosticId::DdtOfNonState, symbol.name(), DeclKindWithArticle(symbol.kind))
        .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
    return Error();
  }
  if (context != Context::Equation) {
    diagnostics_.Emit(expr.span, DiagnosticId::DdtOutsideEquation, ContextUse(context));
    return Error();
  }
  return Number(graph_.Leaf(Op::Derivative, symbol.first + static_cast<std::uint32_t>(ref->element)));
}

Value ExprLowering::LowerUnary(const ast::Module& module, const ast::Expr& expr, Context context) {
  Value operand = Lower(module, expr.operands[0], context);
  if (!operand.ok()) return Error();
  SourceSpan span = module.expr(expr.operands[0]).span;
  switch (expr.unary_op) {
    case ast::UnaryOp::Plus: return RequireNumber(operand, span) ? operand : Error();
    case ast::UnaryOp::Negate:
      return RequireNumber(operand, span) ? Number(graph_.Make(Op::Neg, operand.id)) : Error();
    case ast::UnaryOp::Not: return RequireTruth(operand, span) ? Truth(graph_.Make(Op::Not, operand.id)) : Error();
  }
  return Error();
}

// Left-associative chains (`a + b + c + ...`) are walked down their left
// spine without recursion, so a sum of a million terms needs no deep stack.
Value ExprLowering::LowerBinary(const ast::Module& module, const ast::Expr& expr, Context context) {
  std::vector<const ast::Expr*> spine{&expr};
  for (;;) {
    const ast::Expr& left = module.expr(spine.back()->operands[0]);
    if (left.kind != ast::ExprKind::Binary || !WellFormed(module, left)) break;
    if (!ChargeBudget(left.span)) return Error();
    spine.push_back(&left);
  }
  Value accumulated = Lower(module, spine.back()->operands[0], context);
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
    Value right = Lower(module, (*it)->operands[1], context);
    accumulated = CombineBinary(module, **it, accumulated, right);
  }
  return accumulated;
}

Value ExprLowering::CombineBinary(const ast::Module& module, const ast::Expr& expr, const Value& left,
                                  const Value& right) {
  if (!left.ok() || !right.ok()) return Error();
  SourceSpan left_span = module.expr(expr.operands[0]).span;
  SourceSpan right_span = module.expr(expr.operands[1]).span;
  Op op = BinaryOpOf(expr.binary_op);
  if (IsLogic(expr.binary_op)) {
    bool ok = RequireTruth(left, left_span);
    ok = RequireTruth(right, right_span) && ok;
    return ok ? Truth(graph_.Make(op, left.id, right.id)) : Error();
  }
  bool ok = RequireNumber(left, left_span);
  ok = RequireNumber(right, right_span) && ok;
  if (!ok) return Error();
  ir::ExprId id = graph_.Make(op, left.id, right.id);
  return IsComparison(expr.binary_op) ? Truth(id) : Number(id);
}

Value ExprLowering::LowerConditional(const ast::Module& module, const ast::Expr& expr, Context context) {
  Value condition = Lower(module, expr.operands[0], context);
  Value if_true = Lower(module, expr.operands[1], context);
  Value if_false = Lower(module, expr.operands[2], context);
  if (!condition.ok() || !if_true.ok() || !if_false.ok()) return Error();
  bool ok = RequireTruth(condition, module.expr(expr.operands[0]).span);
  ok = RequireNumber(if_true, module.expr(expr.operands[1]).span) && ok;
  ok = RequireNumber(if_false, module.expr(expr.operands[2]).span) && ok;
  return ok ? Number(graph_.Make(Op::Select, condition.id, if_true.id, if_false.id)) : Error();
}

Value ExprLowering::LowerCall(const ast::Module& module, const ast::Expr& expr, Context context) {
  if (expr.name == kPreName) return LowerPre(module, expr, context);
  if (expr.name == OpName(Op::NoEvent)) return LowerNoEvent(module, expr, context);
  const FunctionEntry* function = globals_.functions().Find(expr.name);
  std::optional<Builtin> builtin = function ? std::nullopt : FindBuiltin(expr.name);
  if (!function && !builtin) {
    std::vector<std::string> candidates = globals_.functions().Names();
    std::vector<std::string> builtins = BuiltinNames();
    candidates.insert(candidates.end(), builtins.begin(), builtins.end());
    diagnostics_.Emit(expr.span, DiagnosticId::UnknownFunction, expr.name, SuggestionSuffix(expr.name, candidates));
  }
  std::vector<Value> arguments;
  arguments.reserve(expr.operands.size());
  bool ok = function || builtin;
  for (ast::ExprId operand : expr.operands) {
    Value argument = LowerNumber(module, operand, context);
    ok = ok && argument.ok();
    arguments.push_back(argument);
  }
  if (!ok) return Error();
  return function ? LowerFunctionCall(*function, expr, std::move(arguments))
                  : LowerBuiltinCall(*builtin, expr, arguments);
}

// pre(y) is y: every reader of a value at an event reads the value before it
// (docs/language.md "Events"), so only the argument is checked here.
Value ExprLowering::LowerPre(const ast::Module& module, const ast::Expr& expr, Context context) {
  if (expr.operands.size() != 1) {
    diagnostics_.Emit(expr.span, DiagnosticId::WrongArgumentCount, kPreName, "1", expr.operands.size());
    return Error();
  }
  const ast::Expr& argument = module.expr(expr.operands[0]);
  const bool indexed = argument.kind == ast::ExprKind::Index && module.Has(argument.operands[0]) &&
                       module.expr(argument.operands[0]).kind == ast::ExprKind::Name;
  if (argument.kind != ast::ExprKind::Name && !indexed) {
    diagnostics_.Emit(argument.span, DiagnosticId::PreNeedsVariable);
    return Error();
  }
  const std::string& name = indexed ? module.expr(argument.operands[0]).name : argument.name;
  if (CurrentFrame()) {
    diagnostics_.Emit(expr.span, DiagnosticId::PreInFunction);
    return Error();
  }
  std::string_view what;
  const Symbol* symbol = nullptr;
  if (FindLoopVariable(name)) {
    what = "a loop variable";
  } else if (name == "time") {
    what = "the independent variable";
  } else if (name == "pi") {
    what = "a constant";
  } else if ((symbol = model_ ? model_->Find(name) : nullptr) &&
             (symbol->kind == ast::DeclKind::Parameter || symbol->kind == ast::DeclKind::Const)) {
    what = DeclKindWithArticle(symbol->kind);
  }
  if (!what.empty()) {
    auto builder = diagnostics_.Emit(expr.span, DiagnosticId::PreOfUnchanging, name, what);
    if (symbol) builder.Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name);
    return Error();
  }
  return Lower(module, expr.operands[0], context);  // unknown names and contexts report as usual
}

// noEvent(e) keeps e's type, so that it wraps a relation as well as a number.
Value ExprLowering::LowerNoEvent(const ast::Module& module, const ast::Expr& expr, Context context) {
  if (expr.operands.size() != 1) {
    diagnostics_.Emit(expr.span, DiagnosticId::WrongArgumentCount, OpName(Op::NoEvent), "1", expr.operands.size());
    return Error();
  }
  Value operand = Lower(module, expr.operands[0], context);
  if (!operand.ok()) return Error();
  return {graph_.Make(Op::NoEvent, operand.id), operand.type};
}

Value ExprLowering::LowerBuiltinCall(const Builtin& builtin, const ast::Expr& expr, const std::vector<Value>& arguments) {
  int count = static_cast<int>(arguments.size());
  if (count < builtin.min_arguments || (builtin.max_arguments >= 0 && count > builtin.max_arguments)) {
    std::string expected = builtin.max_arguments < 0 ? fmt::format("at least {}", builtin.min_arguments)
                                                     : std::to_string(builtin.min_arguments);
    diagnostics_.Emit(expr.span, DiagnosticId::WrongArgumentCount, builtin.name, expected, count);
    return Error();
  }
  if (builtin.max_arguments < 0) {  // min and max of many: a balanced tree of binary operations
    std::vector<ir::ExprId> terms;
    terms.reserve(arguments.size());
    for (const Value& argument : arguments) terms.push_back(argument.id);
    return Number(graph_.Balanced(builtin.op, terms));
  }
  return Number(graph_.Make(builtin.op, arguments[0].id, count > 1 ? arguments[1].id : ir::kNoExpr));
}

Value ExprLowering::LowerFunctionCall(const FunctionEntry& function, const ast::Expr& expr, std::vector<Value> arguments) {
  const ast::Function& definition = *function.function;
  if (arguments.size() != definition.parameters.size()) {
    diagnostics_.Emit(expr.span, DiagnosticId::WrongArgumentCount, definition.name.text,
                      std::to_string(definition.parameters.size()), arguments.size())
        .Note(definition.name.span, DiagnosticId::NoteFunctionDefined, definition.name.text);
    return Error();
  }
  if (!function.usable) return Error();  // its body's errors are already reported
  std::string key(sizeof(std::uint32_t) * (arguments.size() + 1), '\0');
  std::uint32_t function_index = static_cast<std::uint32_t>(globals_.FunctionIndex(&function));
  std::memcpy(key.data(), &function_index, sizeof function_index);
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::memcpy(key.data() + sizeof(std::uint32_t) * (i + 1), &arguments[i].id, sizeof(std::uint32_t));
  }
  if (auto it = inlined_calls_.find(key); it != inlined_calls_.end()) return Number(it->second);
  PushFunctionFrame(function, std::move(arguments));
  Value result = Lower(*function.module, definition.body, Context::Equation);
  PopFunctionFrame();
  if (!result.ok()) return Error();
  if (result.type == ValueType::Truth) {
    diagnostics_.Emit(definition.name.span, DiagnosticId::FunctionReturnsTruth, definition.name.text);
    return Error();
  }
  inlined_calls_.emplace(std::move(key), result.id);
  return result;
}

void ExprLowering::PushFunctionFrame(const FunctionEntry& function, std::vector<Value> arguments) {
  frames_.push_back({&function, std::move(arguments), loop_variables_.size()});
}

void ExprLowering::PopFunctionFrame() { frames_.pop_back(); }

bool ExprLowering::PushLoopVariable(std::string_view name, SourceSpan span, std::int64_t value) {
  SourceSpan shadowed;
  if (const LoopVariable* loop = FindLoopVariable(name)) {
    shadowed = loop->span;
  } else if (const Frame* frame = CurrentFrame()) {
    for (const ast::Identifier& parameter : frame->function->function->parameters) {
      if (parameter.text == name) shadowed = parameter.span;
    }
  } else if (const Symbol* symbol = model_ ? model_->Find(name) : nullptr) {
    shadowed = symbol->declaration->name.span;
  }
  if (shadowed.valid() || name == "time" || name == "pi") {
    auto builder = diagnostics_.Emit(span, DiagnosticId::LoopVariableShadows, name);
    if (shadowed.valid()) builder.Note(shadowed, DiagnosticId::NoteDeclaredHere, name);
    return false;
  }
  loop_variables_.push_back({name, span, value});
  return true;
}

std::optional<std::int64_t> ExprLowering::CompileTimeInteger(const ast::Module& module, ast::ExprId expr,
                                                              std::string_view what) {
  Value value = LowerNumber(module, expr, Context::CompileTime);
  if (!value.ok()) return std::nullopt;
  SourceSpan span = module.expr(expr).span;
  if (!graph_.IsConstant(value.id)) {
    diagnostics_.Emit(span, DiagnosticId::NotCompileTimeValue, what);
    return std::nullopt;
  }
  double number = graph_.node(value.id).value;
  constexpr double kLargestExactInteger = 9007199254740992.0;  // 2^53
  if (!std::isfinite(number) || std::floor(number) != number || std::fabs(number) > kLargestExactInteger) {
    diagnostics_.Emit(span, DiagnosticId::NotAnInteger, what, FormatNumber(number));
    return std::nullopt;
  }
  return static_cast<std::int64_t>(number);
}

Value ExprLowering::LowerReduction(const ast::Module& module, const ast::Expr& expr, Context context) {
  std::optional<std::int64_t> lower = CompileTimeInteger(module, expr.operands[0], "a reduction bound");
  std::optional<std::int64_t> upper = CompileTimeInteger(module, expr.operands[1], "a reduction bound");
  if (!lower || !upper) return Error();
  if (*upper - *lower > node_budget_ - lowered_nodes_) {
    diagnostics_.Emit(expr.span, DiagnosticId::ExpansionLimit, node_budget_);
    budget_exceeded_ = true;
    return Error();
  }
  const ast::Identifier& iterator = module.reduction_iterator(expr);
  if (!PushLoopVariable(iterator.text, iterator.span, *lower)) return Error();
  std::vector<ir::ExprId> terms;
  terms.reserve(*upper > *lower ? static_cast<std::size_t>(*upper - *lower) : 0);
  bool ok = true;
  std::int64_t before = lowered_nodes_;
  for (std::int64_t i = *lower; i < *upper && ok; ++i) {
    SetLoopVariable(i);
    Value term = LowerNumber(module, expr.operands[2], context);
    ok = term.ok();
    terms.push_back(term.id);
    // Nested reductions multiply: refuse as soon as the first term shows the whole cannot fit.
    std::int64_t per_term = lowered_nodes_ - before;
    if (ok && i == *lower && per_term > 0 && (*upper - *lower) > (node_budget_ - before) / per_term) {
      diagnostics_.Emit(expr.span, DiagnosticId::ExpansionLimit, node_budget_);
      budget_exceeded_ = true;
      ok = false;
    }
  }
  PopLoopVariable();
  if (!ok) return Error();
  return Number(graph_.Balanced(expr.name == "prod" ? Op::Mul : Op::Add, terms));
}

}  // namespace cdpm::sema
