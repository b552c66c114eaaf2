#pragma once

// Ahead-of-time output for `cdpm emit`: the whole model in one LLVM module,
// printed as IR, assembly, or an object file that exports the C ABI of
// include/cdpm/model_abi.h. docs/abi.md lists every symbol, the work memory,
// the threading rules and what to link.

#include <llvm/Support/Error.h>

#include <string>

#include "compiler/analysis/analysed_model.h"

namespace cdpm::jit {

enum class NativeOutput { LlvmIr, Assembly, Object };

// Returns the text (IR, assembly) or bytes (object) of the compiled model.
// With `sources`, the loop metadata says where each equation is.
llvm::Expected<std::string> EmitNative(const analysis::AnalysedModel& analysed, NativeOutput output,
                                       const SourceManager* sources = nullptr);

}  // namespace cdpm::jit
