#pragma once

// Semantic analysis's output: flat scalar unknowns (arrays expanded, loops
// unrolled, functions inlined, consts folded) and equations over ExprGraph ids.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostics/source_manager.h"
#include "compiler/ir/expr_graph.h"

namespace cdpm::ir {

// Discrete: a value only events change, held in u as an input is (it lives
// in ResolvedModel::inputs and Op::Input reads it).
enum class VarKind : std::uint8_t { Parameter, Input, State, Algebraic, Output, Var, Discrete };

struct Variable {
  std::string name;  // "theta", or "T[3]" for an array element
  VarKind kind = VarKind::Var;
  SourceSpan span;   // the declared name
  // Parameter default, input default, state or algebraic start value: an
  // expression over constants and parameters, evaluated before the run. For
  // an output or var, the `start` attribute (kNoExpr without one): the guess
  // where the value is solved for, in an algebraic loop.
  ExprId start = kNoExpr;
  bool start_given = false;    // the user wrote it: not §4.1's default of 0
  ExprId ddt_guess = kNoExpr;  // state attribute `ddt`
  ExprId min = kNoExpr, max = kNoExpr, nominal = kNoExpr;
  std::string unit;
  std::string description;
  std::string array_name;   // "T" for "T[3]", empty for a scalar
  std::int64_t element = -1;  // 3 for "T[3]"
  // False for unknowns the compiler introduces (index reduction's dummy
  // derivatives): they are solved for but are not columns of the results.
  bool in_results = true;
};

enum class EquationForm : std::uint8_t {
  Derivative,  // states[target].ddt = rhs
  Residual,    // 0 = rhs, belonging to the state or algebraic `target` (target_kind says which)
  Definition,  // defined[target] = rhs
};

struct Equation {
  EquationForm form = EquationForm::Definition;
  VarKind target_kind = VarKind::Var;
  std::uint32_t target = 0;
  ExprId rhs = kNoExpr;
  SourceSpan span;         // the whole equation
  SourceSpan target_span;  // its left-hand side
};

// A choice of states index reduction leaves to the run (runtime::StateSet):
// k = candidates - constraint_count states s_i = sum_j A_ij c_j are
// integrated, with A held in inputs, and the outputs give the candidates'
// values, their derivatives and the constraint Jacobian G (row-major).
struct StateSetInfo {
  std::vector<std::string> candidate_names;
  std::vector<std::string> constraint_names;
  std::uint32_t constraint_count = 0;
  std::vector<std::uint32_t> states;  // into states
  std::vector<std::uint32_t> value_outputs, derivative_outputs, jacobian_outputs;  // into defined
  std::vector<std::uint32_t> selection_inputs;  // into inputs, row-major k x n
  std::vector<std::uint32_t> start_outputs;     // into defined: a candidate's given start value, or UINT32_MAX
  std::vector<int> dummy_preference;            // higher: rather a dummy
};

// One statement of a `when` block (docs/language.md "Events"). `value` is
// read with the values before the event: sema has replaced pre(y) by y.
struct WhenAction {
  enum class Kind : std::uint8_t { Reinit, Assign, Terminate } kind = Kind::Reinit;
  std::uint32_t target = 0;   // Reinit: into states; Assign: into inputs (a Discrete)
  ExprId value = kNoExpr;     // Reinit, Assign
  std::string reason;         // Terminate
  SourceSpan span;
  // After event lowering: the hidden output (into defined) that holds `value`.
  std::uint32_t value_output = UINT32_MAX;
};

struct WhenClause {
  ExprId condition = kNoExpr;  // truth-valued; after event lowering it reads relation memory only
  std::vector<WhenAction> actions;
  SourceSpan span;            // the `when` keyword to the closing brace
  SourceSpan condition_span;
  // After event lowering: the hidden output (into defined) that holds the condition.
  std::uint32_t condition_output = UINT32_MAX;
};

// A relation that can switch while the model runs, after event lowering
// (runtime::ZeroCrossing): the equations read its truth from the Discrete
// input `memory_input`; the hidden output `function_output` is its crossing
// function g (true for g > 0, or g >= 0 when not strict), or for a time
// event the threshold time T (true for time_sign * (t - T) > 0 or >= 0).
struct CrossingInfo {
  std::uint32_t function_output = 0;  // into defined
  std::uint32_t memory_input = 0;     // into inputs
  bool strict = true;
  double time_sign = 0;  // +1 or -1 for a time event, 0 for a state event
  std::string text;      // the relation as written
  SourceSpan span;
};

struct ResolvedModel {
  std::string name;
  std::string description;
  SourceSpan span;  // the model's name
  bool in_main_file = true;
  ExprGraph graph;
  std::vector<Variable> parameters;  // Op::Parameter indexes these
  std::vector<Variable> inputs;      // Op::Input
  std::vector<Variable> states;      // Op::State, Op::Derivative
  std::vector<Variable> algebraics;  // Op::Algebraic
  std::vector<Variable> defined;     // Op::Defined: outputs and vars in declaration order
  std::vector<std::uint32_t> parameter_order;  // parameters in the order their defaults evaluate
  std::vector<Equation> equations;
  std::vector<StateSetInfo> state_sets;  // index reduction's run-time state choices
  std::vector<WhenClause> when_clauses;  // in source order
  std::vector<CrossingInfo> crossings;   // filled by event lowering
};

enum class SolverType : std::uint8_t { Auto, Ode, Dae };

struct PropertySetting {
  std::string name;  // canonical CDPSim name, such as RelativeTolerance
  double value = 0;
  SourceSpan span;
};

struct IntegratorChoice {
  std::string algorithm;  // canonical name, such as DormandPrince
  std::vector<PropertySetting> properties;
  SourceSpan span;
};

// A component's override of a parameter, start value or input default.
struct Override {
  std::string target;  // variable name, such as "l" or "T[3]"
  double value = 0;
  SourceSpan span;
};

struct Component {
  std::string name;
  std::uint32_t model = 0;  // index into Program::models
  SolverType solver_type = SolverType::Auto;
  SourceSpan solver_type_span;  // invalid when the component does not set SolverType
  std::vector<Override> overrides;
  SourceSpan span;
};

struct SignalEnd {
  std::uint32_t component = 0;
  VarKind kind = VarKind::Output;  // Output, State or Algebraic at the source; Input at the destination
  std::uint32_t index = 0;
};

struct Connection {
  SignalEnd from;
  SignalEnd to;
  SourceSpan span;
};

struct Application {
  std::string name;
  SourceSpan span;
  bool in_main_file = true;
  double time_step = 0.001;
  double fs = 100;
  bool adaptive_time_step = false;
  double stop_time = 10;
  std::optional<IntegratorChoice> ode_integrator;  // unnamed: RungeKutta4
  std::optional<IntegratorChoice> dae_integrator;  // unnamed: IDA
  std::vector<Component> components;
  std::vector<Connection> connections;
};

// An application placed in a system: `application plant : Plant { rank = 1; }`.
struct SystemMember {
  std::string name;                  // prefixes its result columns: "plant.motor.speed"
  std::uint32_t application = 0;     // index into Program::applications
  std::optional<std::uint32_t> rank;  // the MPI rank it runs on; none: round robin
  SourceSpan span;
};

// One end of a connection between two applications of a system.
struct SystemSignalEnd {
  std::uint32_t member = 0;  // index into System::members
  SignalEnd signal;          // its component and variable, as in that application's connections
};

struct SystemConnection {
  SystemSignalEnd from;
  SystemSignalEnd to;
  SourceSpan span;
};

// `system NAME { fs = ...; StopTime = ...; application ...; connect ...; }`:
// applications that run on their own between synchronisation instants every
// 1/fs, where the routed values cross (docs/systems.md).
struct System {
  std::string name;
  SourceSpan span;
  bool in_main_file = true;
  double fs = 100;        // Hz; every member's cycle divides 1/fs
  double stop_time = 10;  // replaces every member's StopTime
  std::vector<SystemMember> members;
  std::vector<SystemConnection> connections;
};

struct Program {
  std::vector<ResolvedModel> models;
  std::vector<Application> applications;
  std::vector<System> systems;
};

}  // namespace cdpm::ir
