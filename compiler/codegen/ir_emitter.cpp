#include "compiler/codegen/ir_emitter.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include "cdpm/check.h"
#include <unordered_map>

#include "compiler/codegen/reroll.h"
#include "compiler/codegen/work_layout.h"

namespace cdpm::codegen {

using ir::ExprId;
using ir::kNoExpr;
using ir::Op;

namespace {

// Chunk arguments, in order. kWork is the instance's work memory (work_layout.h).
enum Argument : unsigned { kTime, kY, kYp, kP, kU, kF, kOut, kScratch, kJac, kCj, kPreset, kWork, kArgumentCount };

// Newton on a nonlinear loop F(x) = x - h(x) = 0 (docs/solvers.md, "Algebraic
// loops"). At most this many accepted steps: from a good guess (the previous
// solution) it takes 2 to 4, so 50 means the iteration is lost.
constexpr int kNewtonIterations = 50;
// Converged when every full step is below kNewtonRelativeTolerance * |x| +
// kNewtonAbsoluteTolerance: 1e-10 relative is four orders tighter than the
// tightest tolerance an integrator is usually given (1e-6..1e-8), so the loop
// adds no error of its own; the absolute part only stops a member at 0 from
// asking for relative accuracy of nothing.
constexpr double kNewtonRelativeTolerance = 1e-10;
constexpr double kNewtonAbsoluteTolerance = 1e-13;
// The line search: a step of length lambda (1 first) is accepted when
// ||F||^2 falls by at least the Armijo fraction of what the linear model
// predicts, ||F(x + lambda d)||^2 <= (1 - 2 kArmijo lambda) ||F(x)||^2
// (kArmijo 1e-4, as Dennis and Schnabel advise: almost any decrease will do);
// otherwise lambda halves, at most kLineSearchHalvings times (lambda >= 2^-20,
// about 1e-6), after which ||F|| cannot be reduced along Newton's direction
// and the solve fails. A NaN or infinite residual (exp overflowing on an
// overshoot) is never a decrease, so it halves too.
constexpr double kArmijo = 1e-4;
constexpr int kLineSearchHalvings = 20;
// Runs of at least this many preset-guarded constant starts become one loop
// over tables instead of a branch each, which keeps huge models' CFGs small.
constexpr std::size_t kTableRunLength = 4;

unsigned ArgumentOf(Buffer buffer) {
  switch (buffer) {
    case Buffer::Y: return kY;
    case Buffer::Yp: return kYp;
    case Buffer::P: return kP;
    case Buffer::U: return kU;
    case Buffer::F: return kF;
    case Buffer::Out: return kOut;
    case Buffer::Scratch: return kScratch;
    case Buffer::Jac: return kJac;
    case Buffer::Work: return kWork;
  }
  return kY;
}

std::string GroupName(ChunkGroup group) {
  switch (group) {
    case ChunkGroup::Initialize: return "initialize";
    case ChunkGroup::Evaluate: return "evaluate";
    case ChunkGroup::Jacobian: return "jacobian";
  }
  return "";
}

const std::vector<std::span<const Step>>& Group(const ChunkedPlan& chunks, ChunkGroup group) {
  switch (group) {
    case ChunkGroup::Initialize: return chunks.initialize;
    case ChunkGroup::Evaluate: return chunks.evaluate;
    case ChunkGroup::Jacobian: return chunks.jacobian;
  }
  return chunks.evaluate;
}

class ModuleEmitter {
 public:
  ModuleEmitter(llvm::LLVMContext& context, const ModelPlan& plan, const ChunkedPlan& chunks,
                const ModuleContents& contents)
      : context_(context),
        plan_(plan),
        chunks_(chunks),
        contents_(contents),
        module_(std::make_unique<llvm::Module>(plan.symbol_prefix + "module", context)),
        b_(context),
        work_layout_(LayOutWork(plan)) {}

  std::unique_ptr<llvm::Module> Run();

 private:
  llvm::Type* Double() { return b_.getDoubleTy(); }
  llvm::PointerType* DoublePointer() { return llvm::Type::getDoublePtrTy(context_); }
  llvm::FunctionType* ChunkType();
  llvm::Function* ChunkFunction(ChunkRef ref);
  llvm::FunctionCallee LibmFunction(const char* name, unsigned arity);

  // Chunk bodies.
  void DefineChunk(ChunkRef ref);
  void EmitStep(const Step& step);
  bool IsPresetConstant(const Step& step) const;
  void EmitPresetConstants(std::span<const Step> steps, std::size_t first, std::size_t count);
  void EmitAssignment(const Assignment& assignment);
  llvm::Value* WithCjTerm(const Assignment& assignment, llvm::Value* value, llvm::Value* cj_term);
  void EmitLoop(const LoopSolve& loop);
  void EmitEliminationLoop(const LoopSolve& loop);
  void EmitLinearLoop(const LoopSolve& loop);
  void EmitNewtonLoop(const LoopSolve& loop);
  llvm::BasicBlock* NewtonFailure(const LoopSolve& loop, llvm::Value* accepted_x, llvm::Value* accepted_f,
                                  llvm::Value* iteration, int status, bool stalled);
  void EmitLoopSystem(const LoopSolve& loop, llvm::Value* vector, llvm::Value* matrix);
  void EmitSolve(std::size_t n, std::uint32_t columns, llvm::Value* matrix, llvm::Value* vector,
                 llvm::BasicBlock* singular);
  void EmitRepetition(const Repetition& repetition);
  std::unordered_map<ExprId, bool> MovingValues(const Repetition& repetition) const;
  void HoistInvariants(const Repetition& repetition, const std::unordered_map<ExprId, bool>& moves);
  llvm::Value* EmitIteration(ExprId root, llvm::Value* k, const Repetition& repetition,
                             const std::unordered_map<ExprId, bool>& moves,
                             std::unordered_map<ExprId, llvm::Value*>& values);
  template <typename Body>
  void CountedLoop(std::uint64_t count, const char* name, Body body);
  std::optional<Slot> MemorySlot(ExprId id) const;
  // Emits root's DAG in post order into `values`. `terminal` gives the value
  // of a node that needs no operands emitted, or null for a node computed here.
  template <typename Terminal>
  llvm::Value* EmitDag(ExprId root, std::unordered_map<ExprId, llvm::Value*>& values, Terminal terminal);
  llvm::Value* Emit(ExprId root);
  llvm::Value* EmitOp(const ir::Node& node, llvm::Value* a, llvm::Value* b, llvm::Value* c);
  llvm::Value* AsDouble(llvm::Value* value);
  llvm::Value* AsBool(llvm::Value* value);
  llvm::Value* Pointer(Slot slot);
  llvm::Value* DisplacedPointer(Slot slot, std::int64_t stride, llvm::Value* k);
  llvm::Value* EntryAlloca(llvm::Type* type, std::size_t count);
  llvm::BasicBlock* ReturnBlock(int status);

  // Entry points.
  void DefineEntryPoints();
  llvm::Function* EntryFunction(const std::string& name, const std::vector<llvm::Type*>& parameters);
  llvm::Value* WorkBuffer(std::size_t count);
  void CallChunks(ChunkGroup group, std::vector<llvm::Value*> arguments);
  void DefineInitialize();
  void DefineEvaluate();
  void DefineJacobian(bool dense);
  void DefineMetadata();

  llvm::LLVMContext& context_;
  const ModelPlan& plan_;
  const ChunkedPlan& chunks_;
  const ModuleContents& contents_;
  std::unique_ptr<llvm::Module> module_;
  llvm::IRBuilder<> b_;
  const WorkLayout work_layout_;

  // State of the function being emitted.
  llvm::Function* function_ = nullptr;
  bool hoisting_ = true;
  std::unordered_map<ExprId, llvm::Value*> cache_;
  std::unordered_map<int, llvm::BasicBlock*> return_blocks_;
  llvm::Value* entry_work_ = nullptr;  // an entry point's work argument
  std::size_t large_used_ = 0;         // doubles of the large region its buffers take
};

llvm::FunctionType* ModuleEmitter::ChunkType() {
  llvm::Type* d = Double();
  llvm::PointerType* p = DoublePointer();
  return llvm::FunctionType::get(b_.getInt32Ty(), {d, p, p, p, p, p, p, p, p, d, b_.getInt8PtrTy(), p}, false);
}

llvm::Function* ModuleEmitter::ChunkFunction(ChunkRef ref) {
  std::string name = ChunkName(plan_, ref);
  if (llvm::Function* existing = module_->getFunction(name)) return existing;
  // Only entry points call chunks, so chunks beside them need no external name.
  bool defined_here = std::any_of(contents_.chunks.begin(), contents_.chunks.end(),
                                  [&](ChunkRef other) { return other.group == ref.group && other.index == ref.index; });
  bool local = defined_here && (contents_.chunks_private || contents_.entry_points);
  auto linkage = local ? llvm::GlobalValue::InternalLinkage : llvm::GlobalValue::ExternalLinkage;
  llvm::Function* function = llvm::Function::Create(ChunkType(), linkage, name, *module_);
  function->addFnAttr(llvm::Attribute::NoUnwind);
  // A small model is one chunk per function: inline it, as hand-written code would be.
  // A large one keeps its chunks apart: inlining them would rebuild the huge function chunking avoids.
  if (AllChunks(chunks_).size() <= 3) {
    if (local) function->addFnAttr(llvm::Attribute::AlwaysInline);
  } else {
    function->addFnAttr(llvm::Attribute::NoInline);
  }
  for (unsigned i = kY; i <= kJac; ++i) function->addParamAttr(i, llvm::Attribute::NoAlias);
  function->addParamAttr(kWork, llvm::Attribute::NoAlias);
  if (contents_.for_fast_selection) function->addFnAttr("no-builtins");
  return function;
}

llvm::FunctionCallee ModuleEmitter::LibmFunction(const char* name, unsigned arity) {
  std::vector<llvm::Type*> parameters(arity, Double());
  llvm::FunctionCallee callee = module_->getOrInsertFunction(name, llvm::FunctionType::get(Double(), parameters, false));
  if (auto* function = llvm::dyn_cast<llvm::Function>(callee.getCallee())) {
    function->addFnAttr(llvm::Attribute::NoUnwind);
    function->addFnAttr(llvm::Attribute::WillReturn);
    function->setDoesNotAccessMemory();
  }
  return callee;
}

llvm::Value* ModuleEmitter::AsDouble(llvm::Value* value) {
  return value->getType()->isIntegerTy(1) ? b_.CreateUIToFP(value, Double()) : value;
}

llvm::Value* ModuleEmitter::AsBool(llvm::Value* value) {
  // As in ir::Apply: any non-zero number (NaN included) is true.
  return value->getType()->isIntegerTy(1) ? value : b_.CreateFCmpUNE(value, llvm::ConstantFP::get(Double(), 0.0));
}

llvm::Value* ModuleEmitter::Pointer(Slot slot) {
  return b_.CreateConstInBoundsGEP1_64(Double(), function_->getArg(ArgumentOf(slot.buffer)), slot.index);
}

// The slot of element k of a run whose element 0 is at `slot`.
llvm::Value* ModuleEmitter::DisplacedPointer(Slot slot, std::int64_t stride, llvm::Value* k) {
  llvm::Value* offset = stride == 1 ? k : b_.CreateMul(k, llvm::ConstantInt::getSigned(b_.getInt64Ty(), stride));
  llvm::Value* index = slot.index == 0 ? offset : b_.CreateAdd(b_.getInt64(slot.index), offset);
  return b_.CreateInBoundsGEP(Double(), function_->getArg(ArgumentOf(slot.buffer)), index);
}

template <typename Body>
void ModuleEmitter::CountedLoop(std::uint64_t count, const char* name, Body body) {
  llvm::BasicBlock* before = b_.GetInsertBlock();
  llvm::BasicBlock* loop = llvm::BasicBlock::Create(context_, name, function_);
  llvm::BasicBlock* done = llvm::BasicBlock::Create(context_, std::string(name) + "_done", function_);
  b_.CreateBr(loop);
  b_.SetInsertPoint(loop);
  llvm::PHINode* k = b_.CreatePHI(b_.getInt64Ty(), 2);
  k->addIncoming(b_.getInt64(0), before);
  body(static_cast<llvm::Value*>(k));
  llvm::Value* next = b_.CreateAdd(k, b_.getInt64(1));
  k->addIncoming(next, b_.GetInsertBlock());
  b_.CreateCondBr(b_.CreateICmpULT(next, b_.getInt64(count)), loop, done);
  b_.SetInsertPoint(done);
}

llvm::Value* ModuleEmitter::EntryAlloca(llvm::Type* type, std::size_t count) {
  llvm::IRBuilder<> entry(&function_->getEntryBlock(), function_->getEntryBlock().begin());
  return entry.CreateAlloca(type, b_.getInt32(static_cast<std::uint32_t>(count)));
}

llvm::BasicBlock* ModuleEmitter::ReturnBlock(int status) {
  auto [it, inserted] = return_blocks_.try_emplace(status, nullptr);
  if (inserted) {
    it->second = llvm::BasicBlock::Create(context_, "return_" + std::to_string(status), function_);
    llvm::IRBuilder<> exit(it->second);
    exit.CreateRet(exit.getInt32(status));
  }
  return it->second;
}

llvm::Value* ModuleEmitter::EmitOp(const ir::Node& node, llvm::Value* a, llvm::Value* b, llvm::Value* c) {
  // Functions that become library calls anyway are called by name: fast
  // instruction selection lowers such calls itself, but not their intrinsics.
  auto unary = [&](llvm::Intrinsic::ID id) { return b_.CreateUnaryIntrinsic(id, AsDouble(a)); };
  auto libm1 = [&](const char* name) { return b_.CreateCall(LibmFunction(name, 1), {AsDouble(a)}); };
  auto libm2 = [&](const char* name) { return b_.CreateCall(LibmFunction(name, 2), {AsDouble(a), AsDouble(b)}); };
  auto x = [&] { return AsDouble(a); };
  auto y = [&] { return AsDouble(b); };
  switch (node.op) {
    case Op::Add: return b_.CreateFAdd(x(), y());
    case Op::Sub: return b_.CreateFSub(x(), y());
    case Op::Mul: return b_.CreateFMul(x(), y());
    case Op::Div: return b_.CreateFDiv(x(), y());
    case Op::Pow: return libm2("pow");
    case Op::Neg: return b_.CreateFNeg(x());
    case Op::Less: return b_.CreateFCmpOLT(x(), y());
    case Op::LessEqual: return b_.CreateFCmpOLE(x(), y());
    case Op::Greater: return b_.CreateFCmpOGT(x(), y());
    case Op::GreaterEqual: return b_.CreateFCmpOGE(x(), y());
    case Op::Equal: return b_.CreateFCmpOEQ(x(), y());
    case Op::NotEqual: return b_.CreateFCmpUNE(x(), y());
    case Op::And: return b_.CreateAnd(AsBool(a), AsBool(b));
    case Op::Or: return b_.CreateOr(AsBool(a), AsBool(b));
    case Op::Not: return b_.CreateNot(AsBool(a));
    case Op::Select: return b_.CreateSelect(AsBool(a), AsDouble(b), AsDouble(c));
    case Op::NoEvent: return a;  // its operand, number or truth: users convert as they need
    case Op::Sin: return libm1("sin");
    case Op::Cos: return libm1("cos");
    case Op::Tan: return libm1("tan");
    case Op::Asin: return libm1("asin");
    case Op::Acos: return libm1("acos");
    case Op::Atan: return libm1("atan");
    case Op::Sinh: return libm1("sinh");
    case Op::Cosh: return libm1("cosh");
    case Op::Tanh: return libm1("tanh");
    case Op::Exp: return libm1("exp");
    case Op::Log: return libm1("log");
    case Op::Log10: return libm1("log10");
    case Op::Log2: return libm1("log2");
    case Op::Sqrt: return unary(llvm::Intrinsic::sqrt);
    case Op::Cbrt: return libm1("cbrt");
    case Op::Abs: return unary(llvm::Intrinsic::fabs);
    case Op::Sign: {
      llvm::Value* zero = llvm::ConstantFP::get(Double(), 0.0);
      llvm::Value* negative = b_.CreateSelect(b_.CreateFCmpOLT(x(), zero), llvm::ConstantFP::get(Double(), -1.0), zero);
      return b_.CreateSelect(b_.CreateFCmpOGT(x(), zero), llvm::ConstantFP::get(Double(), 1.0), negative);
    }
    case Op::Floor: return unary(llvm::Intrinsic::floor);
    case Op::Ceil: return unary(llvm::Intrinsic::ceil);
    case Op::Atan2: return libm2("atan2");
    case Op::Hypot: return libm2("hypot");
    case Op::Min: return b_.CreateSelect(b_.CreateFCmpOLT(y(), x()), y(), x());
    case Op::Max: return b_.CreateSelect(b_.CreateFCmpOGT(y(), x()), y(), x());
    case Op::Fmod: return b_.CreateFRem(x(), y());
    case Op::Constant: case Op::Time: case Op::Parameter: case Op::Input: case Op::State: case Op::Algebraic:
    case Op::Derivative: case Op::Defined:
      CDPM_UNREACHABLE("leaves are read from their slots, never emitted as operations");
  }
  CDPM_UNREACHABLE("an ir::Op out of range");
}

std::optional<Slot> ModuleEmitter::MemorySlot(ExprId id) const { return plan_.ReadSlot(id, hoisting_); }

template <typename Terminal>
llvm::Value* ModuleEmitter::EmitDag(ExprId root, std::unordered_map<ExprId, llvm::Value*>& values, Terminal terminal) {
  if (auto found = values.find(root); found != values.end()) return found->second;
  std::vector<std::pair<ExprId, bool>> pending{{root, false}};
  while (!pending.empty()) {
    auto [id, operands_ready] = pending.back();
    pending.pop_back();
    if (values.count(id)) continue;
    const ir::Node& node = plan_.graph.node(id);
    if (llvm::Value* value = operands_ready ? nullptr : terminal(id)) {
      values[id] = value;
    } else if (!operands_ready) {
      pending.push_back({id, true});
      for (int i = 0; i < ir::Arity(node.op); ++i)
        if (!values.count(node.operands[i])) pending.push_back({node.operands[i], false});
    } else {
      llvm::Value* operands[3] = {nullptr, nullptr, nullptr};
      for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = values.at(node.operands[i]);
      values[id] = EmitOp(node, operands[0], operands[1], operands[2]);
    }
  }
  return values.at(root);
}

llvm::Value* ModuleEmitter::Emit(ExprId root) {
  return EmitDag(root, cache_, [&](ExprId id) -> llvm::Value* {
    const ir::Node& node = plan_.graph.node(id);
    if (node.op == Op::Constant) return llvm::ConstantFP::get(Double(), node.value);
    if (node.op == Op::Time) return function_->getArg(kTime);
    if (std::optional<Slot> slot = MemorySlot(id)) return b_.CreateLoad(Double(), Pointer(*slot));
    return nullptr;
  });
}

void ModuleEmitter::EmitAssignment(const Assignment& assignment) {
  llvm::BasicBlock* after = nullptr;
  if (assignment.unless_preset >= 0) {
    llvm::Value* flag = b_.CreateLoad(
        b_.getInt8Ty(), b_.CreateConstInBoundsGEP1_64(b_.getInt8Ty(), function_->getArg(kPreset), assignment.unless_preset));
    llvm::BasicBlock* assign = llvm::BasicBlock::Create(context_, "assign", function_);
    after = llvm::BasicBlock::Create(context_, "after", function_);
    b_.CreateCondBr(b_.CreateICmpNE(flag, b_.getInt8(0)), after, assign);
    b_.SetInsertPoint(assign);
  }
  llvm::Value* cj_term = assignment.cj_term == kNoExpr ? nullptr : Emit(assignment.cj_term);
  llvm::Value* value = WithCjTerm(assignment, Emit(assignment.value), cj_term);
  b_.CreateStore(value, Pointer(assignment.target));
  if (after) {
    b_.CreateBr(after);
    b_.SetInsertPoint(after);
    cache_.clear();  // values of the conditional block do not dominate what follows
  } else if (assignment.defines != kNoExpr) {
    cache_[assignment.defines] = value;
  }
}

llvm::Value* ModuleEmitter::WithCjTerm(const Assignment& assignment, llvm::Value* value, llvm::Value* cj_term) {
  if (!cj_term) return AsDouble(value);
  llvm::Value* cj_part = b_.CreateFMul(function_->getArg(kCj), AsDouble(cj_term));
  const ir::Node& plain = plan_.graph.node(assignment.value);
  return plain.op == Op::Constant && plain.value == 0.0 ? cj_part : b_.CreateFAdd(AsDouble(value), cj_part);
}

void ModuleEmitter::EmitLoop(const LoopSolve& loop) {
  switch (loop.mode) {
    case LoopSolve::Mode::Elimination: EmitEliminationLoop(loop); return;
    case LoopSolve::Mode::Linear: EmitLinearLoop(loop); return;
    case LoopSolve::Mode::Newton: EmitNewtonLoop(loop); return;
  }
}

void ModuleEmitter::EmitEliminationLoop(const LoopSolve& loop) {
  llvm::Value* zero = llvm::ConstantFP::get(Double(), 0.0);
  llvm::BasicBlock* solvable = llvm::BasicBlock::Create(context_, "solvable", function_);
  b_.CreateCondBr(b_.CreateFCmpOEQ(AsDouble(Emit(loop.determinant)), zero), ReturnBlock(runtime::kModelSingularLoop),
                  solvable);
  b_.SetInsertPoint(solvable);
  std::vector<llvm::Value*> values;
  for (ExprId solution : loop.solutions) values.push_back(AsDouble(Emit(solution)));
  for (std::size_t i = 0; i < loop.members.size(); ++i) b_.CreateStore(values[i], Pointer(loop.members[i]));
  cache_.clear();
}

// vector and matrix (row-major) at the members' current values.
void ModuleEmitter::EmitLoopSystem(const LoopSolve& loop, llvm::Value* vector, llvm::Value* matrix) {
  llvm::Type* d = Double();
  for (std::size_t i = 0; i < loop.vector.size(); ++i)
    b_.CreateStore(AsDouble(Emit(loop.vector[i])), b_.CreateConstInBoundsGEP1_64(d, vector, i));
  for (std::size_t k = 0; k < loop.matrix.size(); ++k)
    b_.CreateStore(AsDouble(Emit(loop.matrix[k])), b_.CreateConstInBoundsGEP1_64(d, matrix, k));
}

// vector = matrix^-1 vector for each of `columns` right-hand sides of n
// entries; branches to `singular` when the matrix is.
void ModuleEmitter::EmitSolve(std::size_t n, std::uint32_t columns, llvm::Value* matrix, llvm::Value* vector,
                              llvm::BasicBlock* singular) {
  llvm::Type* d = Double();
  if (n == 1) {
    // One member: the solve is a division.
    llvm::Value* slope = b_.CreateLoad(d, matrix);
    llvm::BasicBlock* divide = llvm::BasicBlock::Create(context_, "divide", function_);
    b_.CreateCondBr(b_.CreateFCmpOEQ(slope, llvm::ConstantFP::get(d, 0.0)), singular, divide);
    b_.SetInsertPoint(divide);
    for (std::size_t i = 0; i < columns; ++i) {
      llvm::Value* entry = b_.CreateConstInBoundsGEP1_64(d, vector, i);
      b_.CreateStore(b_.CreateFDiv(b_.CreateLoad(d, entry), slope), entry);
    }
    return;
  }
  llvm::FunctionCallee solve = module_->getOrInsertFunction(
      kDenseSolveSymbol, llvm::FunctionType::get(b_.getInt32Ty(),
                                                 {b_.getInt32Ty(), b_.getInt32Ty(), DoublePointer(), DoublePointer()}, false));
  llvm::Value* status = b_.CreateCall(solve, {b_.getInt32(static_cast<std::uint32_t>(n)), b_.getInt32(columns), matrix, vector});
  llvm::BasicBlock* solved = llvm::BasicBlock::Create(context_, "factored", function_);
  b_.CreateCondBr(b_.CreateICmpNE(status, b_.getInt32(0)), singular, solved);
  b_.SetInsertPoint(solved);
}

void ModuleEmitter::EmitLinearLoop(const LoopSolve& loop) {
  const std::size_t values = loop.members.size();  // n for each of loop.columns right-hand sides
  const std::size_t n = values / loop.columns;
  llvm::Type* d = Double();
  llvm::Value* vector = EntryAlloca(d, values);
  llvm::Value* matrix = EntryAlloca(d, n * n);
  cache_.clear();
  EmitLoopSystem(loop, vector, matrix);
  EmitSolve(n, loop.columns, matrix, vector, ReturnBlock(runtime::kModelSingularLoop));
  for (std::size_t i = 0; i < values; ++i)
    b_.CreateStore(b_.CreateLoad(d, b_.CreateConstInBoundsGEP1_64(d, vector, i)), Pointer(loop.members[i]));
  cache_.clear();
}

// Damped Newton with a backtracking line search (the constants above). The
// Armijo test of a step is made where the next iteration evaluates the
// residuals and the matrix anyway, so an undamped iteration costs what plain
// Newton does; a rejected step goes back to the last accepted point with half
// the step. Starts from the loop's guess in the work memory (its last
// solution; initialize sets the members' `start` values), stores the solution
// there, and on failure writes the report of work_layout.h.
void ModuleEmitter::EmitNewtonLoop(const LoopSolve& loop) {
  const std::size_t n = loop.members.size();
  llvm::Type* d = Double();
  llvm::Type* i32 = b_.getInt32Ty();
  llvm::Value* vector = EntryAlloca(d, n);
  llvm::Value* matrix = EntryAlloca(d, n * n);
  llvm::Value* accepted_x = EntryAlloca(d, n);  // the last accepted iterate
  llvm::Value* accepted_f = EntryAlloca(d, n);  // its residuals
  llvm::Value* step = EntryAlloca(d, n);        // the full Newton step from there
  llvm::Value* norm_at_accepted = EntryAlloca(d, 1);
  llvm::Value* lambda = EntryAlloca(d, 1);
  llvm::Value* halvings = EntryAlloca(i32, 1);
  llvm::Value* iteration = EntryAlloca(i32, 1);
  auto at = [&](llvm::Value* array, std::size_t i) { return b_.CreateConstInBoundsGEP1_64(d, array, i); };
  auto constant = [&](double value) { return llvm::ConstantFP::get(d, value); };
  auto guess_at = [&](std::size_t i) {
    return b_.CreateConstInBoundsGEP1_64(d, function_->getArg(kWork), loop.guess_offset + i);
  };
  for (std::size_t i = 0; i < n; ++i) b_.CreateStore(b_.CreateLoad(d, guess_at(i)), Pointer(loop.members[i]));
  b_.CreateStore(b_.getInt32(0), iteration);
  b_.CreateStore(b_.getInt32(0), halvings);
  b_.CreateStore(constant(1.0), lambda);
  b_.CreateStore(constant(0.0), norm_at_accepted);

  llvm::BasicBlock* body = llvm::BasicBlock::Create(context_, "newton", function_);
  llvm::BasicBlock* accept = llvm::BasicBlock::Create(context_, "newton_accept", function_);
  llvm::BasicBlock* backtrack = llvm::BasicBlock::Create(context_, "newton_backtrack", function_);
  llvm::BasicBlock* halve = llvm::BasicBlock::Create(context_, "newton_halve", function_);
  llvm::BasicBlock* solve = llvm::BasicBlock::Create(context_, "newton_solve", function_);
  llvm::BasicBlock* again = llvm::BasicBlock::Create(context_, "newton_again", function_);
  llvm::BasicBlock* done = llvm::BasicBlock::Create(context_, "newton_solved", function_);
  llvm::BasicBlock* failed = NewtonFailure(loop, accepted_x, accepted_f, iteration, runtime::kModelLoopSolveFailed, false);
  llvm::BasicBlock* stalled = NewtonFailure(loop, accepted_x, accepted_f, iteration, runtime::kModelLoopSolveFailed, true);
  llvm::BasicBlock* singular = NewtonFailure(loop, accepted_x, accepted_f, iteration, runtime::kModelSingularLoop, false);
  b_.CreateBr(body);

  // Residuals and matrix at the members; the first point is always accepted.
  b_.SetInsertPoint(body);
  cache_.clear();
  EmitLoopSystem(loop, vector, matrix);
  llvm::Value* norm = constant(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    llvm::Value* residual = b_.CreateLoad(d, at(vector, i));
    norm = b_.CreateFAdd(norm, b_.CreateFMul(residual, residual));
  }
  llvm::Value* predicted = b_.CreateFMul(
      b_.CreateFSub(constant(1.0), b_.CreateFMul(constant(2 * kArmijo), b_.CreateLoad(d, lambda))),
      b_.CreateLoad(d, norm_at_accepted));
  llvm::Value* first = b_.CreateICmpEQ(b_.CreateLoad(i32, iteration), b_.getInt32(0));
  b_.CreateCondBr(b_.CreateOr(first, b_.CreateFCmpOLE(norm, predicted)), accept, backtrack);

  // Not enough decrease: half the step from the accepted point, a bounded number of times.
  b_.SetInsertPoint(backtrack);
  llvm::Value* halved = b_.CreateAdd(b_.CreateLoad(i32, halvings), b_.getInt32(1));
  b_.CreateStore(halved, halvings);
  b_.CreateCondBr(b_.CreateICmpSGT(halved, b_.getInt32(kLineSearchHalvings)), stalled, halve);
  b_.SetInsertPoint(halve);
  llvm::Value* shorter = b_.CreateFMul(b_.CreateLoad(d, lambda), constant(0.5));
  b_.CreateStore(shorter, lambda);
  for (std::size_t i = 0; i < n; ++i)
    b_.CreateStore(b_.CreateFSub(b_.CreateLoad(d, at(accepted_x, i)), b_.CreateFMul(shorter, b_.CreateLoad(d, at(step, i)))),
                   Pointer(loop.members[i]));
  b_.CreateBr(body);

  // Accepted: remember the point, then fail on a non-finite start or take the full Newton step.
  b_.SetInsertPoint(accept);
  for (std::size_t i = 0; i < n; ++i) {
    b_.CreateStore(b_.CreateLoad(d, Pointer(loop.members[i])), at(accepted_x, i));
    b_.CreateStore(b_.CreateLoad(d, at(vector, i)), at(accepted_f, i));
  }
  b_.CreateStore(norm, norm_at_accepted);
  b_.CreateStore(b_.getInt32(0), halvings);
  b_.CreateCondBr(b_.CreateFCmpOLT(norm, constant(HUGE_VAL)), solve, failed);
  b_.SetInsertPoint(solve);
  EmitSolve(n, 1, matrix, vector, singular);
  b_.CreateStore(constant(1.0), lambda);
  llvm::Value* converged = b_.getTrue();
  for (std::size_t i = 0; i < n; ++i) {
    llvm::Value* full_step = b_.CreateLoad(d, at(vector, i));
    b_.CreateStore(full_step, at(step, i));
    llvm::Value* next = b_.CreateFSub(b_.CreateLoad(d, at(accepted_x, i)), full_step);
    b_.CreateStore(next, Pointer(loop.members[i]));
    llvm::Value* bound = b_.CreateFAdd(
        b_.CreateFMul(constant(kNewtonRelativeTolerance), b_.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, next)),
        constant(kNewtonAbsoluteTolerance));
    converged = b_.CreateAnd(converged, b_.CreateFCmpOLE(b_.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, full_step), bound));
  }
  b_.CreateCondBr(converged, done, again);
  b_.SetInsertPoint(again);
  llvm::Value* next_iteration = b_.CreateAdd(b_.CreateLoad(i32, iteration), b_.getInt32(1));
  b_.CreateStore(next_iteration, iteration);
  b_.CreateCondBr(b_.CreateICmpSLT(next_iteration, b_.getInt32(kNewtonIterations)), body, failed);

  b_.SetInsertPoint(done);
  for (std::size_t i = 0; i < n; ++i) b_.CreateStore(b_.CreateLoad(d, Pointer(loop.members[i])), guess_at(i));
  cache_.clear();
}

// A block that writes the failing loop's report (work_layout.h) from the last
// accepted iterate and returns `status`; `stalled`: the line search gave up.
llvm::BasicBlock* ModuleEmitter::NewtonFailure(const LoopSolve& loop, llvm::Value* accepted_x, llvm::Value* accepted_f,
                                               llvm::Value* iteration, int status, bool stalled) {
  llvm::BasicBlock* resume = b_.GetInsertBlock();
  llvm::BasicBlock* block = llvm::BasicBlock::Create(context_, "newton_failed", function_);
  b_.SetInsertPoint(block);
  llvm::Type* d = Double();
  const std::size_t n = loop.members.size();
  auto report_at = [&](std::size_t i) {
    return b_.CreateConstInBoundsGEP1_64(d, function_->getArg(kWork), work_layout_.report_offset + i);
  };
  b_.CreateStore(llvm::ConstantFP::get(d, static_cast<double>(loop.newton_number) + 1.0), report_at(0));
  b_.CreateStore(b_.CreateSIToFP(b_.CreateLoad(b_.getInt32Ty(), iteration), d), report_at(1));
  b_.CreateStore(llvm::ConstantFP::get(d, stalled ? 1.0 : 0.0), report_at(2));
  for (std::size_t i = 0; i < n; ++i) {
    b_.CreateStore(b_.CreateLoad(d, b_.CreateConstInBoundsGEP1_64(d, accepted_x, i)),
                   report_at(runtime::kLoopReportHeader + i));
    b_.CreateStore(b_.CreateLoad(d, b_.CreateConstInBoundsGEP1_64(d, accepted_f, i)),
                   report_at(runtime::kLoopReportHeader + n + i));
  }
  b_.CreateRet(b_.getInt32(status));
  b_.SetInsertPoint(resume);
  return block;
}

// How far a value read from memory moves per iteration; 0 when it stays.
std::int64_t StrideOf(const Repetition& repetition, ExprId id) {
  auto found = std::lower_bound(repetition.moving.begin(), repetition.moving.end(), std::make_pair(id, INT64_MIN));
  return found != repetition.moving.end() && found->first == id ? found->second : 0;
}

// Whether each value of the body depends on the iteration: it does when
// anything it reads from memory moves.
std::unordered_map<ExprId, bool> ModuleEmitter::MovingValues(const Repetition& repetition) const {
  std::unordered_map<ExprId, bool> moves;
  std::vector<std::pair<ExprId, bool>> pending;
  for (const Assignment& assignment : repetition.body)
    for (ExprId root : {assignment.value, assignment.cj_term})
      if (root != kNoExpr) pending.push_back({root, false});
  while (!pending.empty()) {
    auto [id, operands_ready] = pending.back();
    pending.pop_back();
    if (moves.count(id)) continue;
    const ir::Node& node = plan_.graph.node(id);
    if (MemorySlot(id) || ir::IsLeaf(node.op)) {
      moves[id] = StrideOf(repetition, id) != 0;
    } else if (!operands_ready) {
      pending.push_back({id, true});
      for (int i = 0; i < ir::Arity(node.op); ++i) pending.push_back({node.operands[i], false});
    } else {
      bool any = false;
      for (int i = 0; i < ir::Arity(node.op); ++i) any = any || moves.at(node.operands[i]);
      moves[id] = any;
    }
  }
  return moves;
}

// Values that stay the same in every iteration are computed once, before the loop.
void ModuleEmitter::HoistInvariants(const Repetition& repetition, const std::unordered_map<ExprId, bool>& moves) {
  for (const Assignment& assignment : repetition.body)
    for (ExprId root : {assignment.value, assignment.cj_term})
      if (root != kNoExpr && !moves.at(root)) Emit(root);
  // By node id, so that the hoisted code comes out in the same order on every build.
  std::vector<ExprId> moving;
  for (const auto& [id, moves_with_k] : moves)
    if (moves_with_k) moving.push_back(id);
  std::sort(moving.begin(), moving.end());
  for (ExprId id : moving) {
    const ir::Node& node = plan_.graph.node(id);
    if (MemorySlot(id) || ir::IsLeaf(node.op)) continue;
    for (int i = 0; i < ir::Arity(node.op); ++i)
      if (!moves.at(node.operands[i])) Emit(node.operands[i]);
  }
}

llvm::Value* ModuleEmitter::EmitIteration(ExprId root, llvm::Value* k, const Repetition& repetition,
                                          const std::unordered_map<ExprId, bool>& moves,
                                          std::unordered_map<ExprId, llvm::Value*>& values) {
  return EmitDag(root, values, [&](ExprId id) -> llvm::Value* {
    if (!moves.at(id)) return cache_.at(id);  // computed before the loop
    std::optional<Slot> slot = MemorySlot(id);
    if (!slot) return nullptr;
    return b_.CreateLoad(Double(), DisplacedPointer(*slot, StrideOf(repetition, id), k));
  });
}

// One loop for the whole run. Each iteration reads and writes memory in the
// order of the unrolled steps, so values one iteration stores are there for
// the next; only the invariant part is computed before the loop.
void ModuleEmitter::EmitRepetition(const Repetition& repetition) {
  std::unordered_map<ExprId, bool> moves = MovingValues(repetition);
  HoistInvariants(repetition, moves);
  CountedLoop(repetition.count, "repeat", [&](llvm::Value* k) {
    std::unordered_map<ExprId, llvm::Value*> values;
    for (std::size_t r = 0; r < repetition.body.size(); ++r) {
      const Assignment& assignment = repetition.body[r];
      llvm::Value* cj_term =
          assignment.cj_term == kNoExpr ? nullptr : EmitIteration(assignment.cj_term, k, repetition, moves, values);
      llvm::Value* value = WithCjTerm(assignment, EmitIteration(assignment.value, k, repetition, moves, values), cj_term);
      b_.CreateStore(value, DisplacedPointer(assignment.target, repetition.target_strides[r], k));
    }
  });
}

void ModuleEmitter::EmitStep(const Step& step) {
  switch (step.kind) {
    case Step::Kind::Loop: EmitLoop(*step.loop); break;
    case Step::Kind::Repeat: EmitRepetition(*step.repeat); break;
    case Step::Kind::Assign: EmitAssignment(step.assign); break;
  }
}

bool ModuleEmitter::IsPresetConstant(const Step& step) const {
  return step.kind == Step::Kind::Assign && step.assign.unless_preset >= 0 && step.assign.cj_term == kNoExpr &&
         plan_.graph.node(step.assign.value).op == Op::Constant;
}

void ModuleEmitter::EmitPresetConstants(std::span<const Step> steps, std::size_t first, std::size_t count) {
  // target[index[k]] = preset[flag[k]] ? target[index[k]] : value[k], as one loop over constant tables.
  std::vector<std::uint64_t> indices, flags;
  std::vector<double> values;
  for (std::size_t k = first; k < first + count; ++k) {
    indices.push_back(steps[k].assign.target.index);
    flags.push_back(static_cast<std::uint64_t>(steps[k].assign.unless_preset));
    values.push_back(plan_.graph.node(steps[k].assign.value).value);
  }
  auto table = [&](llvm::Constant* data, const char* name) {
    return new llvm::GlobalVariable(*module_, data->getType(), true, llvm::GlobalValue::InternalLinkage, data,
                                    plan_.symbol_prefix + name);
  };
  llvm::GlobalVariable* index_table = table(llvm::ConstantDataArray::get(context_, indices), "start_index");
  llvm::GlobalVariable* flag_table = table(llvm::ConstantDataArray::get(context_, flags), "start_flag");
  llvm::GlobalVariable* value_table = table(llvm::ConstantDataArray::get(context_, values), "start_value");
  auto element = [&](llvm::GlobalVariable* global, llvm::Value* k) {
    return b_.CreateInBoundsGEP(global->getValueType(), global, {b_.getInt64(0), k});
  };
  llvm::Value* target = function_->getArg(ArgumentOf(steps[first].assign.target.buffer));
  CountedLoop(count, "fill", [&](llvm::Value* k) {
    llvm::Value* slot = b_.CreateInBoundsGEP(Double(), target, b_.CreateLoad(b_.getInt64Ty(), element(index_table, k)));
    llvm::Value* flag = b_.CreateLoad(
        b_.getInt8Ty(), b_.CreateInBoundsGEP(b_.getInt8Ty(), function_->getArg(kPreset),
                                             b_.CreateLoad(b_.getInt64Ty(), element(flag_table, k))));
    llvm::Value* value = b_.CreateLoad(Double(), element(value_table, k));
    b_.CreateStore(b_.CreateSelect(b_.CreateICmpNE(flag, b_.getInt8(0)), b_.CreateLoad(Double(), slot), value), slot);
  });
  cache_.clear();
}

void ModuleEmitter::DefineChunk(ChunkRef ref) {
  function_ = ChunkFunction(ref);
  cache_.clear();
  return_blocks_.clear();
  hoisting_ = ref.group != ChunkGroup::Initialize;
  b_.SetInsertPoint(llvm::BasicBlock::Create(context_, "entry", function_));
  std::span<const Step> steps = Group(chunks_, ref.group).at(ref.index);
  for (std::size_t k = 0; k < steps.size();) {
    std::size_t run = 0;
    while (k + run < steps.size() && IsPresetConstant(steps[k + run]) &&
           steps[k + run].assign.target.buffer == steps[k].assign.target.buffer)
      ++run;
    if (run >= kTableRunLength) {
      EmitPresetConstants(steps, k, run);
      k += run;
    } else {
      EmitStep(steps[k]);
      ++k;
    }
  }
  b_.CreateRet(b_.getInt32(runtime::kModelOk));
}

llvm::Function* ModuleEmitter::EntryFunction(const std::string& name, const std::vector<llvm::Type*>& parameters) {
  auto* type = llvm::FunctionType::get(b_.getInt32Ty(), parameters, false);
  function_ = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage, name, *module_);
  function_->addFnAttr(llvm::Attribute::NoUnwind);
  for (unsigned i = 0; i < parameters.size(); ++i)
    if (parameters[i]->isPointerTy()) function_->addParamAttr(i, llvm::Attribute::NoAlias);
  return_blocks_.clear();
  entry_work_ = function_->getArg(static_cast<unsigned>(parameters.size() - 1));
  large_used_ = 0;
  b_.SetInsertPoint(llvm::BasicBlock::Create(context_, "entry", function_));
  return function_;
}

// A buffer for one call of the entry point being emitted: on the stack, or
// when too large for it, in the work memory's large region.
llvm::Value* ModuleEmitter::WorkBuffer(std::size_t count) {
  if (count == 0) return llvm::ConstantPointerNull::get(DoublePointer());
  if (FitsOnStack(count)) return EntryAlloca(Double(), count);
  const std::size_t offset = work_layout_.large_offset + large_used_;
  large_used_ += count;
  CDPM_CHECK(work_layout_.large_offset + large_used_ <= work_layout_.size,
             "the work layout has room for every large buffer of an entry point");
  return b_.CreateConstInBoundsGEP1_64(Double(), entry_work_, offset);
}

void ModuleEmitter::CallChunks(ChunkGroup group, std::vector<llvm::Value*> arguments) {
  const auto& chunks = Group(chunks_, group);
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    llvm::Value* status = b_.CreateCall(ChunkFunction({group, k}), arguments);
    llvm::BasicBlock* next = llvm::BasicBlock::Create(context_, "next", function_);
    llvm::BasicBlock* failed = llvm::BasicBlock::Create(context_, "failed", function_);
    b_.CreateCondBr(b_.CreateICmpNE(status, b_.getInt32(0)), failed, next);
    b_.SetInsertPoint(failed);
    b_.CreateRet(status);
    b_.SetInsertPoint(next);
  }
}

void ModuleEmitter::DefineInitialize() {
  llvm::PointerType* p = DoublePointer();
  llvm::Function* function = EntryFunction(EntryPoints(plan_).initialize, {p, p, p, p, b_.getInt8PtrTy(), p});
  const runtime::CompiledModel& shell = plan_.shell;
  std::size_t flags = shell.parameter_count + shell.unknown_count + shell.input_count;
  auto* flags_type = llvm::ArrayType::get(b_.getInt8Ty(), std::max<std::size_t>(flags, 1));
  auto* no_presets = new llvm::GlobalVariable(*module_, flags_type, true, llvm::GlobalValue::InternalLinkage,
                                              llvm::ConstantAggregateZero::get(flags_type), plan_.symbol_prefix + "no_presets");
  llvm::Value* preset_argument = function->getArg(4);
  llvm::Value* preset = b_.CreateSelect(b_.CreateIsNull(preset_argument),
                                        b_.CreateConstInBoundsGEP2_64(flags_type, no_presets, 0, 0), preset_argument);
  llvm::Value* yp_argument = function->getArg(2);
  llvm::Value* yp = b_.CreateSelect(b_.CreateIsNull(yp_argument), WorkBuffer(shell.unknown_count), yp_argument);
  llvm::Value* null = llvm::ConstantPointerNull::get(p);
  llvm::Value* work = function->getArg(5);
  // A new start: no loop has failed. The initialize chunks set the Newton start guesses.
  if (work_layout_.report_size > 0)
    b_.CreateStore(llvm::ConstantFP::get(Double(), 0.0), b_.CreateConstInBoundsGEP1_64(Double(), work, work_layout_.report_offset));
  CallChunks(ChunkGroup::Initialize, {llvm::ConstantFP::get(Double(), 0.0), function->getArg(1), yp, function->getArg(0),
                                      function->getArg(3), null, null, null, null, llvm::ConstantFP::get(Double(), 0.0),
                                      preset, work});
  b_.CreateRet(b_.getInt32(runtime::kModelOk));
}

void ModuleEmitter::DefineEvaluate() {
  llvm::Type* d = Double();
  llvm::PointerType* p = DoublePointer();
  llvm::Value* null = llvm::ConstantPointerNull::get(p);
  llvm::Value* no_flags = llvm::ConstantPointerNull::get(b_.getInt8PtrTy());
  llvm::Value* zero = llvm::ConstantFP::get(d, 0.0);
  EntryPointNames names = EntryPoints(plan_);
  if (plan_.shell.dae) {
    llvm::Function* f = EntryFunction(names.dae_residual, {d, p, p, p, p, p, p, p});
    llvm::Value* scratch = WorkBuffer(plan_.scratch_count);
    CallChunks(ChunkGroup::Evaluate, {f->getArg(0), f->getArg(1), f->getArg(2), f->getArg(3), f->getArg(4), f->getArg(5),
                                      f->getArg(6), scratch, null, zero, no_flags, entry_work_});
  } else {
    llvm::Function* f = EntryFunction(names.ode_rhs, {d, p, p, p, p, p, p});
    llvm::Value* scratch = WorkBuffer(plan_.scratch_count);
    CallChunks(ChunkGroup::Evaluate, {f->getArg(0), f->getArg(1), null, f->getArg(2), f->getArg(3), f->getArg(4),
                                      f->getArg(5), scratch, null, zero, no_flags, entry_work_});
  }
  b_.CreateRet(b_.getInt32(runtime::kModelOk));
}

void ModuleEmitter::DefineJacobian(bool dense) {
  llvm::Type* d = Double();
  llvm::PointerType* p = DoublePointer();
  const runtime::CompiledModel& shell = plan_.shell;
  const bool dae = shell.dae;
  EntryPointNames names = EntryPoints(plan_);
  std::string name = dae ? (dense ? names.dae_jacobian : names.dae_sparse_jacobian)
                         : (dense ? names.ode_jacobian : names.ode_sparse_jacobian);
  llvm::Function* f = dae ? EntryFunction(name, {d, p, p, p, p, d, p, p}) : EntryFunction(name, {d, p, p, p, p, p});
  llvm::Value* t = f->getArg(0);
  llvm::Value* y = f->getArg(1);
  llvm::Value* yp = dae ? static_cast<llvm::Value*>(f->getArg(2)) : llvm::ConstantPointerNull::get(p);
  llvm::Value* parameters = f->getArg(dae ? 3 : 2);
  llvm::Value* inputs = f->getArg(dae ? 4 : 3);
  llvm::Value* cj = dae ? static_cast<llvm::Value*>(f->getArg(5)) : llvm::ConstantFP::get(d, 0.0);
  llvm::Value* jac = f->getArg(dae ? 6 : 4);
  // In the order work_layout.cpp counts them.
  llvm::Value* values = dense ? WorkBuffer(shell.jacobian_pattern.nonzeros()) : jac;
  llvm::Value* residual = WorkBuffer(shell.unknown_count);
  llvm::Value* out = WorkBuffer(shell.output_count);
  llvm::Value* scratch = WorkBuffer(plan_.scratch_count);
  llvm::Value* no_flags = llvm::ConstantPointerNull::get(b_.getInt8PtrTy());
  std::vector<llvm::Value*> arguments{t,      y,   yp, parameters, inputs, residual, out,
                                      scratch, values, cj, no_flags, entry_work_};
  CallChunks(ChunkGroup::Evaluate, arguments);
  CallChunks(ChunkGroup::Jacobian, arguments);
  if (dense) {
    // Scatter the nonzeros into the zeroed column-major matrix.
    std::uint64_t n = shell.unknown_count;
    b_.CreateMemSet(jac, b_.getInt8(0), b_.getInt64(n * n * sizeof(double)), llvm::MaybeAlign(8));
    std::size_t nonzeros = plan_.dense_positions.size();
    if (nonzeros > 0) {
      std::vector<std::uint64_t> positions(plan_.dense_positions.begin(), plan_.dense_positions.end());
      llvm::Constant* table = llvm::ConstantDataArray::get(context_, positions);
      auto* global = new llvm::GlobalVariable(*module_, table->getType(), true, llvm::GlobalValue::InternalLinkage, table,
                                              plan_.symbol_prefix + "dense_positions");
      CountedLoop(nonzeros, "scatter", [&](llvm::Value* k) {
        llvm::Value* position =
            b_.CreateLoad(b_.getInt64Ty(), b_.CreateInBoundsGEP(table->getType(), global, {b_.getInt64(0), k}));
        llvm::Value* value = b_.CreateLoad(d, b_.CreateInBoundsGEP(d, values, k));
        b_.CreateStore(value, b_.CreateInBoundsGEP(d, jac, position));
      });
    }
  }
  b_.CreateRet(b_.getInt32(runtime::kModelOk));
}

void ModuleEmitter::DefineEntryPoints() {
  DefineInitialize();
  DefineEvaluate();
  if (plan_.has_jacobian) {
    DefineJacobian(false);
    DefineJacobian(true);
  }
}

void ModuleEmitter::DefineMetadata() {
  const runtime::CompiledModel& shell = plan_.shell;
  auto constant = [&](const std::string& name, llvm::Constant* value) {
    new llvm::GlobalVariable(*module_, value->getType(), true, llvm::GlobalValue::ExternalLinkage, value,
                             plan_.symbol_prefix + name);
  };
  auto count = [&](const std::string& name, std::uint64_t value) { constant(name, b_.getInt64(value)); };
  count("is_dae", shell.dae ? 1 : 0);
  count("parameter_count", shell.parameter_count);
  count("parameter_storage", shell.parameter_storage);
  count("unknown_count", shell.unknown_count);
  count("input_count", shell.input_count);
  count("output_count", shell.output_count);
  count("work_size", work_layout_.size);
  count("has_jacobian", plan_.has_jacobian ? 1 : 0);
  count("jacobian_nonzeros", shell.jacobian_pattern.nonzeros());
  auto integers = [&](const std::string& name, const std::vector<std::int64_t>& values) {
    std::vector<std::uint64_t> data(values.begin(), values.end());
    if (data.empty()) data.push_back(0);
    constant(name, llvm::ConstantDataArray::get(context_, data));
  };
  integers("jacobian_column_starts", shell.jacobian_pattern.column_starts);
  integers("jacobian_row_indices", shell.jacobian_pattern.row_indices);
  std::vector<double> ids = shell.differential_ids;
  if (ids.empty()) ids.push_back(0);
  constant("differential_ids", llvm::ConstantDataArray::get(context_, ids));
  auto names = [&](const std::string& name, const std::vector<std::string>& strings) {
    std::vector<llvm::Constant*> pointers;
    for (std::size_t i = 0; i < strings.size(); ++i) {
      llvm::Constant* text = llvm::ConstantDataArray::getString(context_, strings[i]);
      auto* global = new llvm::GlobalVariable(*module_, text->getType(), true, llvm::GlobalValue::PrivateLinkage, text,
                                              plan_.symbol_prefix + name + "_" + std::to_string(i));
      pointers.push_back(llvm::ConstantExpr::getPointerCast(global, b_.getInt8PtrTy()));
    }
    pointers.push_back(llvm::ConstantPointerNull::get(b_.getInt8PtrTy()));  // a terminating null
    auto* type = llvm::ArrayType::get(b_.getInt8PtrTy(), pointers.size());
    constant(name, llvm::ConstantArray::get(type, pointers));
  };
  names("parameter_names", shell.parameter_names);
  names("unknown_names", shell.unknown_names);
  names("input_names", shell.input_names);
  names("output_names", shell.output_names);
  // What a failure message names (docs/abi.md, "Failure reports").
  names("unknown_equations", shell.unknown_equations);
  names("unknown_guesses", shell.unknown_guesses);
  count("loop_report_offset", work_layout_.report_offset);
  count("newton_loop_count", shell.newton_loops.size());
  std::vector<std::int64_t> sizes;
  std::vector<std::string> members, equations, guesses;
  for (const runtime::NewtonLoop& loop : shell.newton_loops) {
    sizes.push_back(static_cast<std::int64_t>(loop.members.size()));
    members.insert(members.end(), loop.members.begin(), loop.members.end());
    equations.insert(equations.end(), loop.equations.begin(), loop.equations.end());
    guesses.insert(guesses.end(), loop.guesses.begin(), loop.guesses.end());
  }
  integers("newton_loop_sizes", sizes);
  names("newton_loop_members", members);
  names("newton_loop_equations", equations);
  names("newton_loop_guesses", guesses);
}

std::unique_ptr<llvm::Module> ModuleEmitter::Run() {
  for (ChunkRef ref : contents_.chunks) DefineChunk(ref);
  if (contents_.entry_points) DefineEntryPoints();
  if (contents_.metadata) DefineMetadata();
  return std::move(module_);
}

}  // namespace

ChunkedPlan ChunkPlan(const ModelPlan& plan, std::size_t budget, bool reroll) {
  ChunkedPlan chunks;
  if (reroll) {
    chunks.folded_evaluate = RerollUniformRuns(plan, plan.evaluate);
    chunks.folded_jacobian = RerollUniformRuns(plan, plan.jacobian);
  }
  chunks.initialize = SplitIntoChunks(plan.graph, plan.initialize, budget);
  chunks.evaluate = SplitIntoChunks(plan.graph, reroll ? chunks.folded_evaluate : plan.evaluate, budget);
  chunks.jacobian = SplitIntoChunks(plan.graph, reroll ? chunks.folded_jacobian : plan.jacobian, budget);
  return chunks;
}

std::size_t CodeSize(const ModelPlan& plan, const ChunkedPlan& chunks) {
  std::size_t nodes = 0;
  for (const auto* group : {&chunks.evaluate, &chunks.jacobian})
    for (std::span<const Step> chunk : *group) nodes += CountNodes(plan.graph, chunk);
  return nodes;
}

std::string ChunkName(const ModelPlan& plan, ChunkRef ref) {
  return plan.symbol_prefix + "chunk_" + GroupName(ref.group) + "_" + std::to_string(ref.index);
}

std::vector<ChunkRef> AllChunks(const ChunkedPlan& chunks) {
  std::vector<ChunkRef> refs;
  for (ChunkGroup group : {ChunkGroup::Initialize, ChunkGroup::Evaluate, ChunkGroup::Jacobian})
    for (std::size_t k = 0; k < Group(chunks, group).size(); ++k) refs.push_back({group, k});
  return refs;
}

EntryPointNames EntryPoints(const ModelPlan& plan) {
  EntryPointNames names;
  const std::string& prefix = plan.symbol_prefix;
  names.initialize = prefix + "initialize";
  if (plan.shell.dae) {
    names.dae_residual = prefix + "dae_residual";
    if (plan.has_jacobian) {
      names.dae_jacobian = prefix + "dae_jacobian";
      names.dae_sparse_jacobian = prefix + "dae_sparse_jacobian";
    }
  } else {
    names.ode_rhs = prefix + "ode_rhs";
    if (plan.has_jacobian) {
      names.ode_jacobian = prefix + "ode_jacobian";
      names.ode_sparse_jacobian = prefix + "ode_sparse_jacobian";
    }
  }
  return names;
}

std::unique_ptr<llvm::Module> EmitModule(llvm::LLVMContext& context, const ModelPlan& plan, const ChunkedPlan& chunks,
                                         const ModuleContents& contents) {
  return ModuleEmitter(context, plan, chunks, contents).Run();
}

}  // namespace cdpm::codegen
