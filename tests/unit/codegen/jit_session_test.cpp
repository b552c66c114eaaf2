// The JIT session's code model decides whether fast instruction selection
// can lower calls of C functions: in the large model, LLJIT's default on
// x86-64, it hands every one to the slow selector, which made large models
// compile 1.3 to 1.7 times slower. At O0 the session must lower them all fast.

#include <gtest/gtest.h>
#include <llvm/IR/DiagnosticHandler.h>
#include <llvm/IR/DiagnosticInfo.h>
#include <llvm/IR/IRBuilder.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "compiler/jit/jit_session.h"

namespace cdpm::jit {
namespace {

// Collects the instruction selector's missed-selection remarks.
class SelectionRemarks final : public llvm::DiagnosticHandler {
 public:
  explicit SelectionRemarks(std::vector<std::string>& messages) : messages_(messages) {}
  bool isMissedOptRemarkEnabled(llvm::StringRef pass) const override { return pass == "sdagisel"; }
  bool handleDiagnostics(const llvm::DiagnosticInfo& info) override {
    if (const auto* remark = llvm::dyn_cast<llvm::DiagnosticInfoOptimizationBase>(&info))
      if (remark->getPassName() == "sdagisel") messages_.push_back(remark->getMsg());
    return true;
  }

 private:
  std::vector<std::string>& messages_;
};

// double call_sin(double x) { return sin(x); }, marked as generated code is at O0.
std::unique_ptr<llvm::Module> CallSinModule(llvm::LLVMContext& context) {
  auto module = std::make_unique<llvm::Module>("call_sin", context);
  llvm::Type* d = llvm::Type::getDoubleTy(context);
  auto* type = llvm::FunctionType::get(d, {d}, false);
  llvm::FunctionCallee sin = module->getOrInsertFunction("sin", type);
  auto* function = llvm::Function::Create(type, llvm::Function::ExternalLinkage, "call_sin", *module);
  function->addFnAttr("no-builtins");
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "entry", function));
  builder.CreateRet(builder.CreateCall(sin, {function->getArg(0)}));
  return module;
}

TEST(JitSession, LowersCallsWithFastInstructionSelectionAtO0) {
  SessionOptions options;
  options.level = OptimizationLevel::O0;
  options.compile_threads = 0;  // the remarks arrive on this thread
  auto session = Session::Create(options);
  ASSERT_TRUE(static_cast<bool>(session)) << llvm::toString(session.takeError());

  std::vector<std::string> remarks;
  auto context = std::make_unique<llvm::LLVMContext>();
  context->setDiagnosticHandler(std::make_unique<SelectionRemarks>(remarks));
  std::unique_ptr<llvm::Module> module = CallSinModule(*context);
  ASSERT_FALSE(static_cast<bool>((*session)->AddModule(std::move(module), std::move(context))));
  auto addresses = (*session)->Lookup({"call_sin"});
  ASSERT_TRUE(static_cast<bool>(addresses)) << llvm::toString(addresses.takeError());

  auto call_sin = reinterpret_cast<double (*)(double)>(static_cast<std::uintptr_t>(addresses->front()));
  EXPECT_EQ(call_sin(0.5), std::sin(0.5));
  for (const std::string& remark : remarks)
    EXPECT_EQ(remark.rfind("FastISel missed call", 0), std::string::npos) << remark;
}

}  // namespace
}  // namespace cdpm::jit
