#pragma once

// Equation analysis's output, which code generation consumes: the model's
// class, its loops, and how each evaluation is to be computed.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compiler/ir/resolved_model.h"
#include "compiler/symbolic/loop_matrix.h"

namespace cdpm::analysis {

enum class ModelClass : std::uint8_t { Ode, OdeWithLoop, Dae };

// "ODE", "ODE with algebraic loop" or "DAE", as `cdpm check` prints them.
std::string_view ModelClassName(ModelClass model_class);

// A node of the dependency graph: a `.ddt` target or an output/var; in the
// ODE form of a DAE also an algebraic, which the evaluation solves for.
struct NodeRef {
  enum class Kind : std::uint8_t { Derivative, Defined, Algebraic } kind = Kind::Derivative;
  std::uint32_t index = 0;  // into ResolvedModel::states, ::defined or ::algebraics

  friend bool operator==(const NodeRef&, const NodeRef&) = default;
};

// The leaf operation that reads a node's value: Op::Derivative, Op::Defined or Op::Algebraic.
inline ir::Op LeafOp(NodeRef ref) {
  switch (ref.kind) {
    case NodeRef::Kind::Derivative: return ir::Op::Derivative;
    case NodeRef::Kind::Defined: return ir::Op::Defined;
    case NodeRef::Kind::Algebraic: return ir::Op::Algebraic;
  }
  return ir::Op::Derivative;
}

// One strongly connected component of two or more nodes, or a node reading itself.
struct AlgebraicLoop {
  std::vector<NodeRef> members;  // in declaration order: `.ddt` targets by state, then defined values
  // A cycle through the loop, as positions in `members`: members[cycle[0]]'s
  // equation reads members[cycle[1]], ..., and the last one reads members[cycle[0]].
  // Covers every member when the loop is a ring; may be shorter otherwise.
  std::vector<std::uint32_t> cycle;
  // (i, j): members[i]'s equation reads members[j]. Sorted, no duplicates.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> incidence;
  bool linear = false;  // every member enters every member's equation affinely
};

// How a loop block is computed inside EvaluateDiffEquations (SolverType ODE).
enum class LoopSolve : std::uint8_t {
  None,                 // not a loop: members[0] = rhs[0]
  SymbolicElimination,  // linear, small: members[i] = solution[i]; fails when determinant == 0
  DenseLu,              // linear: solve matrix * x = vector by LU with partial pivoting
  Newton,               // nonlinear: Newton on vector(x) = 0 with Jacobian matrix(x)
};

using symbolic::MatrixEntry;

// ODE form: one block of the block-lower-triangular order. A block reads only
// its own members and the members of earlier blocks.
struct EvaluationBlock {
  std::vector<NodeRef> members;
  std::vector<ir::ExprId> rhs;  // rhs[i] defines members[i]; empty when `residuals` is not
  // The ODE form of a DAE: the block solves residuals(members) = 0, residuals[i]
  // being the equation matched to members[i] as F = 0 (`x.ddt = e` as x.ddt - e,
  // `x.residual = e` as e). Such a block is always solved (is_loop), even of one member.
  std::vector<ir::ExprId> residuals;
  bool is_loop = false;
  bool linear = false;
  std::uint32_t loop = UINT32_MAX;  // index into AnalysedModel::loops when is_loop and `rhs` is used

  // The loop-solving plan, filled for SolverType ODE only. The expressions read
  // the members' own Op::Derivative / Op::Defined leaves, so they are evaluated
  // with the members' current values stored in their slots.
  LoopSolve solve = LoopSolve::None;
  // SymbolicElimination and DenseLu: matrix * x = vector, where x are the
  // members and neither matrix nor vector reads a member.
  // Newton: vector[i] = members[i] - rhs[i] (or residuals[i]) is the residual,
  // and matrix its Jacobian d vector[i] / d members[j] (structural non-zeros
  // only). Start from the members' values at the previous evaluation (at the
  // first, their variables' start guesses: an algebraic's start, a state's
  // `ddt`; 0 without one).
  std::vector<MatrixEntry> matrix;
  std::vector<ir::ExprId> vector;
  // SymbolicElimination: solution[i] is members[i]'s value (Cramer's rule), valid
  // only when `determinant` (of matrix) is non-zero.
  std::vector<ir::ExprId> solution;
  ir::ExprId determinant = ir::kNoExpr;
};

// DAE form: where each entry of y (and yp) comes from.
struct DaeUnknown {
  enum class Kind : std::uint8_t {
    State,      // states[index]; differential (id 1)
    Algebraic,  // algebraics[index]; algebraic (id 0)
    Defined,    // defined[index], promoted to an algebraic unknown because it is in a loop
  } kind = Kind::State;
  std::uint32_t index = 0;
  bool differential() const { return kind == Kind::State; }
};

enum class EvaluationForm : std::uint8_t { Ode, Dae };

struct AnalysedModel {
  ir::ResolvedModel model;  // its graph may have grown with residual forms and loop plans
  ModelClass model_class = ModelClass::Ode;
  std::vector<AlgebraicLoop> loops;  // ODE-form loops, as reported; empty for a DAE
  ir::SolverType solver_type = ir::SolverType::Auto;
  EvaluationForm form = EvaluationForm::Ode;
  // 0: an ODE or implicit ODE; 1: index-1 DAE; above 1: the index of a DAE
  // `model` holds the index-1 reduction of.
  int structural_index = 0;

  // Ode form: every `.ddt` and defined node, in evaluation order; for a DAE
  // (SolverType ODE) also every algebraic, y holding the states only.
  std::vector<EvaluationBlock> blocks;

  // Dae form: residuals[i] = 0 is the equation belonging to unknowns[i]. The
  // order is states, then algebraics, then promoted defined values. Defined
  // values that are not promoted are computed first, in `explicit_blocks`
  // order (acyclic single-member blocks), from y (promoted ones included), yp,
  // p, u and t.
  std::vector<DaeUnknown> unknowns;
  std::vector<ir::ExprId> residuals;
  std::vector<EvaluationBlock> explicit_blocks;
};

}  // namespace cdpm::analysis
