#include "compiler/jit/emit_native.h"

#include <llvm/IR/Verifier.h>
#include <llvm/Support/raw_ostream.h>

#include <stdexcept>

#include "compiler/jit/compile_model.h"
#include "compiler/codegen/ir_emitter.h"
#include "compiler/codegen/model_plan.h"
#include "compiler/jit/native_code.h"

namespace cdpm::jit {

using codegen::AllChunks;
using codegen::ChunkedPlan;
using codegen::CodeSize;
using codegen::EmitModule;
using codegen::ModelPlan;
using codegen::ModuleContents;
using codegen::PlanModel;

llvm::Expected<std::string> EmitNative(const analysis::AnalysedModel& analysed, NativeOutput output,
                                       const SourceManager* sources) {
  ModelPlan plan = PlanModel(analysed, true, sources);
  ChunkedPlan chunks = ChunkPlan(plan, CompileOptions{}.chunk_budget);
  const jit::OptimizationLevel level = LevelForSize(CodeSize(plan, chunks));
  ModuleContents contents;
  contents.for_fast_selection = level == jit::OptimizationLevel::O0;
  contents.chunks = AllChunks(chunks);
  contents.entry_points = true;
  contents.metadata = true;
  contents.chunks_private = true;
  llvm::LLVMContext context;
  std::unique_ptr<llvm::Module> module = EmitModule(context, plan, chunks, contents);
  std::string text;
  llvm::raw_string_ostream stream(text);
  if (llvm::verifyModule(*module, &stream))
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "generated IR is invalid: %s", stream.str().c_str());
  if (output == NativeOutput::LlvmIr) {
    module->print(stream, nullptr);
    return stream.str();
  }
  return jit::EmitNativeFile(*module, output == NativeOutput::Assembly ? jit::NativeFileKind::Assembly
                                                                       : jit::NativeFileKind::Object,
                             level);
}

}  // namespace cdpm::jit
