#pragma once

// The parse state: builds an ast::Module from the grammar's actions, reports
// syntax errors, resynchronises after them and bounds the nesting depth.

#include <cstdint>
#include <string>
#include <type_traits>
#include <string_view>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/parse/recovery.h"
#include "compiler/parse/syntax_control.h"

namespace cdpm::parse {

inline constexpr std::size_t kMaxNestingDepth = 256;

class ModuleBuilder {
 public:
  ModuleBuilder(std::string_view text, FileId file, DiagnosticEngine& diagnostics);

  ast::Module TakeModule() { return std::move(module_); }

  // --- recovery and nesting (called by grammar::recover and grammar::nest) ---

  template <typename Rule, typename Sync, tao::pegtl::apply_mode A, tao::pegtl::rewind_mode M,
            template <typename...> class Action, template <typename...> class Control, typename ParseInput>
  bool MatchRecovering(ParseInput& in) {
    const char* item_begin = in.current();
    if (item_begin == in.end()) return false;
    const Checkpoint checkpoint = Save();
    try {
      return Control<Rule>::template match<A, M, Action, Control>(in, *this);
    } catch (const SyntaxFailure& failure) {
      ReportSyntaxFailure(failure, item_begin);
      Restore(checkpoint);
      // Past the error limit nothing more would be shown, so stop.
      const char* resume = diagnostics_.limit_reached() ? in.end()
                                                        : SkipAfterError(failure.where, item_begin, in.end(), Sync{});
      module_.syntax_gaps.push_back({Span(item_begin, resume), std::is_same_v<Sync, grammar::sync_top_level>});
      in.restart();
      in.bump(static_cast<std::size_t>(resume - in.begin()));
      // Items begin at a token, so skip the trivia before the next one.
      return Control<grammar::sep>::template match<A, M, Action, Control>(in, *this);
    }
  }

  template <typename Rule, tao::pegtl::apply_mode A, tao::pegtl::rewind_mode M,
            template <typename...> class Action, template <typename...> class Control, typename ParseInput>
  bool MatchNested(ParseInput& in) {
    if (depth_ == kMaxNestingDepth) {
      throw SyntaxFailure{in.current(), DiagnosticId::NestingTooDeep, std::to_string(kMaxNestingDepth)};
    }
    DepthGuard guard(depth_);
    return Control<Rule>::template match<A, M, Action, Control>(in, *this);
  }

  // A syntax error no recovery point caught (in the trivia before the first declaration).
  void ReportUnrecovered(const SyntaxFailure& failure);

  void RecordOpening(const char* where) { opening_ = where; }
  const char* opening() const { return opening_; }

  // --- building, called by the actions; pointers are into the source text ---

  void CheckUtf8(const char* begin, const char* end);

  // Expressions: operands live on a stack until their parent is built.
  void PushNumber(const char* begin, const char* end);
  void PushName(const char* begin);
  void BeginCall();
  void EndCall(const char* close);
  void PushPrefixOperator(ast::UnaryOp op, const char* begin);
  void BeginUnary();
  void EndUnary();
  void PushBinary(ast::BinaryOp op);
  void PushConditional();
  void PushIndex(const char* close);
  void PushDdt(const char* ddt_word);
  void BeginReduction(const char* keyword);
  void SetReductionIterator(const char* begin);
  void EndReduction(const char* close);

  void AddImport(const char* string_begin);
  void BeginFunction(const char* keyword) { pending_begin_ = keyword; }
  void SetFunctionName(const char* begin);
  void AddFunctionParameter(const char* begin);
  void EndFunction(const char* semicolon);

  void BeginModel(const char* keyword) { pending_begin_ = keyword; }
  void SetModelName(const char* begin);
  void SetModelDescription(const char* string_begin);
  void EndModel(const char* close);

  void SetDeclarationKind(ast::DeclKind kind, const char* begin);
  void AddDeclaration(const char* name);
  void SetDeclarationSize();
  void AddAttribute(const char* name);
  void SetAttributeString(const char* string_begin);
  void SetAttributeExpression();
  void SetDeclarationValue();
  void SetDeclarationDescription(const char* string_begin);
  void EndDeclarator(const char* begin, const char* end);

  void AddEquationBlock(const char* keyword);
  void SetTargetName(const char* begin);
  void SetTargetIndex(const char* close);
  void SetTargetSuffix(ast::TargetSuffix suffix, const char* word_end);
  void AddAssignment(const char* semicolon);
  void SetLoopVariable(const char* begin);
  void BeginLoop(const char* keyword) { block_begins_.push_back(Offset(keyword)); }
  void OpenLoopBody();
  // Closes the innermost `for` or `when` block.
  void CloseBlock(const char* close);
  void BeginWhen(const char* keyword) { block_begins_.push_back(Offset(keyword)); }
  void OpenWhenBody();
  void BeginStatement(const char* keyword) { statement_begin_ = Offset(keyword); }
  void AddReinit(const char* semicolon);
  void SetTerminateReason(const char* string_begin);
  void AddTerminate(const char* semicolon);

  void BeginApplication(const char* keyword) { pending_begin_ = keyword; }
  void SetApplicationName(const char* begin);
  void EndApplication(const char* close);
  void BeginIntegrator(const char* keyword) { pending_begin_ = keyword; }
  void SetIntegratorName(const char* begin);
  void BeginComponent(const char* keyword) { pending_begin_ = keyword; }
  void SetComponentName(const char* begin);
  void SetComponentModel(const char* begin);
  void EndSettingBlock(const char* close);
  void SetSettingName(const char* begin);
  void SetSettingIndex();
  void AddSetting(const char* semicolon);
  void SetEndpointComponent(const char* begin);
  void SetEndpointMember(const char* begin);
  void SetEndpointIndex(const char* close);
  void EndEndpoint(bool source);
  void BeginConnect(const char* keyword) { pending_begin_ = keyword; }
  void AddConnect(const char* semicolon);

  void BeginSystem(const char* keyword) { pending_begin_ = keyword; }
  void SetSystemName(const char* begin);
  void EndSystem(const char* close);
  void SetSystemMemberName(const char* begin);
  void SetSystemMemberApplication(const char* begin);
  // At the member's ';' or the '}' of its settings.
  void EndSystemMember(const char* end);
  void BeginSystemEndpoint(const char* begin);
  void AddSystemEndpointPart(const char* begin);
  void SetSystemEndpointIndex(const char* close);
  void EndSystemEndpoint(bool source);
  void AddSystemConnect(const char* semicolon);

  void OpenBrace(const char* brace) { open_braces_.push_back(Offset(brace)); }
  void CloseBrace() {
    if (!open_braces_.empty()) open_braces_.pop_back();
  }

 private:
  enum class SettingTarget : std::uint8_t { Application, Integrator, Component, System, SystemMember };

  // Stack heights and part counts restored after an error, so that a failed
  // statement leaves no half-built parts behind: a declaration, a component,
  // an integrator block or a connection.
  struct Checkpoint {
    std::size_t operands, call_marks, unary_marks, prefix_operators, reductions, open_blocks, block_begins, open_braces;
    SettingTarget setting_target;
    std::size_t models, applications, declarations, integrators, components, connects;
    std::size_t systems, system_members, system_connects;
  };

  struct PrefixOperator {
    ast::UnaryOp op;
    std::uint32_t begin;
  };

  struct PendingReduction {
    std::string name;
    std::uint32_t begin;
    ast::Identifier iterator;
  };

  class DepthGuard {
   public:
    explicit DepthGuard(std::size_t& depth) : depth_(depth) { ++depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    ~DepthGuard() { --depth_; }

   private:
    std::size_t& depth_;
  };

  Checkpoint Save() const;
  void Restore(const Checkpoint& checkpoint);
  void ReportSyntaxFailure(const SyntaxFailure& failure, const char* item_begin);

  std::uint32_t Offset(const char* where) const { return static_cast<std::uint32_t>(where - text_.data()); }
  SourceSpan Span(std::uint32_t begin, std::uint32_t end) const { return {file_, begin, end}; }
  SourceSpan Span(const char* begin, const char* end) const { return Span(Offset(begin), Offset(end)); }
  ast::Identifier IdentifierAt(const char* begin) const;
  // An integrator or component block named at `begin`, which its settings then fill.
  template <typename Block>
  void OpenSettingBlock(std::vector<Block>& blocks, ast::Identifier Block::*name, const char* begin,
                        SettingTarget target);
  std::string StringAt(const char* string_begin, SourceSpan* span) const;

  ast::ExprId AddExpr(ast::Expr expr);
  ast::ExprId PopOperand();
  const SourceSpan& SpanOf(ast::ExprId id) const { return module_.exprs[id.value].span; }
  std::vector<ast::EquationId>& CurrentEquationList();
  std::vector<ast::Setting>& CurrentSettings();
  ast::Declaration& CurrentDeclaration() { return module_.models.back().declarations.back(); }

  std::string_view text_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  ast::Module module_;

  std::size_t depth_ = 0;
  const char* opening_ = nullptr;
  std::uint32_t last_error_offset_ = UINT32_MAX;
  DiagnosticId last_error_id_ = DiagnosticId::ExpectedExpression;

  std::vector<ast::ExprId> operands_;
  std::vector<std::size_t> call_marks_;
  std::vector<std::size_t> unary_marks_;
  std::vector<PrefixOperator> prefix_operators_;
  std::vector<PendingReduction> reductions_;
  std::vector<ast::EquationId> open_blocks_;  // the `for` and `when` blocks being read, innermost last
  std::vector<std::uint32_t> block_begins_;
  std::vector<std::uint32_t> open_braces_;

  const char* pending_begin_ = nullptr;
  ast::DeclKind declaration_kind_ = ast::DeclKind::Var;
  SourceSpan declaration_kind_span_;
  ast::EquationTarget target_;
  ast::Identifier loop_variable_;
  std::uint32_t statement_begin_ = 0;  // the `reinit` or `terminate` word
  std::string terminate_reason_;
  SourceSpan terminate_reason_span_;
  SettingTarget setting_target_ = SettingTarget::Application;
  ast::Setting setting_;
  ast::Endpoint endpoint_;
  ast::Connect connect_;
  ast::SystemEndpoint system_endpoint_;
  ast::SystemConnect system_connect_;
};

}  // namespace cdpm::parse
