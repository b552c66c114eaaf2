#include "compiler/sema/function_checks.h"

#include <string>
#include <unordered_set>
#include <vector>

#include "compiler/ir/expr_graph.h"
#include "compiler/sema/expr_lowering.h"
#include "compiler/sema/limits.h"

namespace cdpm::sema {
namespace {

struct CallSite {
  std::uint32_t callee;
  SourceSpan span;
};

// The user functions a body calls, in source order, each once.
std::vector<CallSite> CallsOf(const GlobalScope& globals, const FunctionEntry& entry) {
  std::vector<CallSite> calls;
  std::unordered_set<std::uint32_t> seen;
  const ast::Module& module = *entry.module;
  std::vector<ast::ExprId> pending{entry.function->body};
  while (!pending.empty()) {
    ast::ExprId id = pending.back();
    pending.pop_back();
    if (id == ast::kNoExpr || !module.Has(id)) continue;
    const ast::Expr& expr = module.expr(id);
    if (expr.kind == ast::ExprKind::Call) {
      if (const FunctionEntry* callee = globals.functions().Find(expr.name)) {
        auto index = static_cast<std::uint32_t>(globals.FunctionIndex(callee));
        if (seen.insert(index).second) calls.push_back({index, expr.span});
      }
    }
    for (auto it = expr.operands.rbegin(); it != expr.operands.rend(); ++it) pending.push_back(*it);
  }
  return calls;
}

enum class Mark : std::uint8_t { Unvisited, OnPath, Done };

// Depth-first search over the call graph: reports each cycle it closes and
// lists functions callees-first, so that a body is checked after what it calls.
class CallGraphWalk {
 public:
  CallGraphWalk(GlobalScope& globals, DiagnosticEngine& diagnostics)
      : globals_(globals), diagnostics_(diagnostics), marks_(globals.functions().entries.size(), Mark::Unvisited) {
    for (const FunctionEntry& entry : globals.functions().entries) calls_.push_back(CallsOf(globals, entry));
  }

  std::vector<std::uint32_t> CalleesFirst() {
    for (std::uint32_t i = 0; i < marks_.size(); ++i) {
      if (marks_[i] == Mark::Unvisited) Visit(i);
    }
    return order_;
  }

 private:
  void Visit(std::uint32_t function) {
    marks_[function] = Mark::OnPath;
    path_.push_back(function);
    for (const CallSite& call : calls_[function]) {
      if (marks_[call.callee] == Mark::OnPath) ReportCycle(call.callee);
      if (marks_[call.callee] == Mark::Unvisited) Visit(call.callee);
    }
    path_.pop_back();
    marks_[function] = Mark::Done;
    order_.push_back(function);
  }

  void ReportCycle(std::uint32_t repeated) {
    auto& entries = globals_.functions().entries;
    std::size_t start = path_.size();
    while (path_[start - 1] != repeated) --start;
    --start;
    std::string text;
    for (std::size_t i = start; i < path_.size(); ++i) text += entries[path_[i]].function->name.text + " -> ";
    text += entries[repeated].function->name.text;
    auto builder = diagnostics_.Emit(entries[repeated].function->name.span, DiagnosticId::RecursiveFunction, text);
    for (std::size_t i = start; i < path_.size(); ++i) {
      std::uint32_t caller = path_[i];
      std::uint32_t callee = i + 1 < path_.size() ? path_[i + 1] : repeated;
      entries[caller].usable = false;
      for (const CallSite& call : calls_[caller]) {
        if (call.callee == callee) {
          builder.Note(call.span, DiagnosticId::NoteCallsHere, entries[caller].function->name.text,
                       entries[callee].function->name.text);
        }
      }
    }
  }

  GlobalScope& globals_;
  DiagnosticEngine& diagnostics_;
  std::vector<std::vector<CallSite>> calls_;
  std::vector<Mark> marks_;
  std::vector<std::uint32_t> path_;
  std::vector<std::uint32_t> order_;
};

bool HasUniqueParameters(const ast::Function& function, DiagnosticEngine& diagnostics) {
  bool unique = true;
  for (std::size_t i = 0; i < function.parameters.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (function.parameters[i].text != function.parameters[j].text) continue;
      diagnostics.Emit(function.parameters[i].span, DiagnosticId::DuplicateFunctionParameter, function.parameters[i].text)
          .Note(function.parameters[j].span, DiagnosticId::NoteFirstDefinition, function.parameters[j].text);
      unique = false;
      break;
    }
  }
  return unique;
}

// Lowers the body once with stand-in arguments so that its errors are
// reported once, at the definition, and never again at call sites.
bool BodyIsValid(GlobalScope& globals, FunctionEntry& entry, DiagnosticEngine& diagnostics) {
  ir::ExprGraph scratch;
  ExprLowering lowering(scratch, globals, diagnostics, nullptr, kMaxLoweredNodesPerFunction);
  std::vector<Value> arguments;
  for (std::uint32_t i = 0; i < entry.function->parameters.size(); ++i) {
    arguments.push_back({scratch.Leaf(ir::Op::Parameter, i), ValueType::Number});
  }
  std::size_t errors_before = diagnostics.error_count();
  lowering.PushFunctionFrame(entry, std::move(arguments));
  Value body = lowering.Lower(*entry.module, entry.function->body, Context::Equation);
  lowering.PopFunctionFrame();
  if (body.type == ValueType::Truth) {
    diagnostics.Emit(entry.function->name.span, DiagnosticId::FunctionReturnsTruth, entry.function->name.text);
  }
  return body.type == ValueType::Number && diagnostics.error_count() == errors_before;
}

}  // namespace

void CheckFunctions(GlobalScope& globals, DiagnosticEngine& diagnostics) {
  std::vector<std::uint32_t> order = CallGraphWalk(globals, diagnostics).CalleesFirst();
  for (std::uint32_t index : order) {
    FunctionEntry& entry = globals.functions().entries[index];
    if (!HasUniqueParameters(*entry.function, diagnostics)) entry.usable = false;
    if (entry.usable && !BodyIsValid(globals, entry, diagnostics)) entry.usable = false;
  }
}

}  // namespace cdpm::sema
