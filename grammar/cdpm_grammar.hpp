#pragma once

// The PEGTL grammar of the .cdpm language (spec sections 1-9).
//
// Conventions:
// - every token rule consumes the trivia (spaces and comments) after it, so a
//   rule starts at the first character of its first token;
// - a rule that is the target of must<> or raise<> is a named struct of its own,
//   so that the parser's control can give it an error message;
// - the grammar never backtracks over a token that has an action: alternatives
//   commit with if_must<> after their first token;
// - recover<> marks the places where parsing resumes after a syntax error, and
//   nest<> the places where the grammar recurses; both delegate to the parse
//   state, which owns error recovery and the nesting limit.

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

namespace cdpm::grammar {

namespace pg = tao::pegtl;

// ---------------------------------------------------------------------------
// Recovery points and nesting guards.

// Where a recovered item resumes: at the next statement of the same block, or
// at the next top-level declaration.
struct sync_statement {};
struct sync_top_level {};

// Matches Rule; when Rule raises a syntax error, the state reports it, skips
// input as Sync says, and the match succeeds so that the enclosing list goes on.
template <typename Rule, typename Sync>
struct recover {
  using rule_t = recover;
  using subs_t = pg::type_list<Rule>;

  template <pg::apply_mode A, pg::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput, typename State>
  [[nodiscard]] static bool match(ParseInput& in, State& state) {
    return state.template MatchRecovering<Rule, Sync, A, M, Action, Control>(in);
  }
};

// Matches Rule one nesting level deeper; the state raises an error past its limit.
template <typename Rule>
struct nest {
  using rule_t = nest;
  using subs_t = pg::type_list<Rule>;

  template <pg::apply_mode A, pg::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput, typename State>
  [[nodiscard]] static bool match(ParseInput& in, State& state) {
    return state.template MatchNested<Rule, A, M, Action, Control>(in);
  }
};

// ---------------------------------------------------------------------------
// Trivia.

struct line_comment : pg::seq<pg::two<'/'>, pg::until<pg::eolf>> {};
struct block_comment_open : pg::string<'/', '*'> {};
struct block_comment_rest : pg::until<pg::string<'*', '/'>> {};
struct block_comment : pg::if_must<block_comment_open, block_comment_rest> {};
struct sep : pg::star<pg::sor<pg::ascii::space, line_comment, block_comment>> {};

template <typename Rule>
struct token : pg::seq<Rule, sep> {};

// ---------------------------------------------------------------------------
// Keywords (section 9). The word itself is a separate rule so that actions see
// it without the trivia after it.

#define CDPM_KEYWORD(name, text)                       \
  struct kw_##name##_word : TAO_PEGTL_KEYWORD(text) {}; \
  struct kw_##name : token<kw_##name##_word> {};

CDPM_KEYWORD(model, "model")
CDPM_KEYWORD(application, "application")
CDPM_KEYWORD(function, "function")
CDPM_KEYWORD(import, "import")
CDPM_KEYWORD(equations, "equations")
CDPM_KEYWORD(for, "for")
CDPM_KEYWORD(in, "in")
CDPM_KEYWORD(const, "const")
CDPM_KEYWORD(parameter, "parameter")
CDPM_KEYWORD(input, "input")
CDPM_KEYWORD(output, "output")
CDPM_KEYWORD(var, "var")
CDPM_KEYWORD(state, "state")
CDPM_KEYWORD(algebraic, "algebraic")
CDPM_KEYWORD(discrete, "discrete")
CDPM_KEYWORD(when, "when")
CDPM_KEYWORD(reinit, "reinit")
CDPM_KEYWORD(integrator, "integrator")
CDPM_KEYWORD(component, "component")
CDPM_KEYWORD(connect, "connect")
CDPM_KEYWORD(time, "time")
CDPM_KEYWORD(pi, "pi")
CDPM_KEYWORD(sum, "sum")
CDPM_KEYWORD(prod, "prod")
CDPM_KEYWORD(ddt, "ddt")
CDPM_KEYWORD(residual, "residual")

#undef CDPM_KEYWORD

// Words reserved for later versions of the language.
struct future_reserved_word : pg::sor<TAO_PEGTL_KEYWORD("initial"), TAO_PEGTL_KEYWORD("der")> {};

// `terminate` is not reserved: it starts a statement only when a '(' follows,
// which no equation target can, so models that use it as a name still read.
struct terminate_word : TAO_PEGTL_KEYWORD("terminate") {};

struct top_level_keyword
    : pg::sor<kw_model_word, kw_application_word, kw_function_word, kw_import_word> {};

// `system` is a keyword only where a top-level declaration starts, so models
// may keep it as a name; inside a block, `system NAME {` ends the block.
struct system_word : TAO_PEGTL_KEYWORD("system") {};
struct kw_system : token<system_word> {};
struct declaration_keyword
    : pg::sor<kw_const_word, kw_parameter_word, kw_input_word, kw_output_word, kw_var_word, kw_state_word,
              kw_algebraic_word, kw_discrete_word> {};
struct reserved_word
    : pg::sor<top_level_keyword, declaration_keyword, kw_equations_word, kw_for_word, kw_in_word, kw_when_word,
              kw_reinit_word,
              kw_integrator_word, kw_component_word, kw_connect_word, kw_time_word, kw_pi_word, kw_sum_word,
              kw_prod_word, future_reserved_word> {};

// ---------------------------------------------------------------------------
// Names, numbers and strings.

struct identifier_word : pg::identifier {};

struct system_start : pg::seq<system_word, sep, identifier_word, sep, pg::one<'{'>> {};
// What a block's items stop at: the next top-level declaration.
struct top_level_start : pg::sor<top_level_keyword, system_start> {};

// A use of a reserved word where a name belongs; the control names the word.
struct reserved_word_as_name {};
struct name_not_reserved : pg::sor<pg::seq<pg::at<reserved_word>, pg::raise<reserved_word_as_name>>, identifier_word> {};

// A declared or referenced name. Each context has its own rule type so that it
// has its own action and error message.
template <typename Context>
struct name_in : token<name_not_reserved> {};

struct digits : pg::plus<pg::digit> {};
struct exponent_digits : digits {};
struct exponent : pg::if_must<pg::one<'e', 'E'>, pg::opt<pg::one<'+', '-'>>, exponent_digits> {};
struct mantissa : pg::sor<pg::seq<digits, pg::opt<pg::one<'.'>, digits>>, pg::seq<pg::one<'.'>, digits>> {};
struct number_word : pg::seq<mantissa, pg::opt<exponent>> {};
struct number : token<number_word> {};

struct string_open : pg::one<'"'> {};
struct string_escape_char : pg::one<'"', '\\'> {};
struct string_escape : pg::if_must<pg::one<'\\'>, string_escape_char> {};
struct string_char : pg::sor<string_escape, pg::not_one<'\n', '\r', '"'>> {};
struct string_rest : pg::seq<pg::star<string_char>, pg::one<'"'>> {};
struct string_word : pg::if_must<string_open, string_rest> {};

template <typename Context>
struct string_in : token<string_word> {};

// ---------------------------------------------------------------------------
// Punctuation.

struct semicolon : token<pg::one<';'>> {};
struct comma : token<pg::one<','>> {};
struct colon : token<pg::one<':'>> {};
struct equals_sign : token<pg::seq<pg::one<'='>, pg::not_at<pg::one<'='>>>> {};
struct open_paren : token<pg::one<'('>> {};
struct close_paren : token<pg::one<')'>> {};
struct open_bracket : token<pg::one<'['>> {};
struct close_bracket : token<pg::one<']'>> {};
struct open_brace : token<pg::one<'{'>> {};
struct close_brace_word : pg::one<'}'> {};
struct close_brace : token<close_brace_word> {};
struct range_dots : token<pg::two<'.'>> {};
struct member_dot : token<pg::seq<pg::one<'.'>, pg::not_at<pg::one<'.'>>>> {};
struct arrow : token<pg::string<'-', '>'>> {};

// ---------------------------------------------------------------------------
// Expressions (section 5), lowest precedence first.

struct expression;

struct op_question : token<pg::one<'?'>> {};
struct op_or : token<pg::two<'|'>> {};
struct op_and : token<pg::two<'&'>> {};
struct op_equal : token<pg::two<'='>> {};
struct op_not_equal : token<pg::string<'!', '='>> {};
struct op_less_equal : token<pg::string<'<', '='>> {};
struct op_less : token<pg::one<'<'>> {};
struct op_greater_equal : token<pg::string<'>', '='>> {};
struct op_greater : token<pg::one<'>'>> {};
struct op_add : token<pg::one<'+'>> {};
struct op_sub : token<pg::seq<pg::one<'-'>, pg::not_at<pg::one<'>'>>>> {};
struct op_mul : token<pg::one<'*'>> {};
struct op_div : token<pg::one<'/'>> {};
struct op_pow : token<pg::one<'^'>> {};
struct op_negate : token<pg::one<'-'>> {};
struct op_plus : token<pg::one<'+'>> {};
struct op_not : token<pg::seq<pg::one<'!'>, pg::not_at<pg::one<'='>>>> {};

template <typename Op, typename Operand>
struct binary_tail : pg::if_must<Op, Operand> {};

// Reductions: sum(i in a..b, body), prod(...).
struct reduction_keyword : pg::sor<kw_sum, kw_prod> {};
struct reduction_open : open_paren {};
struct reduction_iterator : name_in<reduction_iterator> {};
struct reduction_in : kw_in {};
struct reduction_dots : range_dots {};
struct reduction_comma : comma {};
struct reduction_close : close_paren {};
struct reduction
    : pg::if_must<reduction_keyword, reduction_open, reduction_iterator, reduction_in, expression, reduction_dots,
                  expression, reduction_comma, expression, reduction_close> {};

struct call_open : open_paren {};
struct call_close : close_paren {};
struct call_arguments : pg::if_must<call_open, pg::opt<expression, pg::star<pg::if_must<comma, expression>>>, call_close> {};
struct callee : token<identifier_word> {};
struct name_or_call : pg::seq<pg::not_at<reserved_word>, callee, pg::opt<call_arguments>> {};
struct time_or_pi : pg::sor<kw_time, kw_pi> {};

struct paren_close : close_paren {};
struct parenthesized : pg::if_must<open_paren, expression, paren_close> {};

struct reserved_word_in_expression : pg::seq<pg::at<reserved_word>, pg::raise<reserved_word_as_name>> {};
struct primary : pg::sor<number, reduction, time_or_pi, name_or_call, parenthesized, reserved_word_in_expression> {};

struct index_close : close_bracket {};
struct index_suffix : pg::if_must<open_bracket, expression, index_close> {};
struct ddt_after_dot : kw_ddt {};
struct ddt_suffix : pg::if_must<member_dot, ddt_after_dot> {};
struct postfix : pg::seq<primary, pg::star<pg::sor<index_suffix, ddt_suffix>>> {};

struct unary;
struct exponent_operand : nest<unary> {};
struct power_tail : pg::if_must<op_pow, exponent_operand> {};
struct power : pg::seq<postfix, pg::opt<power_tail>> {};

// Prefix operators are collected in a loop, so a long run of them does not recurse.
struct unary_begin : pg::success {};
struct unary_operand : power {};
struct prefix_operator : pg::sor<op_negate, op_plus, op_not> {};
struct unary
    : pg::seq<unary_begin, pg::sor<pg::if_must<pg::plus<prefix_operator>, unary_operand>, power>> {};

struct multiplicative : pg::seq<unary, pg::star<pg::sor<binary_tail<op_mul, unary>, binary_tail<op_div, unary>>>> {};
struct additive
    : pg::seq<multiplicative, pg::star<pg::sor<binary_tail<op_add, multiplicative>, binary_tail<op_sub, multiplicative>>>> {};
struct relational
    : pg::seq<additive, pg::star<pg::sor<binary_tail<op_less_equal, additive>, binary_tail<op_less, additive>,
                                         binary_tail<op_greater_equal, additive>, binary_tail<op_greater, additive>>>> {};
struct equality
    : pg::seq<relational, pg::star<pg::sor<binary_tail<op_equal, relational>, binary_tail<op_not_equal, relational>>>> {};
struct logical_and : pg::seq<equality, pg::star<binary_tail<op_and, equality>>> {};
struct logical_or : pg::seq<logical_and, pg::star<binary_tail<op_or, logical_and>>> {};

struct conditional_colon : colon {};
struct conditional_tail : pg::if_must<op_question, expression, conditional_colon, expression> {};
struct conditional : pg::seq<logical_or, pg::opt<conditional_tail>> {};

struct expression : nest<conditional> {};

// ---------------------------------------------------------------------------
// Declarations (section 4.1).

struct declaration_kind
    : pg::sor<kw_const, kw_parameter, kw_input, kw_output, kw_var, kw_state, kw_algebraic, kw_discrete> {};

struct declaration_name : name_in<declaration_name> {};
struct size_close : close_bracket {};
struct declaration_size : pg::if_must<open_bracket, expression, size_close> {};

struct attribute_name : name_in<attribute_name> {};
struct attribute_equals : equals_sign {};
struct attribute_string : string_in<attribute_string> {};
struct attribute_expression : expression {};
struct attribute_value : pg::sor<attribute_string, attribute_expression> {};
struct attribute : pg::if_must<attribute_name, attribute_equals, attribute_value> {};
struct attribute_after_comma : attribute {};
struct attributes_close : close_paren {};
struct attribute_first : attribute {};
struct declaration_attributes
    : pg::if_must<open_paren, attribute_first, pg::star<pg::if_must<comma, attribute_after_comma>>, attributes_close> {};

struct declaration_value : pg::if_must<equals_sign, expression> {};
struct declaration_description : string_in<declaration_description> {};

struct declarator
    : pg::seq<declaration_name, pg::opt<declaration_size>, pg::opt<declaration_attributes>,
              pg::opt<declaration_value>, pg::opt<declaration_description>> {};
struct declarator_after_comma : declarator {};
struct declaration_semicolon : semicolon {};
struct declaration
    : pg::if_must<declaration_kind, declarator, pg::star<pg::if_must<comma, declarator_after_comma>>,
                  declaration_semicolon> {};

// ---------------------------------------------------------------------------
// Equations (sections 4.2, 4.3).

struct equation;

struct target_name : pg::sor<kw_time, name_in<target_name>> {};
struct target_index_close : close_bracket {};
struct target_index : pg::if_must<open_bracket, expression, target_index_close> {};
struct target_suffix_word : pg::sor<kw_ddt, kw_residual> {};
struct target_suffix : pg::if_must<member_dot, target_suffix_word> {};
struct equation_target : pg::seq<target_name, pg::opt<target_index>, pg::opt<target_suffix>> {};
struct equation_equals : equals_sign {};
struct equation_semicolon : semicolon {};
struct assignment : pg::if_must<equation_target, equation_equals, expression, equation_semicolon> {};

struct for_iterator : name_in<for_iterator> {};
struct for_in : kw_in {};
struct for_dots : range_dots {};
struct for_open : open_brace {};
struct for_close : close_brace {};
struct for_body_equation : nest<equation> {};
struct for_loop
    : pg::if_must<kw_for, for_iterator, for_in, expression, for_dots, expression, for_open,
                  pg::star<recover<for_body_equation, sync_statement>>, for_close> {};

// Events (docs/language.md "Events"): `when C { ... }` and the statements of
// its body. They are items like equations, so `for` may surround them and
// they may surround `for`; sema says which statement may stand where.
struct when_open : open_brace {};
struct when_close : close_brace {};
struct when_condition : expression {};
struct when_body_item : nest<equation> {};
struct when_block
    : pg::if_must<kw_when, when_condition, when_open, pg::star<recover<when_body_item, sync_statement>>, when_close> {};

struct reinit_open : open_paren {};
struct reinit_target : target_name {};
struct reinit_comma : comma {};
struct reinit_close : close_paren {};
struct reinit_semicolon : semicolon {};
struct reinit_statement
    : pg::if_must<kw_reinit, reinit_open, reinit_target, pg::opt<target_index>, reinit_comma, expression, reinit_close,
                  reinit_semicolon> {};

struct terminate_keyword : token<terminate_word> {};
struct terminate_open : open_paren {};
struct terminate_reason : string_in<terminate_reason> {};
struct terminate_close : close_paren {};
struct terminate_semicolon : semicolon {};
struct terminate_statement
    : pg::if_must<terminate_keyword, terminate_open, terminate_reason, terminate_close, terminate_semicolon> {};

struct declaration_in_equations {};
struct not_an_equation {};
struct block_end : pg::sor<close_brace_word, pg::eof> {};
struct equation
    : pg::sor<for_loop, when_block, reinit_statement,
              pg::seq<pg::at<declaration_keyword>, pg::raise<declaration_in_equations>>,
              pg::seq<pg::not_at<top_level_start>,
                      pg::sor<pg::seq<pg::at<terminate_word, sep, pg::one<'('>>, terminate_statement>,
                              pg::seq<pg::at<identifier_word>, assignment>,
                              pg::seq<pg::not_at<block_end>, pg::raise<not_an_equation>>>>> {};

struct equations_open : open_brace {};
struct equations_close : close_brace {};
struct equations_block
    : pg::if_must<kw_equations, equations_open, pg::star<recover<equation, sync_statement>>, equations_close> {};

// ---------------------------------------------------------------------------
// Models (section 4).

struct not_a_model_member {};
struct when_outside_equations {};
struct model_member
    : pg::sor<declaration, equations_block, pg::seq<pg::at<kw_when_word>, pg::raise<when_outside_equations>>,
              pg::seq<pg::not_at<pg::sor<block_end, top_level_start>>, pg::raise<not_a_model_member>>> {};

struct model_name : name_in<model_name> {};
struct model_description : string_in<model_description> {};
struct model_open : open_brace {};
struct model_close : close_brace {};
struct model_declaration
    : pg::if_must<kw_model, model_name, pg::opt<model_description>, model_open,
                  pg::star<recover<model_member, sync_statement>>, model_close> {};

// ---------------------------------------------------------------------------
// Functions and imports (sections 2, 3).

struct function_name : name_in<function_name> {};
struct function_parameter : name_in<function_parameter> {};
struct function_open : open_paren {};
struct function_close : close_paren {};
struct function_equals : equals_sign {};
struct function_semicolon : semicolon {};
struct function_parameter_after_comma : function_parameter {};
struct function_declaration
    : pg::if_must<kw_function, function_name, function_open,
                  pg::opt<function_parameter, pg::star<pg::if_must<comma, function_parameter_after_comma>>>,
                  function_close, function_equals, expression, function_semicolon> {};

struct import_path : string_in<import_path> {};
struct import_semicolon : semicolon {};
struct import_declaration : pg::if_must<kw_import, import_path, import_semicolon> {};

// ---------------------------------------------------------------------------
// Applications (section 7).

struct setting_name : name_in<setting_name> {};
struct setting_index_close : close_bracket {};
struct setting_index : pg::if_must<open_bracket, expression, setting_index_close> {};
struct setting_equals : equals_sign {};
struct setting_semicolon : semicolon {};
struct setting
    : pg::if_must<pg::seq<pg::at<identifier_word>, setting_name>, pg::opt<setting_index>, setting_equals, expression,
                  setting_semicolon> {};

struct not_a_setting {};
struct block_setting
    : pg::seq<pg::not_at<top_level_start>,
              pg::sor<setting, pg::seq<pg::not_at<block_end>, pg::raise<not_a_setting>>>> {};

struct integrator_name : name_in<integrator_name> {};
struct integrator_open : open_brace {};
struct integrator_close : close_brace {};
struct integrator_declaration
    : pg::if_must<kw_integrator, integrator_name, integrator_open, pg::star<recover<block_setting, sync_statement>>,
                  integrator_close> {};

struct component_name : name_in<component_name> {};
struct component_colon : colon {};
struct component_model : name_in<component_model> {};
struct component_open : open_brace {};
struct component_close : close_brace {};
struct component_declaration
    : pg::if_must<kw_component, component_name, component_colon, component_model, component_open,
                  pg::star<recover<block_setting, sync_statement>>, component_close> {};

struct endpoint_component : name_in<endpoint_component> {};
struct endpoint_dot : member_dot {};
struct endpoint_member : name_in<endpoint_member> {};
struct endpoint_index_close : close_bracket {};
struct endpoint_index : pg::if_must<open_bracket, expression, endpoint_index_close> {};
template <typename Side>
struct endpoint : pg::seq<endpoint_component, pg::must<endpoint_dot, endpoint_member>, pg::opt<endpoint_index>> {};
struct connect_source : endpoint<connect_source> {};
struct connect_arrow : arrow {};
struct connect_destination : endpoint<connect_destination> {};
struct connect_semicolon : semicolon {};
struct connect_declaration
    : pg::if_must<kw_connect, connect_source, connect_arrow, connect_destination, connect_semicolon> {};

struct not_an_application_item {};
struct application_item
    : pg::sor<integrator_declaration, component_declaration, connect_declaration,
              pg::seq<pg::not_at<top_level_start>,
                      pg::sor<setting, pg::seq<pg::not_at<block_end>, pg::raise<not_an_application_item>>>>> {};

struct application_name : name_in<application_name> {};
struct application_open : open_brace {};
struct application_close : close_brace {};
struct application_declaration
    : pg::if_must<kw_application, application_name, application_open,
                  pg::star<recover<application_item, sync_statement>>, application_close> {};

// ---------------------------------------------------------------------------
// Systems: applications that exchange values every 1/fs (docs/language.md "Systems").

struct system_member_name : name_in<system_member_name> {};
struct system_member_colon : colon {};
struct system_member_application : name_in<system_member_application> {};
struct system_member_open : open_brace {};
struct system_member_close : close_brace {};
// A member's settings end at the system's next item too, so that a missing '}' is reported there.
struct member_setting
    : pg::seq<pg::not_at<pg::sor<top_level_start, kw_application_word, kw_connect_word>>,
              pg::sor<setting, pg::seq<pg::not_at<block_end>, pg::raise<not_a_setting>>>> {};
struct system_member_block
    : pg::if_must<system_member_open, pg::star<recover<member_setting, sync_statement>>, system_member_close> {};
struct system_member_semicolon : semicolon {};
struct system_member_end : pg::sor<system_member_semicolon, system_member_block> {};
struct system_member
    : pg::if_must<kw_application, system_member_name, system_member_colon, system_member_application,
                  system_member_end> {};

// Any number of dotted names here; sema asks for member.component.variable.
struct system_endpoint_first : name_in<system_endpoint_first> {};
struct system_endpoint_dot : member_dot {};
struct system_endpoint_part : name_in<system_endpoint_part> {};
struct system_endpoint_index_close : close_bracket {};
struct system_endpoint_index : pg::if_must<open_bracket, expression, system_endpoint_index_close> {};
template <typename Side>
struct system_endpoint
    : pg::seq<system_endpoint_first, pg::star<pg::if_must<system_endpoint_dot, system_endpoint_part>>,
              pg::opt<system_endpoint_index>> {};
struct system_connect_source : system_endpoint<system_connect_source> {};
struct system_connect_arrow : arrow {};
struct system_connect_destination : system_endpoint<system_connect_destination> {};
struct system_connect_semicolon : semicolon {};
struct system_connect
    : pg::if_must<kw_connect, system_connect_source, system_connect_arrow, system_connect_destination,
                  system_connect_semicolon> {};

// `application NAME {` is the next top-level application, after a system whose '}' is missing.
struct application_start : pg::seq<kw_application, identifier_word, sep, pg::one<'{'>> {};
struct not_a_system_item {};
struct system_item
    : pg::sor<pg::seq<pg::not_at<application_start>, system_member>, system_connect,
              pg::seq<pg::not_at<top_level_start>,
                      pg::sor<pg::seq<pg::at<reserved_word>, pg::raise<not_a_system_item>>, setting,
                              pg::seq<pg::not_at<block_end>, pg::raise<not_a_system_item>>>>> {};

struct system_name : name_in<system_name> {};
struct system_open : open_brace {};
struct system_close : close_brace {};
struct system_declaration
    : pg::if_must<kw_system, system_name, system_open, pg::star<recover<system_item, sync_statement>>,
                  system_close> {};

// ---------------------------------------------------------------------------
// A file (section 2).

struct not_a_declaration {};
struct top_level_item
    : pg::sor<import_declaration, function_declaration, model_declaration, application_declaration,
              system_declaration,
              pg::seq<pg::not_at<pg::eof>, pg::raise<not_a_declaration>>> {};

struct byte_order_mark : pg::string<'\xEF', '\xBB', '\xBF'> {};
struct file : pg::seq<pg::opt<byte_order_mark>, sep, pg::star<recover<top_level_item, sync_top_level>>, pg::eof> {};

}  // namespace cdpm::grammar

namespace tao::pegtl {

template <typename Name, typename Rule, typename Sync>
struct analyze_traits<Name, cdpm::grammar::recover<Rule, Sync>> : analyze_seq_traits<Rule> {};

template <typename Name, typename Rule>
struct analyze_traits<Name, cdpm::grammar::nest<Rule>> : analyze_seq_traits<Rule> {};

}  // namespace tao::pegtl
