#pragma once

// The lowering of an analysed model into straight-line steps over flat
// arrays: what each generated function computes, where every value lives,
// and which parameter-only subexpressions are hoisted into derived slots.
// Everything LLVM-specific happens later, in the emitter.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/analysis/analysed_model.h"
#include "compiler/diagnostics/source_manager.h"
#include "compiler/ir/expr_graph.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::codegen {

// The arrays a generated function sees. F is ydot (ODE) or res (DAE); Work
// is the instance's work memory (work_layout.h), of which steps write only
// the Newton start guesses.
enum class Buffer : std::uint8_t { Y, Yp, P, U, F, Out, Scratch, Jac, Work };

struct Slot {
  Buffer buffer = Buffer::Y;
  std::uint32_t index = 0;
};

// target = value + cj * cj_term (cj_term only in DAE Jacobians).
struct Assignment {
  Slot target;
  ir::ExprId value = ir::kNoExpr;
  ir::ExprId cj_term = ir::kNoExpr;
  ir::ExprId defines = ir::kNoExpr;  // the leaf that now holds this value, reused by later steps
  std::int64_t unless_preset = -1;   // index into `preset`: skip the step when that flag is set
};

// Solves the algebraic loop members = rhs(members) inside the evaluation.
struct LoopSolve {
  enum class Mode : std::uint8_t {
    Elimination,  // members[i] = solutions[i], unless determinant == 0
    Linear,       // members = matrix^-1 vector (LU with partial pivoting)
    Newton,       // members -= matrix^-1 vector until the step is small; vector is the residual
  } mode = Mode::Newton;
  std::vector<Slot> members;
  std::vector<ir::ExprId> matrix;  // row-major n x n
  std::vector<ir::ExprId> vector;
  std::vector<ir::ExprId> solutions;
  ir::ExprId determinant = ir::kNoExpr;
  std::uint32_t id = 0;
  // Newton only: where its start guess (its last solution) lives in the work
  // memory, and its number in CompiledModel::newton_loops, which a failure
  // report names.
  std::uint32_t guess_offset = 0;
  std::uint32_t newton_number = 0;
  // Linear only: members and vector hold this many systems with the one
  // matrix, one column of members.size() / columns entries after another.
  std::uint32_t columns = 1;
};

// The same assignments repeated `count` times over evenly spaced slots, as a
// uniform `for` loop over arrays produces them. Iteration k runs `body` with
// every slot in `moving` (a leaf or a derived parameter of `body`) and the
// target of body[r] displaced by k times its stride; every other slot stays.
struct Repetition {
  std::vector<Assignment> body;
  std::vector<std::int64_t> target_strides;                  // one per body assignment
  std::vector<std::pair<ir::ExprId, std::int64_t>> moving;  // sorted by id
  std::uint32_t count = 0;
};

// Loops and repetitions are rare and large, assignments many and small: the
// first two live out of line, so a huge model's steps stay compact.
struct Step {
  enum class Kind : std::uint8_t { Assign, Loop, Repeat } kind = Kind::Assign;
  Assignment assign;                         // Kind::Assign
  std::shared_ptr<const LoopSolve> loop;     // Kind::Loop
  std::shared_ptr<const Repetition> repeat;  // Kind::Repeat
};

struct ModelPlan {
  runtime::CompiledModel shell;  // metadata only: no function pointers
  std::string symbol_prefix;     // cdpm_<Model>_
  ir::ExprGraph graph;           // the model's graph, grown with derivatives
  std::size_t scratch_count = 0;
  std::size_t guess_count = 0;  // doubles of Newton start guesses, loop after loop (LoopSolve::guess_offset)

  // Where each leaf's value lives, by the leaf's index. Defined leaves past
  // the model's own hold the Jacobian's loop sensitivities d member / d y.
  std::vector<Slot> state_value, state_derivative, algebraic_value, defined_value;
  // Derived parameter slot k (p[parameter_count + k]) holds derived[k];
  // derived_slot maps a node id back to k (kNotDerived for the rest).
  static constexpr std::uint32_t kNotDerived = UINT32_MAX;
  std::vector<ir::ExprId> derived;
  std::vector<std::uint32_t> derived_slot;

  std::vector<Step> initialize;  // parameters, derived slots, unknowns, inputs, Newton start guesses
  std::vector<Step> evaluate;    // ode_rhs or dae_residual, outputs included
  std::vector<Step> jacobian;    // loop sensitivities, then sparse values, after `evaluate` has run
  bool has_jacobian = false;     // false when planned without Jacobians
  std::vector<std::int64_t> dense_positions;  // column-major index of each nonzero

  Slot LeafSlot(const ir::Node& leaf) const;
  // Where code reads the value of node `id` from: a leaf's slot or, when
  // `derived_in_slots`, a derived parameter's; nothing for constants, time
  // and values computed in place.
  std::optional<Slot> ReadSlot(ir::ExprId id, bool derived_in_slots) const;
};

// Without `with_jacobians` the plan has no Jacobian steps; the runtime then
// differences numerically if an algorithm needs one. With `sources`, the
// failure messages' metadata says where each equation is ("file:line:col").
ModelPlan PlanModel(const analysis::AnalysedModel& analysed, bool with_jacobians = true,
                    const SourceManager* sources = nullptr);

// Splits steps into chunks of about `budget` expression nodes each, so that
// no generated function grows too large for instruction selection. The
// chunks are views of `steps`.
std::vector<std::span<const Step>> SplitIntoChunks(const ir::ExprGraph& graph, std::span<const Step> steps,
                                                   std::size_t budget);

// Expression nodes reachable from the steps (a size measure of the code).
std::size_t CountNodes(const ir::ExprGraph& graph, std::span<const Step> steps);

}  // namespace cdpm::codegen
