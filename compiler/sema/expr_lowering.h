#pragma once

// Lowers AST expressions into an ir::ExprGraph: resolves names, checks
// number/truth types, folds consts, inlines functions and expands reductions.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ir/expr_graph.h"
#include "compiler/sema/builtins.h"
#include "compiler/sema/global_scope.h"
#include "compiler/sema/model_scope.h"

namespace cdpm::sema {

// Where an expression appears decides which names it may use.
enum class Context : std::uint8_t {
  Const,        // a const's value: literals and consts
  CompileTime,  // sizes, loop bounds, indices: literals, consts, loop variables
  Start,        // defaults, start values, attributes: literals, consts, parameters
  Equation,     // everything in the model, and `time`
  Setting,      // application settings: literals only
};

enum class ValueType : std::uint8_t { Number, Truth, Error };

struct Value {
  ir::ExprId id = ir::kNoExpr;
  ValueType type = ValueType::Error;

  bool ok() const { return type != ValueType::Error; }
};

// The unknown a reference names: a symbol and, for arrays, an element.
struct ElementRef {
  Symbol* symbol = nullptr;
  std::int64_t element = 0;
};

class ExprLowering {
 public:
  // `model` may be null (function bodies, applications). `node_budget` bounds
  // the expression nodes lowered in all, counting inlined bodies and reduction terms.
  ExprLowering(ir::ExprGraph& graph, GlobalScope& globals, DiagnosticEngine& diagnostics, ModelScope* model,
               std::int64_t node_budget);

  Value Lower(const ast::Module& module, ast::ExprId expr, Context context);
  // A number, or an error value after reporting a truth value where a number belongs.
  Value LowerNumber(const ast::Module& module, ast::ExprId expr, Context context);
  // `what` names the use in messages: "array size", "loop bound", "index".
  std::optional<std::int64_t> CompileTimeInteger(const ast::Module& module, ast::ExprId expr, std::string_view what);
  std::optional<double> ConstValue(Symbol& symbol);

  // Resolves `name` or `name[index]` to one element, checking the index range.
  std::optional<ElementRef> ResolveElement(const ast::Module& module, const ast::Identifier& name, ast::ExprId index,
                                           SourceSpan whole);

  // Loop variables of `for` equations; false (after reporting) when `name` shadows another name.
  // `name` must outlive the loop (it is the AST's text).
  bool PushLoopVariable(std::string_view name, SourceSpan span, std::int64_t value);
  void SetLoopVariable(std::int64_t value) { loop_variables_.back().value = value; }
  void PopLoopVariable() { loop_variables_.pop_back(); }

  // Function bodies are lowered with only their parameters in scope.
  void PushFunctionFrame(const FunctionEntry& function, std::vector<Value> arguments);
  void PopFunctionFrame();

  bool budget_exceeded() const { return budget_exceeded_; }

 private:
  struct LoopVariable {
    std::string_view name;
    SourceSpan span;
    std::int64_t value;
  };
  struct Frame {
    const FunctionEntry* function;
    std::vector<Value> arguments;
    std::size_t loop_base;
  };

  Value LowerNode(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerName(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerSymbolElement(const ElementRef& ref, SourceSpan span, Context context);
  Value LowerIndex(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerDdt(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerUnary(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerBinary(const ast::Module& module, const ast::Expr& expr, Context context);
  Value CombineBinary(const ast::Module& module, const ast::Expr& expr, const Value& left, const Value& right);
  Value LowerConditional(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerCall(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerPre(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerNoEvent(const ast::Module& module, const ast::Expr& expr, Context context);
  Value LowerBuiltinCall(const Builtin& builtin, const ast::Expr& expr, const std::vector<Value>& arguments);
  Value LowerFunctionCall(const FunctionEntry& function, const ast::Expr& expr, std::vector<Value> arguments);
  Value LowerReduction(const ast::Module& module, const ast::Expr& expr, Context context);

  Value Number(ir::ExprId id) const { return {id, ValueType::Number}; }
  Value Truth(ir::ExprId id) const { return {id, ValueType::Truth}; }
  Value Error() const { return {ir::kNoExpr, ValueType::Error}; }
  bool RequireNumber(const Value& value, SourceSpan span);
  bool RequireTruth(const Value& value, SourceSpan span);
  bool ChargeBudget(SourceSpan span);

  const LoopVariable* FindLoopVariable(std::string_view name) const;
  const Frame* CurrentFrame() const { return frames_.empty() ? nullptr : &frames_.back(); }
  std::vector<std::string> VisibleNames() const;
  std::string ConstCycleText(const Symbol& repeated) const;

  ir::ExprGraph& graph_;
  GlobalScope& globals_;
  DiagnosticEngine& diagnostics_;
  ModelScope* model_;
  std::vector<LoopVariable> loop_variables_;
  std::vector<Frame> frames_;
  std::vector<const Symbol*> evaluating_consts_;
  std::unordered_map<std::string, ir::ExprId> inlined_calls_;  // function and argument ids -> result
  int depth_ = 0;
  bool depth_reported_ = false;
  std::int64_t node_budget_;
  std::int64_t lowered_nodes_ = 0;
  bool budget_exceeded_ = false;
};

}  // namespace cdpm::sema
