#pragma once

// Turns a ModelPlan into LLVM IR. Each chunk of steps becomes one function of
// a uniform internal signature; the entry points with the C ABI of
// runtime/model/compiled_model.h call the chunks in order and stop at the
// first failing status.

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include <memory>
#include <string>
#include <vector>

#include "compiler/codegen/model_plan.h"

namespace cdpm::codegen {

// The name of the helper that solves a dense linear system for loops of two
// or more members (compiler/codegen/dense_solve.h); objects that contain
// such loops need it at link time.
inline constexpr const char* kDenseSolveSymbol = "cdpm_solve_dense";

// The chunks of each group, as views of the plan's steps or of the folded
// ones kept here; moving keeps the views valid, copying would not.
struct ChunkedPlan {
  ChunkedPlan() = default;
  ChunkedPlan(ChunkedPlan&&) = default;
  ChunkedPlan& operator=(ChunkedPlan&&) = default;
  ChunkedPlan(const ChunkedPlan&) = delete;
  ChunkedPlan& operator=(const ChunkedPlan&) = delete;

  std::vector<Step> folded_evaluate, folded_jacobian;
  std::vector<std::span<const Step>> initialize, evaluate, jacobian;
};

// With `reroll`, uniform runs of evaluate and Jacobian steps become loops (compiler/codegen/reroll.h).
ChunkedPlan ChunkPlan(const ModelPlan& plan, std::size_t budget, bool reroll = true);

enum class ChunkGroup { Initialize, Evaluate, Jacobian };
struct ChunkRef {
  ChunkGroup group = ChunkGroup::Evaluate;
  std::size_t index = 0;
};

struct ModuleContents {
  std::vector<ChunkRef> chunks;  // defined here; the rest are declared
  bool entry_points = false;     // the C ABI functions
  bool metadata = false;         // counts, names and the sparsity pattern as data, for `emit --obj`
  bool chunks_private = false;   // true when the whole model is in this one module
  // Compiled at O0: chunks are marked "no-builtins", because fast instruction
  // selection leaves every call to a function LLVM knows (sin, cos, ...) to
  // the slow selector, one call at a time.
  bool for_fast_selection = false;
};

std::unique_ptr<llvm::Module> EmitModule(llvm::LLVMContext& context, const ModelPlan& plan, const ChunkedPlan& chunks,
                                         const ModuleContents& contents);

// Every chunk of every group.
std::vector<ChunkRef> AllChunks(const ChunkedPlan& chunks);

// Expression nodes of the generated evaluation and Jacobian code, a folded
// run counted once: what decides how long instruction selection takes.
std::size_t CodeSize(const ModelPlan& plan, const ChunkedPlan& chunks);

// The symbol of a chunk's function; external unless its module has the entry points.
std::string ChunkName(const ModelPlan& plan, ChunkRef ref);

struct EntryPointNames {
  std::string initialize, ode_rhs, dae_residual, ode_jacobian, ode_sparse_jacobian, dae_jacobian, dae_sparse_jacobian;
};
// The names of the entry points the plan has; absent ones are empty.
EntryPointNames EntryPoints(const ModelPlan& plan);

}  // namespace cdpm::codegen
