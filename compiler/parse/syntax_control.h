#pragma once

// The PEGTL control of the parser: every rule that must<> or raise<> can fail
// on has a registered diagnostic (a missing one is a compile error), and a
// failure throws SyntaxFailure for the nearest recovery point to report.

#include <optional>
#include <string>
#include <type_traits>

#include "compiler/diagnostics/diagnostic_kinds.h"
#include "grammar/cdpm_grammar.hpp"

namespace cdpm::parse {

struct SyntaxErrorKind {
  DiagnosticId id;
  // Point at the end of the previous token rather than at the next one, as
  // Clang does for a missing ';'.
  bool at_previous_token_end = false;
};

struct SyntaxFailure {
  const char* where;
  DiagnosticId id;
  std::string argument;  // the reserved word, for ReservedWordAsName
  bool at_previous_token_end = false;
};

template <typename Rule>
inline constexpr std::optional<SyntaxErrorKind> kSyntaxError = std::nullopt;

#define CDPM_SYNTAX_ERROR(rule, id) \
  template <>                       \
  inline constexpr std::optional<SyntaxErrorKind> kSyntaxError<grammar::rule> = SyntaxErrorKind{DiagnosticId::id};
#define CDPM_SYNTAX_ERROR_AFTER_TOKEN(rule, id) \
  template <>                                   \
  inline constexpr std::optional<SyntaxErrorKind> kSyntaxError<grammar::rule> = SyntaxErrorKind{DiagnosticId::id, true};

CDPM_SYNTAX_ERROR(block_comment_rest, UnterminatedBlockComment)
CDPM_SYNTAX_ERROR(string_rest, UnterminatedString)
CDPM_SYNTAX_ERROR(string_escape_char, InvalidEscape)
CDPM_SYNTAX_ERROR(exponent_digits, ExpectedExponentDigits)

CDPM_SYNTAX_ERROR(expression, ExpectedExpression)
CDPM_SYNTAX_ERROR(exponent_operand, ExpectedExpression)
CDPM_SYNTAX_ERROR(unary_operand, ExpectedExpression)
CDPM_SYNTAX_ERROR(unary, ExpectedExpression)
CDPM_SYNTAX_ERROR(multiplicative, ExpectedExpression)
CDPM_SYNTAX_ERROR(additive, ExpectedExpression)
CDPM_SYNTAX_ERROR(relational, ExpectedExpression)
CDPM_SYNTAX_ERROR(equality, ExpectedExpression)
CDPM_SYNTAX_ERROR(logical_and, ExpectedExpression)
CDPM_SYNTAX_ERROR(paren_close, ExpectedCloseParen)
CDPM_SYNTAX_ERROR(call_close, ExpectedCloseParenAfterArguments)
CDPM_SYNTAX_ERROR(index_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(ddt_after_dot, ExpectedDdtAfterDot)
CDPM_SYNTAX_ERROR(conditional_colon, ExpectedConditionalColon)
CDPM_SYNTAX_ERROR(reduction_open, ExpectedReductionOpen)
CDPM_SYNTAX_ERROR(reduction_iterator, ExpectedReductionIterator)
CDPM_SYNTAX_ERROR(reduction_in, ExpectedInAfterIterator)
CDPM_SYNTAX_ERROR(reduction_dots, ExpectedRangeDots)
CDPM_SYNTAX_ERROR(reduction_comma, ExpectedReductionComma)
CDPM_SYNTAX_ERROR(reduction_close, ExpectedCloseParen)

CDPM_SYNTAX_ERROR(declarator, ExpectedDeclarationName)
CDPM_SYNTAX_ERROR(declarator_after_comma, ExpectedDeclarationName)
CDPM_SYNTAX_ERROR(size_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(attribute_first, ExpectedAttributeName)
CDPM_SYNTAX_ERROR(attribute_after_comma, ExpectedAttributeName)
CDPM_SYNTAX_ERROR(attribute_equals, ExpectedAttributeEquals)
CDPM_SYNTAX_ERROR(attribute_value, ExpectedAttributeValue)
CDPM_SYNTAX_ERROR(attributes_close, ExpectedCloseParenAfterAttributes)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(declaration_semicolon, ExpectedSemicolonAfterDeclaration)

CDPM_SYNTAX_ERROR(target_index_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(target_suffix_word, ExpectedTargetSuffix)
CDPM_SYNTAX_ERROR(equation_equals, ExpectedEquationEquals)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(equation_semicolon, ExpectedSemicolonAfterEquation)
CDPM_SYNTAX_ERROR(declaration_in_equations, DeclarationInEquations)
CDPM_SYNTAX_ERROR(not_an_equation, ExpectedEquation)
CDPM_SYNTAX_ERROR(for_iterator, ExpectedLoopVariable)
CDPM_SYNTAX_ERROR(for_in, ExpectedInAfterLoopVariable)
CDPM_SYNTAX_ERROR(for_dots, ExpectedRangeDots)
CDPM_SYNTAX_ERROR(for_open, ExpectedOpenBraceAfterRange)
CDPM_SYNTAX_ERROR(for_close, ExpectedCloseBraceForLoop)
CDPM_SYNTAX_ERROR(when_condition, ExpectedWhenCondition)
CDPM_SYNTAX_ERROR(when_open, ExpectedOpenBraceAfterWhenCondition)
CDPM_SYNTAX_ERROR(when_close, ExpectedCloseBraceWhen)
CDPM_SYNTAX_ERROR(when_outside_equations, WhenOutsideEquations)
CDPM_SYNTAX_ERROR(reinit_open, ExpectedReinitOpen)
CDPM_SYNTAX_ERROR(reinit_target, ExpectedReinitTarget)
CDPM_SYNTAX_ERROR(reinit_comma, ExpectedReinitComma)
CDPM_SYNTAX_ERROR(reinit_close, ExpectedCloseParenAfterReinit)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(reinit_semicolon, ExpectedSemicolonAfterReinit)
CDPM_SYNTAX_ERROR(terminate_open, ExpectedTerminateOpen)
CDPM_SYNTAX_ERROR(terminate_reason, ExpectedTerminateReason)
CDPM_SYNTAX_ERROR(terminate_close, ExpectedCloseParenAfterTerminate)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(terminate_semicolon, ExpectedSemicolonAfterTerminate)
CDPM_SYNTAX_ERROR(equations_open, ExpectedOpenBraceAfterEquations)
CDPM_SYNTAX_ERROR(equations_close, ExpectedCloseBraceEquations)

CDPM_SYNTAX_ERROR(not_a_model_member, ExpectedModelMember)
CDPM_SYNTAX_ERROR(model_name, ExpectedModelName)
CDPM_SYNTAX_ERROR(model_open, ExpectedOpenBraceModel)
CDPM_SYNTAX_ERROR(model_close, ExpectedCloseBraceModel)

CDPM_SYNTAX_ERROR(function_name, ExpectedFunctionName)
CDPM_SYNTAX_ERROR(function_open, ExpectedOpenParenFunction)
CDPM_SYNTAX_ERROR(function_parameter_after_comma, ExpectedParameterName)
CDPM_SYNTAX_ERROR(function_close, ExpectedCloseParenFunction)
CDPM_SYNTAX_ERROR(function_equals, ExpectedFunctionEquals)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(function_semicolon, ExpectedSemicolonAfterFunction)
CDPM_SYNTAX_ERROR(import_path, ExpectedImportPath)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(import_semicolon, ExpectedSemicolonAfterImport)

CDPM_SYNTAX_ERROR(setting_index_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(setting_equals, ExpectedSettingEquals)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(setting_semicolon, ExpectedSemicolonAfterSetting)
CDPM_SYNTAX_ERROR(not_a_setting, ExpectedSetting)
CDPM_SYNTAX_ERROR(integrator_name, ExpectedIntegratorName)
CDPM_SYNTAX_ERROR(integrator_open, ExpectedOpenBraceIntegrator)
CDPM_SYNTAX_ERROR(integrator_close, ExpectedCloseBraceIntegrator)
CDPM_SYNTAX_ERROR(component_name, ExpectedComponentName)
CDPM_SYNTAX_ERROR(component_colon, ExpectedComponentColon)
CDPM_SYNTAX_ERROR(component_model, ExpectedComponentModel)
CDPM_SYNTAX_ERROR(component_open, ExpectedOpenBraceComponent)
CDPM_SYNTAX_ERROR(component_close, ExpectedCloseBraceComponent)
CDPM_SYNTAX_ERROR(connect_source, ExpectedConnectSource)
CDPM_SYNTAX_ERROR(endpoint_dot, ExpectedEndpointMember)
CDPM_SYNTAX_ERROR(endpoint_member, ExpectedEndpointMember)
CDPM_SYNTAX_ERROR(endpoint_index_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(connect_arrow, ExpectedConnectArrow)
CDPM_SYNTAX_ERROR(connect_destination, ExpectedConnectDestination)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(connect_semicolon, ExpectedSemicolonAfterConnect)
CDPM_SYNTAX_ERROR(not_an_application_item, ExpectedApplicationItem)
CDPM_SYNTAX_ERROR(application_name, ExpectedApplicationName)
CDPM_SYNTAX_ERROR(application_open, ExpectedOpenBraceApplication)
CDPM_SYNTAX_ERROR(application_close, ExpectedCloseBraceApplication)

CDPM_SYNTAX_ERROR(system_name, ExpectedSystemName)
CDPM_SYNTAX_ERROR(system_open, ExpectedOpenBraceSystem)
CDPM_SYNTAX_ERROR(system_close, ExpectedCloseBraceSystem)
CDPM_SYNTAX_ERROR(not_a_system_item, ExpectedSystemItem)
CDPM_SYNTAX_ERROR(system_member_name, ExpectedSystemMemberName)
CDPM_SYNTAX_ERROR(system_member_colon, ExpectedSystemMemberColon)
CDPM_SYNTAX_ERROR(system_member_application, ExpectedSystemMemberApplication)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(system_member_end, ExpectedSystemMemberEnd)
CDPM_SYNTAX_ERROR(system_member_close, ExpectedCloseBraceSystemMember)
CDPM_SYNTAX_ERROR(system_connect_source, ExpectedSystemConnectSource)
CDPM_SYNTAX_ERROR(system_endpoint_part, ExpectedSystemEndpointPart)
CDPM_SYNTAX_ERROR(system_endpoint_index_close, ExpectedCloseBracket)
CDPM_SYNTAX_ERROR(system_connect_arrow, ExpectedConnectArrow)
CDPM_SYNTAX_ERROR(system_connect_destination, ExpectedSystemConnectDestination)
CDPM_SYNTAX_ERROR_AFTER_TOKEN(system_connect_semicolon, ExpectedSemicolonAfterConnect)

CDPM_SYNTAX_ERROR(not_a_declaration, ExpectedTopLevelDeclaration)

#undef CDPM_SYNTAX_ERROR
#undef CDPM_SYNTAX_ERROR_AFTER_TOKEN

// opt<> and star<> always match, yet must<> (inside if_must<>) instantiates
// raise for them too.
template <typename Rule>
inline constexpr bool kAlwaysMatches = false;
template <typename... Rules>
inline constexpr bool kAlwaysMatches<tao::pegtl::opt<Rules...>> = true;
template <typename... Rules>
inline constexpr bool kAlwaysMatches<tao::pegtl::star<Rules...>> = true;

// The reserved word at `where`, to name it in the diagnostic.
std::string WordAt(const char* where, const char* end);

template <typename Rule>
struct Control : tao::pegtl::normal<Rule> {
  // Unterminated comments and strings are reported where they begin.
  template <typename ParseInput, typename State>
  static void start(const ParseInput& in, State& state) {
    if constexpr (std::is_same_v<Rule, grammar::block_comment_rest>) state.RecordOpening(in.current() - 2);
    if constexpr (std::is_same_v<Rule, grammar::string_rest>) state.RecordOpening(in.current() - 1);
  }

  template <typename ParseInput, typename State>
  [[noreturn]] static void raise(const ParseInput& in, State& state) {
    if constexpr (std::is_same_v<Rule, grammar::reserved_word_as_name>) {
      throw SyntaxFailure{in.current(), DiagnosticId::ReservedWordAsName, WordAt(in.current(), in.end())};
    } else if constexpr (kAlwaysMatches<Rule>) {
      __builtin_unreachable();
    } else {
      static_assert(kSyntaxError<Rule>.has_value(), "every rule the parser can fail on needs a diagnostic");
      constexpr SyntaxErrorKind kind = *kSyntaxError<Rule>;
      const char* where = in.current();
      if constexpr (std::is_same_v<Rule, grammar::block_comment_rest> || std::is_same_v<Rule, grammar::string_rest>) {
        where = state.opening();
      }
      throw SyntaxFailure{where, kind.id, {}, kind.at_previous_token_end};
    }
  }
};

}  // namespace cdpm::parse
