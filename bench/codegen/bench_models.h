#pragma once

// The benchmark models as .cdpm source, and the whole pipeline from source
// to a CompiledModel, timed by stage.

#include <string>

#include "compiler/jit/compile_model.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::bench {

std::string HiresSource();
std::string PolluSource();
// x[i]' = k (x[i-1] - 2 x[i] + x[i+1]) - c x[i]^3, ends held at zero.
std::string ChainSource(int states);
// `states` scalar states with one scalar equation each, no arrays or loops.
// All but the first equation are one computation, one state further on each
// time, so code generation folds them into a loop.
std::string FlatSource(int states);
// The same, but each equation has its own coefficient, so that no two are
// alike and every equation is compiled on its own.
std::string DistinctFlatSource(int states);

struct StageSeconds {
  double front_end = 0, analysis = 0, codegen = 0, first_call = 0;
  double cpu = 0;  // process CPU time of all four, every thread included
  jit::CompileStatistics compile;
  double total() const { return front_end + analysis + codegen + first_call; }
};

// Loads, analyses and JIT-compiles the only model of `source`, then calls
// initialize and ode_rhs once. Throws std::runtime_error on any failure.
// `level`: -1 chooses by model size, 0, 1 or 2 forces O0, O1 or O2.
runtime::CompiledModel CompileSource(const std::string& source, StageSeconds* seconds = nullptr,
                                     unsigned threads = 2, int level = -1, bool jacobians = true);

}  // namespace cdpm::bench
