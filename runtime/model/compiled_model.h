#pragma once

// The whole interface between the compiler and the runtime. The JIT fills it,
// so does a model compiled ahead of time (`cdpm emit --obj`), and so does a
// test's hand-written model. The runtime never sees an AST or an LLVM type.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cdpm/model_abi.h"

namespace cdpm::runtime {

// The C ABI of generated code (include/cdpm/model_abi.h, docs/abi.md).
using InitializeFn = cdpm_initialize_fn*;
using OdeRhsFn = cdpm_ode_rhs_fn*;
using DaeResidualFn = cdpm_dae_residual_fn*;
using OdeJacobianFn = cdpm_ode_jacobian_fn*;
using DaeJacobianFn = cdpm_dae_jacobian_fn*;
using OdeSparseJacobianFn = cdpm_ode_sparse_jacobian_fn*;
using DaeSparseJacobianFn = cdpm_dae_sparse_jacobian_fn*;

// The ABI's statuses by their C++ names.
enum ModelStatus : int {
  kModelOk = CDPM_MODEL_OK,
  kModelLoopSolveFailed = CDPM_MODEL_LOOP_SOLVE_FAILED,
  kModelSingularLoop = CDPM_MODEL_SINGULAR_LOOP,
  kModelNonFinite = CDPM_MODEL_NON_FINITE,
};

const char* ModelStatusText(int status);

// Compressed sparse column.
struct SparsityPattern {
  std::vector<std::int64_t> column_starts;  // n + 1 entries
  std::vector<std::int64_t> row_indices;    // nonzero count entries
  std::size_t nonzeros() const { return row_indices.size(); }
};

struct ResultColumn {
  // Input: a discrete variable, which the model holds in u (ZeroCrossing, WhenClause).
  enum class Source : std::uint8_t { Unknown, Output, Input } source = Source::Unknown;
  std::uint32_t index = 0;  // into y, out or u
  std::string name;
};

// A set of states the runtime chooses while the model runs (dynamic state
// selection after index reduction, docs/language.md "Index"). n candidates
// c_j are tied by m constraint rows with Jacobian G (m x n, row-major) with
// respect to their derivatives; k = n - m of them are the states. The model
// integrates k states s_i = sum_j A_ij c_j, with A (k x n, row-major) held in
// inputs; a valid choice makes each row of A a distinct unit vector e_j and
// leaves the other m columns of G (the dummies) nonsingular. Every position
// below is into the instance's y, u or out; `out` is filled by each Rhs,
// Residual or UpdateOutputs call. The runtime chooses A from G at the start
// values before the first step (runtime/manager/state_selection.h), so with
// the model's own A singular there, an ODE form must still fill G and the
// candidates' values (from their start guesses), returning its status.
inline constexpr std::uint32_t kNoStart = UINT32_MAX;

struct StateSet {
  std::vector<std::string> candidate_names;  // "x", "y"
  std::vector<std::string> constraint_names;  // the m rows: "lam.residual", "d/dt lam.residual"
  std::size_t constraint_count = 0;            // m
  std::vector<std::uint32_t> state_unknowns;   // y positions of s_1..s_k
  std::vector<std::uint32_t> value_outputs;       // out positions of c_j's values (n)
  std::vector<std::uint32_t> derivative_outputs;  // out positions of c_j's time derivatives (n)
  std::vector<std::uint32_t> jacobian_outputs;    // out positions of G, row-major (m x n)
  std::vector<std::uint32_t> selection_inputs;    // u positions of A, row-major (k x n)
  // out positions of the start values the user gave the candidates (kNoStart
  // where none): once the start is consistent, a dummy must still have it.
  std::vector<std::uint32_t> start_outputs;  // n
  // Higher is a better dummy: prefer it as a dummy where pivots are comparable.
  std::vector<int> dummy_preference;  // n
  std::size_t state_count() const { return state_unknowns.size(); }
  std::size_t candidate_count() const { return candidate_names.size(); }
};

// Events (docs/language.md "Events", docs/abi.md "Models with events").
// Every relation that can switch while the model runs (in a `when` condition,
// or in a continuous equation outside noEvent) reads its truth value from a
// memory slot in u, held between events, so that every evaluation between two
// events sees the same relations and the equations stay smooth. Its crossing
// function g, an output, says where the truth would change: the relation holds
// for g > 0 (strict) or g >= 0. A relation between `time` and values that only
// events change (parameters, discretes) is a time event: its output is the
// threshold time T instead, and the relation holds for time_sign * (t - T) > 0
// (or >= 0), so right after T it holds exactly when time_sign > 0.
struct ZeroCrossing {
  std::uint32_t function_output = 0;  // out position of g, or of T for a time event
  std::uint32_t memory_input = 0;     // u position of the truth value the evaluation reads: 1 or 0
  bool strict = true;
  double time_sign = 0;  // +1 or -1 for a time event; 0 for a state event
  std::string text;      // the relation as written: "h < 0"
  std::string location;  // "ball.cdpm:9:10" ("" when unknown)
  bool time_event() const { return time_sign != 0; }
};

// One assignment of a `when` block. Its value is an output the evaluation
// computes from the values before the event (every read in a `when` block is
// one), so between events it may be undefined: the runtime does not check
// action values for NaN until the event uses them.
struct WhenAction {
  enum class Kind : std::uint8_t { Reinit, Assign } kind = Kind::Reinit;
  std::uint32_t target = 0;        // Reinit: y position of the state; Assign: u position of the discrete
  std::uint32_t value_output = 0;  // out position of the new value
  std::string target_name;         // "v", "mode"
};

// `when C { ... }`: fires when C becomes true. Its condition, an output (1
// while C holds, else 0), is computed from the relations' memory slots, so it
// changes only at events.
struct WhenClause {
  std::uint32_t condition_output = 0;
  std::vector<WhenAction> actions;
  bool terminates = false;        // the block calls terminate(reason)
  std::string terminate_reason;
  std::string text;      // "when h < 0"
  std::string location;  // "ball.cdpm:9:5"
};

// An algebraic loop solved by Newton inside ode_rhs, as a failure names it.
struct NewtonLoop {
  std::vector<std::string> members;    // "vd", "i", "x.ddt"
  std::vector<std::string> equations;  // where each member's equation is, "diode.cdpm:12:5" ("" when unknown)
  std::vector<std::string> guesses;    // how to give each a start guess: "output vd(start = ...)"
};

// Work memory layout of a failing Newton loop's report (docs/abi.md), from
// CompiledModel::loop_report_offset: the loop's number + 1 (0: none), the
// iterations done, 1 when the line search found no decrease (else 0), then
// the members at the last accepted iterate and their residuals there.
inline constexpr std::size_t kLoopReportHeader = 3;

struct CompiledModel {
  std::string name;
  bool dae = false;  // true: dae_residual is the model; false: ode_rhs is

  std::size_t parameter_count = 0;    // user-visible parameters
  std::size_t parameter_storage = 0;  // parameters plus derived slots: the length of p
  std::size_t unknown_count = 0;      // length of y (and yp)
  std::size_t input_count = 0;
  std::size_t output_count = 0;
  std::size_t work_size = 0;  // doubles of work memory each instance owns (docs/abi.md)

  std::vector<std::string> parameter_names;
  std::vector<std::string> unknown_names;
  std::vector<std::string> input_names;
  std::vector<std::string> output_names;
  std::vector<double> differential_ids;  // DAE: 1 for a differential unknown, 0 for an algebraic one
  std::vector<ResultColumn> columns;     // the CSV columns after `time`, in order
  // Per unknown: where its equation is ("file:line:col", "" when unknown) and
  // how to give it a start guess ("algebraic z = ...", "output vd(start = ...)").
  std::vector<std::string> unknown_equations;
  std::vector<std::string> unknown_guesses;
  std::vector<NewtonLoop> newton_loops;  // by LoopSolve::newton_number
  std::size_t loop_report_offset = 0;    // into the work memory; meaningful when newton_loops is not empty

  InitializeFn initialize = nullptr;
  OdeRhsFn ode_rhs = nullptr;
  DaeResidualFn dae_residual = nullptr;
  OdeJacobianFn ode_jacobian = nullptr;  // null: the runtime differences numerically
  DaeJacobianFn dae_jacobian = nullptr;
  OdeSparseJacobianFn ode_sparse_jacobian = nullptr;
  DaeSparseJacobianFn dae_sparse_jacobian = nullptr;
  SparsityPattern jacobian_pattern;
  std::vector<StateSet> state_sets;  // empty unless index reduction needed a run-time state choice
  std::vector<ZeroCrossing> crossings;   // empty for a model without events
  std::vector<WhenClause> when_clauses;
  // u positions of the discrete variables (changed only by events), in declaration order.
  std::vector<std::uint32_t> discrete_inputs;
  bool has_events() const { return !crossings.empty() || !when_clauses.empty(); }
  // How many values of `source` a column or a route may index: unknowns, outputs or inputs.
  std::size_t SourceCount(ResultColumn::Source source) const {
    switch (source) {
      case ResultColumn::Source::Unknown: return unknown_count;
      case ResultColumn::Source::Output: return output_count;
      case ResultColumn::Source::Input: return input_count;
    }
    return 0;
  }

  std::shared_ptr<const void> code_owner;  // keeps generated code alive as long as the model
};

}  // namespace cdpm::runtime
