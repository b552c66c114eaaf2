#pragma once

// Ahead-of-time output for `cdpm emit`: the whole model in one LLVM module,
// printed as IR, assembly, or an object file that exports the C ABI.
//
// Symbols of a model M (the signatures of runtime/model/compiled_model.h):
//   int cdpm_M_initialize(...), cdpm_M_ode_rhs(...) or cdpm_M_dae_residual(...),
//   and, when the model has a symbolic Jacobian, cdpm_M_ode_jacobian and
//   cdpm_M_ode_sparse_jacobian (or the dae_ pair).
//   const int64_t cdpm_M_is_dae, _parameter_count, _parameter_storage,
//   _unknown_count, _input_count, _output_count, _has_jacobian, _jacobian_nonzeros;
//   const int64_t cdpm_M_jacobian_column_starts[], cdpm_M_jacobian_row_indices[];
//   const double cdpm_M_differential_ids[];
//   const char* const cdpm_M_parameter_names[], _unknown_names[], _input_names[],
//   _output_names[] (each ends with a null pointer).
// Models with a solved algebraic loop of two or more members call
// cdpm_solve_dense: link libcdpm_codegen_support.a. Link libm always.
// The entry points use module buffers for large work arrays, so one model's
// functions must not run concurrently on several threads when they are large.

#include <llvm/Support/Error.h>

#include <string>

#include "compiler/analysis/analysed_model.h"

namespace cdpm::jit {

enum class NativeOutput { LlvmIr, Assembly, Object };

// Returns the text (IR, assembly) or bytes (object) of the compiled model.
llvm::Expected<std::string> EmitNative(const analysis::AnalysedModel& analysed, NativeOutput output);

}  // namespace cdpm::jit
