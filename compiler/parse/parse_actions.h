#pragma once

// PEGTL actions: each forwards one grammar rule's success to the ModuleBuilder.

#include "compiler/parse/module_builder.h"
#include "grammar/cdpm_grammar.hpp"

namespace cdpm::parse {

namespace g = grammar;

template <typename Rule>
struct Action : tao::pegtl::nothing<Rule> {};

// Actions that pass the position where the rule's match began.
#define CDPM_ACTION_AT_BEGIN(rule, call)                            \
  template <>                                                       \
  struct Action<g::rule> {                                          \
    template <typename ActionInput>                                 \
    static void apply(const ActionInput& in, ModuleBuilder& b) {    \
      b.call(in.begin());                                           \
    }                                                               \
  };
#define CDPM_ACTION(rule, call)                                      \
  template <>                                                        \
  struct Action<g::rule> {                                           \
    static void apply0(ModuleBuilder& b) { b.call(); }               \
  };

// --- trivia and strings: only their UTF-8 is checked ---
template <>
struct Action<g::line_comment> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.CheckUtf8(in.begin(), in.end()); }
};
template <>
struct Action<g::block_comment> : Action<g::line_comment> {};
template <>
struct Action<g::string_word> : Action<g::line_comment> {};

// --- expressions ---
template <>
struct Action<g::number_word> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.PushNumber(in.begin(), in.end()); }
};
CDPM_ACTION_AT_BEGIN(callee, PushName)
CDPM_ACTION_AT_BEGIN(time_or_pi, PushName)
CDPM_ACTION(call_open, BeginCall)
CDPM_ACTION_AT_BEGIN(call_close, EndCall)
CDPM_ACTION_AT_BEGIN(index_close, PushIndex)
CDPM_ACTION_AT_BEGIN(ddt_after_dot, PushDdt)
CDPM_ACTION(unary_begin, BeginUnary)
CDPM_ACTION(unary, EndUnary)
CDPM_ACTION(conditional_tail, PushConditional)
CDPM_ACTION_AT_BEGIN(reduction_keyword, BeginReduction)
CDPM_ACTION_AT_BEGIN(reduction_iterator, SetReductionIterator)
CDPM_ACTION_AT_BEGIN(reduction_close, EndReduction)

template <ast::UnaryOp Op>
struct PrefixAction {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.PushPrefixOperator(Op, in.begin()); }
};
template <>
struct Action<g::op_negate> : PrefixAction<ast::UnaryOp::Negate> {};
template <>
struct Action<g::op_plus> : PrefixAction<ast::UnaryOp::Plus> {};
template <>
struct Action<g::op_not> : PrefixAction<ast::UnaryOp::Not> {};

template <typename Op>
inline constexpr ast::BinaryOp kBinaryOp = ast::BinaryOp::Add;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_sub> = ast::BinaryOp::Sub;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_mul> = ast::BinaryOp::Mul;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_div> = ast::BinaryOp::Div;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_less> = ast::BinaryOp::Less;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_less_equal> = ast::BinaryOp::LessEqual;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_greater> = ast::BinaryOp::Greater;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_greater_equal> = ast::BinaryOp::GreaterEqual;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_equal> = ast::BinaryOp::Equal;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_not_equal> = ast::BinaryOp::NotEqual;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_and> = ast::BinaryOp::And;
template <> inline constexpr ast::BinaryOp kBinaryOp<g::op_or> = ast::BinaryOp::Or;

template <typename Op, typename Operand>
struct Action<g::binary_tail<Op, Operand>> {
  static void apply0(ModuleBuilder& b) { b.PushBinary(kBinaryOp<Op>); }
};
template <>
struct Action<g::power_tail> {
  static void apply0(ModuleBuilder& b) { b.PushBinary(ast::BinaryOp::Pow); }
};

// --- imports and functions ---
CDPM_ACTION_AT_BEGIN(import_path, AddImport)
CDPM_ACTION_AT_BEGIN(kw_function, BeginFunction)
CDPM_ACTION_AT_BEGIN(function_name, SetFunctionName)
CDPM_ACTION_AT_BEGIN(function_parameter, AddFunctionParameter)
CDPM_ACTION_AT_BEGIN(function_parameter_after_comma, AddFunctionParameter)
CDPM_ACTION_AT_BEGIN(function_semicolon, EndFunction)

// --- models and declarations ---
CDPM_ACTION_AT_BEGIN(kw_model, BeginModel)
CDPM_ACTION_AT_BEGIN(model_name, SetModelName)
CDPM_ACTION_AT_BEGIN(model_description, SetModelDescription)

template <ast::DeclKind Kind>
struct DeclarationKindAction {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.SetDeclarationKind(Kind, in.begin()); }
};
template <> struct Action<g::kw_const> : DeclarationKindAction<ast::DeclKind::Const> {};
template <> struct Action<g::kw_parameter> : DeclarationKindAction<ast::DeclKind::Parameter> {};
template <> struct Action<g::kw_input> : DeclarationKindAction<ast::DeclKind::Input> {};
template <> struct Action<g::kw_output> : DeclarationKindAction<ast::DeclKind::Output> {};
template <> struct Action<g::kw_var> : DeclarationKindAction<ast::DeclKind::Var> {};
template <> struct Action<g::kw_state> : DeclarationKindAction<ast::DeclKind::State> {};
template <> struct Action<g::kw_algebraic> : DeclarationKindAction<ast::DeclKind::Algebraic> {};
template <> struct Action<g::kw_discrete> : DeclarationKindAction<ast::DeclKind::Discrete> {};

CDPM_ACTION_AT_BEGIN(declaration_name, AddDeclaration)
CDPM_ACTION(size_close, SetDeclarationSize)
CDPM_ACTION_AT_BEGIN(attribute_name, AddAttribute)
CDPM_ACTION_AT_BEGIN(attribute_string, SetAttributeString)
CDPM_ACTION(attribute_expression, SetAttributeExpression)
CDPM_ACTION(declaration_value, SetDeclarationValue)
CDPM_ACTION_AT_BEGIN(declaration_description, SetDeclarationDescription)
template <>
struct Action<g::declarator> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.EndDeclarator(in.begin(), in.end()); }
};
template <>
struct Action<g::declarator_after_comma> : Action<g::declarator> {};

// --- equations ---
CDPM_ACTION_AT_BEGIN(kw_equations, AddEquationBlock)
CDPM_ACTION_AT_BEGIN(target_name, SetTargetName)
CDPM_ACTION_AT_BEGIN(target_index_close, SetTargetIndex)
template <>
struct Action<g::target_suffix_word> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    bool ddt = *in.begin() == 'd';
    b.SetTargetSuffix(ddt ? ast::TargetSuffix::Ddt : ast::TargetSuffix::Residual, in.begin() + (ddt ? 3 : 8));
  }
};
CDPM_ACTION_AT_BEGIN(equation_semicolon, AddAssignment)
CDPM_ACTION_AT_BEGIN(kw_for, BeginLoop)
CDPM_ACTION_AT_BEGIN(for_iterator, SetLoopVariable)
template <>
struct Action<g::for_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.OpenLoopBody();
    b.OpenBrace(in.begin());
  }
};
template <>
struct Action<g::for_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.CloseBlock(in.begin());
    b.CloseBrace();
  }
};

// --- events ---
CDPM_ACTION_AT_BEGIN(kw_when, BeginWhen)
template <>
struct Action<g::when_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.OpenWhenBody();
    b.OpenBrace(in.begin());
  }
};
template <>
struct Action<g::when_close> : Action<g::for_close> {};
CDPM_ACTION_AT_BEGIN(kw_reinit, BeginStatement)
template <>
struct Action<g::reinit_target> : Action<g::target_name> {};
CDPM_ACTION_AT_BEGIN(reinit_semicolon, AddReinit)
CDPM_ACTION_AT_BEGIN(terminate_keyword, BeginStatement)
CDPM_ACTION_AT_BEGIN(terminate_reason, SetTerminateReason)
CDPM_ACTION_AT_BEGIN(terminate_semicolon, AddTerminate)

// --- applications ---
CDPM_ACTION_AT_BEGIN(kw_application, BeginApplication)
CDPM_ACTION_AT_BEGIN(application_name, SetApplicationName)
CDPM_ACTION_AT_BEGIN(kw_integrator, BeginIntegrator)
CDPM_ACTION_AT_BEGIN(integrator_name, SetIntegratorName)
CDPM_ACTION_AT_BEGIN(kw_component, BeginComponent)
CDPM_ACTION_AT_BEGIN(component_name, SetComponentName)
CDPM_ACTION_AT_BEGIN(component_model, SetComponentModel)
CDPM_ACTION_AT_BEGIN(setting_name, SetSettingName)
CDPM_ACTION(setting_index_close, SetSettingIndex)
CDPM_ACTION_AT_BEGIN(setting_semicolon, AddSetting)
CDPM_ACTION_AT_BEGIN(kw_connect, BeginConnect)
CDPM_ACTION_AT_BEGIN(endpoint_component, SetEndpointComponent)
CDPM_ACTION_AT_BEGIN(endpoint_member, SetEndpointMember)
CDPM_ACTION_AT_BEGIN(endpoint_index_close, SetEndpointIndex)
template <>
struct Action<g::connect_source> {
  static void apply0(ModuleBuilder& b) { b.EndEndpoint(true); }
};
template <>
struct Action<g::connect_destination> {
  static void apply0(ModuleBuilder& b) { b.EndEndpoint(false); }
};
CDPM_ACTION_AT_BEGIN(connect_semicolon, AddConnect)

// --- systems ---
CDPM_ACTION_AT_BEGIN(kw_system, BeginSystem)
CDPM_ACTION_AT_BEGIN(system_name, SetSystemName)
CDPM_ACTION_AT_BEGIN(system_member_name, SetSystemMemberName)
CDPM_ACTION_AT_BEGIN(system_member_application, SetSystemMemberApplication)
CDPM_ACTION_AT_BEGIN(system_member_semicolon, EndSystemMember)
CDPM_ACTION_AT_BEGIN(system_endpoint_first, BeginSystemEndpoint)
CDPM_ACTION_AT_BEGIN(system_endpoint_part, AddSystemEndpointPart)
CDPM_ACTION_AT_BEGIN(system_endpoint_index_close, SetSystemEndpointIndex)
template <>
struct Action<g::system_connect_source> {
  static void apply0(ModuleBuilder& b) { b.EndSystemEndpoint(true); }
};
template <>
struct Action<g::system_connect_destination> {
  static void apply0(ModuleBuilder& b) { b.EndSystemEndpoint(false); }
};
CDPM_ACTION_AT_BEGIN(system_connect_semicolon, AddSystemConnect)

// --- braces: opening ones are remembered for the note of a missing '}' ---
struct OpenBraceAction {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) { b.OpenBrace(in.begin()); }
};
template <> struct Action<g::equations_open> : OpenBraceAction {};
template <> struct Action<g::model_open> : OpenBraceAction {};
template <> struct Action<g::integrator_open> : OpenBraceAction {};
template <> struct Action<g::component_open> : OpenBraceAction {};
template <> struct Action<g::application_open> : OpenBraceAction {};
template <> struct Action<g::system_open> : OpenBraceAction {};
template <> struct Action<g::system_member_open> : OpenBraceAction {};

template <>
struct Action<g::equations_close> {
  static void apply0(ModuleBuilder& b) { b.CloseBrace(); }
};
template <>
struct Action<g::model_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.EndModel(in.begin());
    b.CloseBrace();
  }
};
template <>
struct Action<g::integrator_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.EndSettingBlock(in.begin());
    b.CloseBrace();
  }
};
template <>
struct Action<g::component_close> : Action<g::integrator_close> {};
template <>
struct Action<g::application_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.EndApplication(in.begin());
    b.CloseBrace();
  }
};
template <>
struct Action<g::system_member_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.EndSystemMember(in.begin());
    b.CloseBrace();
  }
};
template <>
struct Action<g::system_close> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ModuleBuilder& b) {
    b.EndSystem(in.begin());
    b.CloseBrace();
  }
};

#undef CDPM_ACTION_AT_BEGIN
#undef CDPM_ACTION

}  // namespace cdpm::parse
