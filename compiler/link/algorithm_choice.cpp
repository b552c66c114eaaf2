#include "compiler/link/algorithm_choice.h"

#include "compiler/analysis/structure.h"
#include "compiler/link/quoting.h"
#include "compiler/sema/suggest.h"

namespace cdpm::link {

using runtime::AlgorithmCatalogue;
using runtime::AlgorithmInfo;
using runtime::AlgorithmKind;

const AlgorithmInfo* FindAlgorithm(const std::string& name, DiagnosticEngine& diagnostics) {
  const AlgorithmInfo* info = AlgorithmCatalogue::Instance().Find(name);
  if (info != nullptr) return info;
  const std::vector<std::string> names = AlgorithmCatalogue::Instance().Names();
  diagnostics.Emit(SourceSpan{}, DiagnosticId::UnknownAlgorithm, name, sema::SuggestionSuffix(name, names),
                   JoinQuoted(names));
  return nullptr;
}

void ResolveAutoSolverType(const RunOverrides& request, bool single_model, std::span<const ir::ResolvedModel> models,
                           std::vector<ir::Component>& components, DiagnosticEngine& diagnostics) {
  if (!single_model || request.solver_type || request.solver.empty()) return;
  const AlgorithmInfo* solver = AlgorithmCatalogue::Instance().Find(request.solver);
  if (solver == nullptr || solver->kind != AlgorithmKind::Ode) return;
  for (ir::Component& component : components) {
    if (component.solver_type != ir::SolverType::Auto) continue;
    component.solver_type = ir::SolverType::Ode;
    const ir::ResolvedModel& model = models[component.model];
    if (analysis::IsDaeForm(model) || !analysis::AnalyseStructure(model).loops.empty())
      diagnostics.Emit(SourceSpan{}, DiagnosticId::AutoSolvedAsOde, solver->name, model.name);
  }
}

std::optional<Algorithms> ChooseAlgorithms(const ir::Application& app, const RunOverrides& request,
                                           DiagnosticEngine& diagnostics) {
  const AlgorithmInfo* solver = nullptr;
  if (!request.solver.empty()) {
    solver = FindAlgorithm(request.solver, diagnostics);
    if (solver == nullptr) return std::nullopt;
  }
  const auto choose = [&](AlgorithmChoice& choice, const std::optional<ir::IntegratorChoice>& integrator,
                          AlgorithmKind kind, std::string_view unnamed) {
    const std::string name = integrator ? integrator->algorithm : std::string(unnamed);
    choice.info = solver != nullptr && solver->kind == kind ? solver : AlgorithmCatalogue::Instance().Find(name);
    if (choice.info == nullptr) {
      diagnostics.Emit(SourceSpan{}, DiagnosticId::AlgorithmNotInBuild, name);
      return false;
    }
    if (!integrator) return true;
    for (const ir::PropertySetting& setting : integrator->properties) {
      const std::optional<runtime::PropertyId> id = runtime::FindProperty(setting.name);
      if (id && !choice.info->Accepts(*id)) continue;  // the block's setting is for the algorithm --solver replaced
      if (std::optional<std::string> error =
              runtime::ApplyProperty(*choice.info, setting.name, setting.value, choice.properties)) {
        diagnostics.Emit(SourceSpan{}, DiagnosticId::PropertyRejected, *error);
        return false;
      }
    }
    return true;
  };
  Algorithms algorithms;
  if (!choose(algorithms.ode, app.ode_integrator, AlgorithmKind::Ode, runtime::kDefaultOdeAlgorithm)) return std::nullopt;
  if (!choose(algorithms.dae, app.dae_integrator, AlgorithmKind::Dae, runtime::kDefaultDaeAlgorithm)) return std::nullopt;
  return algorithms;
}

}  // namespace cdpm::link
