#include "compiler/link/run_target.h"

#include <algorithm>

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

// The request's SolverType for every component, and Auto resolved.
std::optional<RunTarget> Prepared(std::optional<RunTarget> target, const ir::Program& program,
                                  const RunOverrides& request, DiagnosticEngine& diagnostics) {
  if (!target) return target;
  if (request.solver_type) {
    for (ir::Component& component : target->application.components) {
      component.solver_type = *request.solver_type;
      component.solver_type_span = {};
    }
  }
  ResolveAutoSolverType(request, target->single_model, program.models, target->application.components, diagnostics);
  return target;
}

const ir::System* FindSystem(const ir::Program& program, const std::string& name) {
  for (const ir::System& system : program.systems) {
    if (system.name == name) return &system;
  }
  return nullptr;
}

bool HasApplication(const ir::Program& program, const std::string& name) {
  return std::any_of(program.applications.begin(), program.applications.end(),
                     [&](const ir::Application& app) { return app.name == name; });
}

bool HasModel(const ir::Program& program, const std::string& name) {
  return std::any_of(program.models.begin(), program.models.end(),
                     [&](const ir::ResolvedModel& model) { return model.name == name; });
}

const ir::System* ChooseSystem(const ir::Program& program, const RunOverrides& request, DiagnosticEngine& diagnostics) {
  if (const ir::System* system = FindSystem(program, request.system)) return system;
  if (HasApplication(program, request.system)) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::TargetNamedAsSystem, request.system, "an application", "--app",
                     request.system);
  } else if (HasModel(program, request.system)) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::TargetNamedAsSystem, request.system, "a model", "--model",
                     request.system);
  } else {
    std::vector<std::string> all;
    for (const ir::System& system : program.systems) all.push_back(system.name);
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchSystem, request.system, request.file,
                     sema::SuggestionSuffix(request.system, all) + (all.empty() ? "" : " (systems: " + JoinQuoted(all) + ")"));
  }
  return nullptr;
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
  return Prepared(FindTarget(program, request, app_name, model_name, diagnostics), program, request, diagnostics);
}

std::optional<RunChoice> ChooseRun(const ir::Program& program, const RunOverrides& request,
                                   DiagnosticEngine& diagnostics) {
  if (!request.system.empty()) {
    const ir::System* system = ChooseSystem(program, request, diagnostics);
    if (system == nullptr) return std::nullopt;
    return RunChoice{system, std::nullopt};
  }
  for (const std::string* named : {&request.app, &request.model}) {
    const bool as_app = named == &request.app;
    if (named->empty() || FindSystem(program, *named) == nullptr) continue;
    if (as_app ? HasApplication(program, *named) : HasModel(program, *named)) continue;
    diagnostics.Emit(SourceSpan{}, DiagnosticId::SystemNamedAsTarget, *named, as_app ? "an application" : "a model",
                     *named);
    return std::nullopt;
  }
  if (request.app.empty() && request.model.empty()) {
    std::vector<const ir::System*> systems;
    for (const ir::System& system : program.systems) {
      if (system.in_main_file) systems.push_back(&system);
    }
    if (systems.size() == 1) return RunChoice{systems.front(), std::nullopt};
    if (systems.size() > 1) {
      std::vector<std::string> names;
      for (const ir::System* system : systems) names.push_back(system->name);
      diagnostics.Emit(SourceSpan{}, DiagnosticId::SeveralSystemsToRun, request.file, "systems " + JoinQuoted(names));
      return std::nullopt;
    }
  }
  std::optional<RunTarget> target = ChooseRunTarget(program, request, diagnostics);
  if (!target) return std::nullopt;
  return RunChoice{nullptr, std::move(target)};
}

std::optional<RunTarget> MemberTarget(const ir::Program& program, const ir::SystemMember& member,
                                      const RunOverrides& request, DiagnosticEngine& diagnostics) {
  return Prepared(RunTarget{program.applications.at(member.application), false}, program, request, diagnostics);
}

}  // namespace cdpm::link
