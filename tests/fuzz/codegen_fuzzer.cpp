// Small models through the whole compiler and one evaluation: parse, resolve,
// analyse for the model's SolverType, JIT-compile, initialise, evaluate the
// derivatives or residuals once, and the Jacobian when there is one. A model
// that the front end accepts must compile; any compile error is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "compiler/analysis/analyse.h"
#include "compiler/jit/compile_model.h"
#include "compiler/sema/load_program.h"
#include "runtime/model/model_instance.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Keeps each execution in milliseconds; bigger models are the benchmarks' job.
constexpr std::size_t kMaxInputBytes = 4096;
constexpr std::size_t kMaxUnknowns = 64;
constexpr std::size_t kMaxGraphNodes = 4000;

bool SmallEnough(const cdpm::ir::ResolvedModel& model) {
  return model.states.size() + model.algebraics.size() + model.defined.size() <= kMaxUnknowns &&
         model.graph.size() <= kMaxGraphNodes;
}

// Every SolverType is exercised; the input's length picks one, so that an
// input always takes the same path.
cdpm::ir::SolverType SolverTypeFor(std::size_t size) {
  constexpr cdpm::ir::SolverType kTypes[] = {cdpm::ir::SolverType::Auto, cdpm::ir::SolverType::Ode,
                                             cdpm::ir::SolverType::Dae};
  return kTypes[size % 3];
}

void EvaluateOnce(const cdpm::runtime::CompiledModel& compiled) {
  cdpm::runtime::ModelInstance instance(compiled);
  std::vector<unsigned char> preset(compiled.parameter_count + compiled.unknown_count + compiled.input_count, 0);
  if (instance.Initialize(preset.data()) != cdpm::runtime::kModelOk) return;
  std::vector<double> values(compiled.unknown_count, 0.0);
  std::vector<double> jacobian(compiled.unknown_count * compiled.unknown_count, 0.0);
  if (compiled.dae) {
    instance.Residual(0.0, instance.y.data(), instance.yp.data(), values.data());
    if (compiled.dae_jacobian) instance.DaeJacobian(0.0, instance.y.data(), instance.yp.data(), 1.0, jacobian.data());
  } else {
    instance.Rhs(0.0, instance.y.data(), values.data());
    if (compiled.ode_jacobian) instance.OdeJacobian(0.0, instance.y.data(), jacobian.data());
  }
  instance.UpdateOutputs(0.0);
}

void CompileAndEvaluate(const cdpm::ir::ResolvedModel& model, cdpm::ir::SolverType solver_type,
                        cdpm::DiagnosticEngine& diagnostics) {
  if (!SmallEnough(model)) return;
  std::optional<cdpm::analysis::AnalysedModel> analysed = cdpm::analysis::Analyse(model, solver_type, diagnostics);
  if (!analysed) return;
  cdpm::jit::CompileOptions options;
  options.threads = 1;
  options.level = cdpm::jit::OptimizationLevel::O1;
  llvm::Expected<cdpm::runtime::CompiledModel> compiled = cdpm::jit::CompileModel(*analysed, options);
  if (!compiled) {
    std::fprintf(stderr, "codegen failed on an analysed model: %s\n", llvm::toString(compiled.takeError()).c_str());
    std::abort();
  }
  EvaluateOnce(*compiled);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return -1;  // not added to the corpus
  cdpm::SourceManager sources;
  cdpm::DiagnosticEngine diagnostics(sources);
  std::optional<cdpm::ir::Program> program =
      cdpm::sema::LoadProgram(cdpm::fuzz::WriteInputFile(data, size), sources, diagnostics);
  if (!program) return 0;
  for (const cdpm::ir::ResolvedModel& model : program->models)
    CompileAndEvaluate(model, SolverTypeFor(size), diagnostics);
  return 0;
}
