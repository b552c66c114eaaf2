#include "compiler/jit/compile_model.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "compiler/codegen/dense_solve.h"
#include "compiler/codegen/ir_emitter.h"
#include "compiler/codegen/model_plan.h"
#include "compiler/codegen/work_layout.h"
#include "compiler/jit/jit_session.h"

namespace cdpm::jit {

using codegen::AllChunks;
using codegen::ChunkedPlan;
using codegen::ChunkRef;
using codegen::CodeSize;
using codegen::EmitModule;
using codegen::EntryPointNames;
using codegen::kDenseSolveSymbol;
using codegen::ModelPlan;
using codegen::ModuleContents;
using codegen::PlanModel;

namespace {

constexpr std::size_t kLargeModelNodes = 50000;

struct PendingModule {
  ModuleContents contents;
  std::unique_ptr<llvm::LLVMContext> context;
  std::unique_ptr<llvm::Module> module;
};

// Splits the chunks into about two modules per thread, so that ORC can
// compile them concurrently; the first module also holds the entry points.
std::vector<PendingModule> PartitionModules(const ChunkedPlan& chunks, unsigned threads) {
  std::vector<ChunkRef> refs = AllChunks(chunks);
  std::size_t count = std::clamp<std::size_t>(refs.size() / 2, 1, 2 * std::max(1u, threads));
  std::vector<PendingModule> modules(count);
  for (std::size_t k = 0; k < refs.size(); ++k) modules[k * count / refs.size()].contents.chunks.push_back(refs[k]);
  modules.front().contents.entry_points = true;
  return modules;
}

void EmitInParallel(const ModelPlan& plan, const ChunkedPlan& chunks, std::vector<PendingModule>& modules,
                    unsigned threads) {
  auto emit_from = [&](std::size_t first) {
    for (std::size_t k = first; k < modules.size(); k += std::max(1u, threads)) {
      modules[k].context = std::make_unique<llvm::LLVMContext>();
      modules[k].module = EmitModule(*modules[k].context, plan, chunks, modules[k].contents);
    }
  };
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads && t < modules.size(); ++t) workers.emplace_back(emit_from, t);
  emit_from(0);
  for (std::thread& worker : workers) worker.join();
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t InstructionCount(const std::vector<PendingModule>& modules) {
  std::size_t count = 0;
  for (const PendingModule& pending : modules)
    for (const llvm::Function& function : *pending.module) count += function.getInstructionCount();
  return count;
}

template <typename Function>
Function At(std::uint64_t address) {
  return reinterpret_cast<Function>(static_cast<std::uintptr_t>(address));
}

}  // namespace

jit::OptimizationLevel LevelForSize(std::size_t nodes) {
  return nodes < kLargeModelNodes ? jit::OptimizationLevel::O2 : jit::OptimizationLevel::O0;
}

llvm::Expected<runtime::CompiledModel> CompileModel(const analysis::AnalysedModel& analysed,
                                                    const CompileOptions& options) {
  CompileStatistics unused;
  CompileStatistics& statistics = options.statistics ? *options.statistics : unused;
  auto start = std::chrono::steady_clock::now();
  ModelPlan plan = PlanModel(analysed, options.jacobians, options.sources);
  ChunkedPlan chunks = ChunkPlan(plan, options.chunk_budget, options.reroll);
  std::size_t nodes = CodeSize(plan, chunks);
  statistics.plan_seconds = SecondsSince(start);
  statistics.expression_nodes = nodes;

  jit::SessionOptions session_options;
  session_options.compile_threads = options.threads;
  session_options.level = options.level.value_or(LevelForSize(nodes));
  auto session = jit::Session::Create(session_options);
  if (!session) return session.takeError();
  if (llvm::Error error = (*session)->DefineHostSymbols({{kDenseSolveSymbol, reinterpret_cast<const void*>(&cdpm_solve_dense)}}))
    return error;

  start = std::chrono::steady_clock::now();
  std::vector<PendingModule> modules = PartitionModules(chunks, options.threads);
  for (PendingModule& pending : modules)
    pending.contents.for_fast_selection = session_options.level == jit::OptimizationLevel::O0;
  EmitInParallel(plan, chunks, modules, options.threads);
  statistics.emit_seconds = SecondsSince(start);
  statistics.chunks = AllChunks(chunks).size();
  statistics.modules = modules.size();
  statistics.ir_instructions = InstructionCount(modules);
  statistics.level = session_options.level;
  start = std::chrono::steady_clock::now();
  for (PendingModule& pending : modules)
    if (llvm::Error error = (*session)->AddModule(std::move(pending.module), std::move(pending.context)))
      return error;

  EntryPointNames names = EntryPoints(plan);
  std::vector<std::string> wanted{names.initialize};
  for (const std::string* name : {&names.ode_rhs, &names.dae_residual, &names.ode_jacobian, &names.ode_sparse_jacobian,
                                  &names.dae_jacobian, &names.dae_sparse_jacobian})
    if (!name->empty()) wanted.push_back(*name);
  // One chunk of every other module too, so that all modules start compiling
  // at once rather than when linking the entry points reaches them.
  std::vector<std::string> looked_up = wanted;
  for (std::size_t k = 1; k < modules.size(); ++k)
    if (!modules[k].contents.chunks.empty()) looked_up.push_back(ChunkName(plan, modules[k].contents.chunks.front()));
  auto addresses = (*session)->Lookup(looked_up);
  if (!addresses) return addresses.takeError();
  statistics.native_seconds = SecondsSince(start);

  const codegen::WorkLayout work = codegen::LayOutWork(plan);
  runtime::CompiledModel model = std::move(plan.shell);
  model.work_size = work.size;
  model.loop_report_offset = work.report_offset;
  auto address_of = [&](const std::string& name) -> std::uint64_t {
    if (name.empty()) return 0;
    auto found = std::find(wanted.begin(), wanted.end(), name);
    return (*addresses)[static_cast<std::size_t>(found - wanted.begin())];
  };
  model.initialize = At<runtime::InitializeFn>(address_of(names.initialize));
  model.ode_rhs = At<runtime::OdeRhsFn>(address_of(names.ode_rhs));
  model.dae_residual = At<runtime::DaeResidualFn>(address_of(names.dae_residual));
  model.ode_jacobian = At<runtime::OdeJacobianFn>(address_of(names.ode_jacobian));
  model.ode_sparse_jacobian = At<runtime::OdeSparseJacobianFn>(address_of(names.ode_sparse_jacobian));
  model.dae_jacobian = At<runtime::DaeJacobianFn>(address_of(names.dae_jacobian));
  model.dae_sparse_jacobian = At<runtime::DaeSparseJacobianFn>(address_of(names.dae_sparse_jacobian));
  model.code_owner = std::shared_ptr<const jit::Session>(std::move(*session));
  return model;
}

}  // namespace cdpm::jit
