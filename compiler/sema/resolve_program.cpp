#include "compiler/sema/resolve_program.h"

#include <string>
#include <unordered_map>

#include "compiler/sema/application_resolver.h"
#include "compiler/sema/function_checks.h"
#include "compiler/sema/model_resolver.h"
#include "compiler/sema/system_resolver.h"

namespace cdpm::sema {

ir::Program ResolveProgram(const std::vector<SourceModule>& modules, DiagnosticEngine& diagnostics) {
  GlobalScope globals;
  for (const SourceModule& module : modules) globals.AddModule(module, diagnostics);
  CheckFunctions(globals, diagnostics);

  std::vector<ModelResolution> models;
  std::unordered_map<std::string, std::uint32_t> model_index;
  models.reserve(globals.models().entries.size());
  for (const ModelEntry& entry : globals.models().entries) {
    model_index.emplace(entry.model->name.text, static_cast<std::uint32_t>(models.size()));
    models.push_back(ResolveModel(entry, globals, diagnostics));
  }

  ir::Program program;
  for (const ApplicationEntry& entry : globals.applications().entries) {
    program.applications.push_back(ResolveApplication(entry, models, model_index, globals, diagnostics));
  }
  for (const SystemEntry& entry : globals.systems().entries) {
    program.systems.push_back(ResolveSystem(entry, program.applications, models, model_index, globals, diagnostics));
  }
  program.models.reserve(models.size());
  for (ModelResolution& resolution : models) program.models.push_back(std::move(resolution.model));
  return program;
}

}  // namespace cdpm::sema
