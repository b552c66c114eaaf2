#include "compiler/jit/jit_session.h"

#include <llvm/ExecutionEngine/JITLink/EHFrameSupport.h>
#include <llvm/ExecutionEngine/Orc/Core.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ObjectLinkingLayer.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Transforms/Instrumentation/ThreadSanitizer.h>

// Built with ThreadSanitizer (scripts/tsan.sh): generated code is
// instrumented too, so that its memory accesses are checked with the rest.
#if defined(__SANITIZE_THREAD__)
#define CDPM_JIT_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CDPM_JIT_THREAD_SANITIZER 1
#endif
#endif

namespace cdpm::jit {

namespace {

#ifdef CDPM_JIT_THREAD_SANITIZER
// LLVM's ThreadSanitizer pass on every function; the calls it inserts
// (__tsan_read8, __tsan_func_entry, ...) resolve to the process's runtime.
void InstrumentForThreadSanitizer(llvm::Module& module) {
  llvm::FunctionAnalysisManager functions;
  llvm::PassBuilder builder;
  builder.registerFunctionAnalyses(functions);
  llvm::FunctionPassManager pipeline;
  pipeline.addPass(llvm::ThreadSanitizerPass());
  for (llvm::Function& function : module) {
    if (function.isDeclaration()) continue;
    function.addFnAttr(llvm::Attribute::SanitizeThread);
    pipeline.run(function, functions);
  }
}
#endif

// JITLink rather than RuntimeDyld: it places each object's sections in one
// block and reaches other objects and the process through GOT and PLT
// entries, so the small code model is safe, and it reports a relocation out
// of range as an error where RuntimeDyld's release build truncates it.
llvm::Expected<std::unique_ptr<llvm::orc::ObjectLayer>> CreateLinkingLayer(llvm::orc::ExecutionSession& session,
                                                                          const llvm::Triple&) {
  auto layer = std::make_unique<llvm::orc::ObjectLinkingLayer>(session);
  // Unwind tables let debuggers, profilers and sanitizers walk through generated frames.
  layer->addPlugin(std::make_unique<llvm::orc::EHFrameRegistrationPlugin>(
      session, std::make_unique<llvm::jitlink::InProcessEHFrameRegistrar>()));
  return layer;
}

}  // namespace

Session::Session(std::unique_ptr<llvm::orc::LLJIT> jit)
    : jit_(std::move(jit)), triple_(jit_->getTargetTriple().str()) {}

Session::~Session() = default;

llvm::Expected<std::unique_ptr<Session>> Session::Create(const SessionOptions& options) {
  if (llvm::Error error = InitializeHostTarget()) return error;
  auto machine_builder = llvm::orc::JITTargetMachineBuilder::detectHost();
  if (!machine_builder) return machine_builder.takeError();
  // Without this the JIT's back end runs at its default level whatever `level` says.
  machine_builder->setCodeGenOptLevel(CodeGenLevel(options.level));
  // The JIT's default, the large code model, sends every call of a C
  // function through the slow instruction selector at O0 and materialises
  // each constant's address at O2; position-independent code in the small
  // model is what a shared library gets.
  machine_builder->setCodeModel(llvm::CodeModel::Small);
  machine_builder->setRelocationModel(llvm::Reloc::PIC_);
  llvm::orc::LLJITBuilder builder;
  builder.setJITTargetMachineBuilder(std::move(*machine_builder));
  builder.setNumCompileThreads(options.compile_threads);
  builder.setObjectLinkingLayerCreator(CreateLinkingLayer);
  auto jit = builder.create();
  if (!jit) return jit.takeError();

  auto process_symbols =
      llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess((*jit)->getDataLayout().getGlobalPrefix());
  if (!process_symbols) return process_symbols.takeError();
  (*jit)->getMainJITDylib().addGenerator(std::move(*process_symbols));

  // Optimisation runs on the compile thread of each module.
  OptimizationLevel level = options.level;
  (*jit)->getIRTransformLayer().setTransform(
      [level](llvm::orc::ThreadSafeModule module,
              const llvm::orc::MaterializationResponsibility&) -> llvm::Expected<llvm::orc::ThreadSafeModule> {
        auto machine = CreateHostTargetMachine(level);
        if (!machine) return machine.takeError();
        module.withModuleDo([&](llvm::Module& m) {
          OptimizeModule(m, **machine, level);
#ifdef CDPM_JIT_THREAD_SANITIZER
          InstrumentForThreadSanitizer(m);
#endif
        });
        return module;
      });
  return std::unique_ptr<Session>(new Session(std::move(*jit)));
}

const llvm::DataLayout& Session::data_layout() const { return jit_->getDataLayout(); }

llvm::Error Session::DefineHostSymbols(const std::vector<HostSymbol>& symbols) {
  llvm::orc::SymbolMap map;
  for (const HostSymbol& symbol : symbols) {
    map[jit_->mangleAndIntern(symbol.name)] = llvm::JITEvaluatedSymbol(
        llvm::pointerToJITTargetAddress(symbol.address), llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable);
  }
  return jit_->getMainJITDylib().define(llvm::orc::absoluteSymbols(std::move(map)));
}

llvm::Error Session::AddModule(std::unique_ptr<llvm::Module> module, std::unique_ptr<llvm::LLVMContext> context) {
  module->setDataLayout(jit_->getDataLayout());
  module->setTargetTriple(triple_);
  // Straight to the optimising layer: LLJIT's own entry layer, with compile
  // threads, clones every module into a fresh context before compiling it,
  // which costs a copy per module; ours has its own context already and no
  // static constructors for that layer to run.
  return jit_->getIRTransformLayer().add(
      jit_->getMainJITDylib(),
      llvm::orc::ThreadSafeModule(std::move(module), llvm::orc::ThreadSafeContext(std::move(context))));
}

llvm::Expected<std::vector<std::uint64_t>> Session::Lookup(const std::vector<std::string>& names) {
  std::vector<llvm::orc::SymbolStringPtr> interned;
  interned.reserve(names.size());
  for (const std::string& name : names) interned.push_back(jit_->mangleAndIntern(name));
  // One lookup for every name lets the session materialise the modules concurrently.
  auto found = jit_->getExecutionSession().lookup(llvm::orc::makeJITDylibSearchOrder(&jit_->getMainJITDylib()),
                                                  llvm::orc::SymbolLookupSet(interned));
  if (!found) return found.takeError();
  std::vector<std::uint64_t> addresses;
  addresses.reserve(names.size());
  for (const auto& name : interned) addresses.push_back((*found)[name].getAddress());
  return addresses;
}

}  // namespace cdpm::jit
