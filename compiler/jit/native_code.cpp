#include "compiler/jit/native_code.h"

#include <llvm/Analysis/CGSCCPassManager.h>
#include <llvm/Analysis/LoopAnalysisManager.h>
#include <llvm/IR/LegacyPassManager.h>
#include <llvm/IR/PassManager.h>
#include <llvm/MC/TargetRegistry.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/Host.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/ADT/SmallVector.h>
#include <llvm/Support/raw_ostream.h>

#include <mutex>

namespace cdpm::jit {

llvm::Error InitializeHostTarget() {
  static std::once_flag once;
  static bool failed = false;
  std::call_once(once, [] {
    failed = llvm::InitializeNativeTarget() || llvm::InitializeNativeTargetAsmPrinter() ||
             llvm::InitializeNativeTargetAsmParser();
  });
  if (failed) return llvm::createStringError(llvm::inconvertibleErrorCode(), "the host target is not available");
  return llvm::Error::success();
}

llvm::CodeGenOpt::Level CodeGenLevel(OptimizationLevel level) {
  switch (level) {
    case OptimizationLevel::O0: return llvm::CodeGenOpt::None;
    case OptimizationLevel::O1: return llvm::CodeGenOpt::Less;
    case OptimizationLevel::O2: return llvm::CodeGenOpt::Default;
  }
  return llvm::CodeGenOpt::Default;
}

llvm::Expected<std::unique_ptr<llvm::TargetMachine>> CreateHostTargetMachine(OptimizationLevel level) {
  if (llvm::Error error = InitializeHostTarget()) return error;
  std::string triple = llvm::sys::getProcessTriple();
  std::string message;
  const llvm::Target* target = llvm::TargetRegistry::lookupTarget(triple, message);
  if (!target) return llvm::createStringError(llvm::inconvertibleErrorCode(), message);
  llvm::TargetOptions options;
  std::unique_ptr<llvm::TargetMachine> machine(target->createTargetMachine(
      triple, llvm::sys::getHostCPUName(), "", options, llvm::Reloc::PIC_, llvm::None, CodeGenLevel(level)));
  if (!machine) return llvm::createStringError(llvm::inconvertibleErrorCode(), "cannot create a target machine");
  return machine;
}

void OptimizeModule(llvm::Module& module, llvm::TargetMachine& machine, OptimizationLevel level) {
  if (level == OptimizationLevel::O0) return;
  llvm::LoopAnalysisManager loops;
  llvm::FunctionAnalysisManager functions;
  llvm::CGSCCAnalysisManager cgscc;
  llvm::ModuleAnalysisManager modules;
  llvm::PassBuilder builder(&machine);
  builder.registerModuleAnalyses(modules);
  builder.registerCGSCCAnalyses(cgscc);
  builder.registerFunctionAnalyses(functions);
  builder.registerLoopAnalyses(loops);
  builder.crossRegisterProxies(loops, functions, cgscc, modules);
  llvm::ModulePassManager pipeline = builder.buildPerModuleDefaultPipeline(
      level == OptimizationLevel::O1 ? llvm::OptimizationLevel::O1 : llvm::OptimizationLevel::O2);
  pipeline.run(module, modules);
}

llvm::Expected<std::string> EmitNativeFile(llvm::Module& module, NativeFileKind kind, OptimizationLevel level) {
  auto machine = CreateHostTargetMachine(level);
  if (!machine) return machine.takeError();
  module.setTargetTriple((*machine)->getTargetTriple().str());
  module.setDataLayout((*machine)->createDataLayout());
  OptimizeModule(module, **machine, level);
  llvm::SmallVector<char, 0> bytes;
  llvm::raw_svector_ostream stream(bytes);
  llvm::legacy::PassManager passes;
  auto file_type = kind == NativeFileKind::Assembly ? llvm::CGFT_AssemblyFile : llvm::CGFT_ObjectFile;
  if ((*machine)->addPassesToEmitFile(passes, stream, nullptr, file_type))
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "the target cannot emit this file type");
  passes.run(module);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace cdpm::jit
