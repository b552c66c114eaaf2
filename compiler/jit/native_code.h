#pragma once

// Native code for the host: target set-up, the optimisation pipeline and
// ahead-of-time emission of assembly or object files.

#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>
#include <llvm/Target/TargetMachine.h>

#include <memory>
#include <string>

namespace cdpm::jit {

enum class OptimizationLevel { O0, O1, O2 };

// Registers the host target with LLVM once per process.
llvm::Error InitializeHostTarget();

// The instruction selection and register allocation effort of `level`.
llvm::CodeGenOpt::Level CodeGenLevel(OptimizationLevel level);

llvm::Expected<std::unique_ptr<llvm::TargetMachine>> CreateHostTargetMachine(OptimizationLevel level);

// Runs the standard per-module pipeline of `level` on `module`.
void OptimizeModule(llvm::Module& module, llvm::TargetMachine& machine, OptimizationLevel level);

enum class NativeFileKind { Assembly, Object };

// Optimises `module` and returns its assembly text or object file bytes.
llvm::Expected<std::string> EmitNativeFile(llvm::Module& module, NativeFileKind kind, OptimizationLevel level);

}  // namespace cdpm::jit
