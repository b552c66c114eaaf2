#pragma once

// Compiles an analysed model to native code in this process (LLVM ORC JIT)
// and returns the runtime's CompiledModel, whose code_owner keeps the code alive.

#include <llvm/Support/Error.h>

#include <cstddef>
#include <optional>

#include "compiler/analysis/analysed_model.h"
#include "compiler/jit/native_code.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::jit {

// Where the compile time went, for benchmarks (seconds are wall time).
struct CompileStatistics {
  double plan_seconds = 0, emit_seconds = 0, native_seconds = 0;
  std::size_t expression_nodes = 0, chunks = 0, modules = 0, ir_instructions = 0;
  jit::OptimizationLevel level = jit::OptimizationLevel::O2;
};

struct CompileOptions {
  unsigned threads = 2;                          // IR emission and native compilation
  std::size_t chunk_budget = 4000;               // expression nodes per generated function
  std::optional<jit::OptimizationLevel> level;   // unset: chosen by model size
  // Jacobians cost compile time that grows with their nonzeros (a chain of
  // n derivatives has n^2/2); leave them out when no algorithm uses them.
  bool jacobians = true;
  // Uniform runs of equations, as `for` loops over arrays write them, become loops.
  bool reroll = true;
  CompileStatistics* statistics = nullptr;  // filled in when set
  // Where the equations are, for the failure messages' "file:line:col"; none when null.
  const SourceManager* sources = nullptr;
};

// The optimisation level for a model of `nodes` expression nodes (equations
// and Jacobian). Below 50,000 nodes O2, whose code matches hand-written -O2
// C++; from there O0 (no IR passes, fast instruction selection and register
// allocation), which compiles 7 to 9 times faster and whose calls are 1.2 to
// 1.6 times slower. O1 saves little over O2: its back end does the same work.
// Measured (CPU seconds, source to first call, distinct flat model with
// Jacobians, 2 threads): 20k nodes O2 0.93, O0 0.12; 200k nodes O2 8.8,
// O1 6.1, O0 1.0. `nodes` is counted after folding, so uniform models, whose
// loops O0 would slow 6.7 times, get O2. See docs/architecture.md.
jit::OptimizationLevel LevelForSize(std::size_t nodes);

llvm::Expected<runtime::CompiledModel> CompileModel(const analysis::AnalysedModel& analysed,
                                                    const CompileOptions& options = {});

}  // namespace cdpm::jit
