#include "compiler/link/run_target.h"

#include "compiler/link/algorithm_choice.h"
#include "compiler/link/quoting.h"
#include "compiler/sema/suggest.h"

namespace cdpm::link {
namespace {

std::vector<std::string> MainFileNames(const ir::Program& program, bool applications) {
  std::vector<std::string> names;
  if (applications) {
    for (const ir::Application& app : program.applications) {
      if (app.in_main_file) names.push_back(app.name);
    }
  } else {
    for (const ir::ResolvedModel& model : program.models) {
      if (model.in_main_file) names.push_back(model.name);
    }
  }
  return names;
}

std::optional<RunTarget> FindTarget(const ir::Program& program, const RunOverrides& request, const std::string& app_name,
                                    const std::string& model_name, DiagnosticEngine& diagnostics) {
  if (!app_name.empty()) {
    for (const ir::Application& app : program.applications) {
      if (app.name == app_name) return RunTarget{app, false};
    }
    std::vector<std::string> all;
    for (const ir::Application& app : program.applications) all.push_back(app.name);
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchApplication, app_name, request.file,
                     sema::SuggestionSuffix(app_name, all) + (all.empty() ? "" : " (applications: " + JoinQuoted(all) + ")"));
    return std::nullopt;
  }
  for (std::uint32_t i = 0; i < program.models.size(); ++i) {
    if (program.models[i].name != model_name) continue;
    RunTarget target;
    target.single_model = true;
    ir::Component component;
    component.model = i;
    target.application.components.push_back(component);
    return target;
  }
  std::vector<std::string> all;
  for (const ir::ResolvedModel& m : program.models) all.push_back(m.name);
  diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchModel, model_name, request.file,
                   sema::SuggestionSuffix(model_name, all) + (all.empty() ? "" : " (models: " + JoinQuoted(all) + ")"));
  return std::nullopt;
}

}  // namespace

std::optional<RunTarget> ChooseRunTarget(const ir::Program& program, const RunOverrides& request,
                                         DiagnosticEngine& diagnostics) {
  std::string app_name = request.app;
  std::string model_name = request.model;
  if (app_name.empty() && model_name.empty()) {
    const std::vector<std::string> applications = MainFileNames(program, true);
    const std::vector<std::string> models = MainFileNames(program, false);
    if (applications.size() == 1) {
      app_name = applications.front();
    } else if (applications.empty() && models.size() == 1) {
      model_name = models.front();
    } else if (applications.empty() && models.empty()) {
      diagnostics.Emit(SourceSpan{}, DiagnosticId::NothingToRun, request.file);
      return std::nullopt;
    } else {
      std::string choices;
      if (!applications.empty()) choices += "applications " + JoinQuoted(applications);
      if (!models.empty()) choices += std::string(choices.empty() ? "" : "; ") + "models " + JoinQuoted(models);
      diagnostics.Emit(SourceSpan{}, DiagnosticId::SeveralThingsToRun, request.file, choices);
      return std::nullopt;
    }
  }
  std::optional<RunTarget> target = FindTarget(program, request, app_name, model_name, diagnostics);
  if (target && request.solver_type) {
    for (ir::Component& component : target->application.components) {
      component.solver_type = *request.solver_type;
      component.solver_type_span = {};
    }
  }
  if (target) {
    ResolveAutoSolverType(request, target->single_model, program.models, target->application.components, diagnostics);
  }
  return target;
}

}  // namespace cdpm::link
