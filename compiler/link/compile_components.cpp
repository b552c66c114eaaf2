#include "compiler/link/compile_components.h"

#include <map>

#include "compiler/jit/compile_model.h"
#include "compiler/link/component_analysis.h"
#include "compiler/link/quoting.h"
#include "runtime/integrators/linear_algebra_memory.h"

namespace cdpm::link {
namespace {

// The number of unknowns of the analysed model, as the compiled one will have.
std::size_t UnknownCount(const analysis::AnalysedModel& analysed) {
  return analysed.form == analysis::EvaluationForm::Dae ? analysed.unknowns.size() : analysed.model.states.size();
}

}  // namespace

std::optional<std::vector<ComponentCode>> CompileComponents(const ir::Program& program, const RunTarget& target,
                                                            const Algorithms& algorithms, DiagnosticEngine& diagnostics) {
  std::map<std::pair<std::uint32_t, ir::SolverType>, ComponentCode> cache;
  const std::uint64_t available = runtime::AvailableMemoryBytes();
  std::vector<ComponentCode> compiled;
  bool ok = true;
  for (const ir::Component& component : target.application.components) {
    const ir::ResolvedModel& resolved = program.models.at(component.model);
    const auto key = std::make_pair(component.model, component.solver_type);
    auto found = cache.find(key);
    if (found == cache.end()) {
      std::optional<analysis::AnalysedModel> analysed = AnalyseComponent(
          resolved, component.solver_type, component.solver_type_span, PassOn::Everything, diagnostics);
      if (!analysed) {
        ok = false;
        continue;
      }
      const runtime::AlgorithmInfo& algorithm = *algorithms.For(analysed->form == analysis::EvaluationForm::Dae).info;
      if (!algorithm.sparse_linear_solver) {
        const std::string who =
            target.single_model ? "model " + Quoted(resolved.name) : "component " + Quoted(component.name);
        if (std::optional<std::string> error =
                runtime::CheckDenseMatrixMemory(algorithm, who, UnknownCount(*analysed), false, available)) {
          diagnostics.Emit(SourceSpan{}, DiagnosticId::DenseMatricesTooLarge, *error);
          return std::nullopt;
        }
      }
      jit::CompileOptions compile_options;
      compile_options.jacobians = algorithm.uses_jacobian;
      compile_options.sources = &diagnostics.sources();
      llvm::Expected<runtime::CompiledModel> code = jit::CompileModel(*analysed, compile_options);
      if (!code) {
        diagnostics.Emit(resolved.span, DiagnosticId::CannotCompileModel, resolved.name, llvm::toString(code.takeError()));
        ok = false;
        continue;
      }
      ComponentCode entry{std::make_shared<const runtime::CompiledModel>(std::move(*code))};
      found = cache.emplace(key, std::move(entry)).first;
    }
    compiled.push_back(found->second);
  }
  if (!ok || diagnostics.has_errors()) return std::nullopt;
  return compiled;
}

}  // namespace cdpm::link
