// include/cdpm/cdpm.h on top of the link library: load, compile, link, run.

#include <sstream>

#include <fmt/format.h>

#include "cdpm/cdpm.h"
#include "compiler/diagnostics/render.h"
#include "compiler/link/link_application.h"
#include "compiler/link/refusal_diagnostic.h"
#include "compiler/sema/load_program.h"
#include "runtime/output/csv_writer.h"

namespace cdpm {
namespace {

// Collects rows, or hands each to the caller's callback.
class RowCollector final : public runtime::SimulationObserver {
 public:
  RowCollector(Results& results, const RowCallback& on_row) : results_(results), on_row_(on_row) {}
  void OnStart(const runtime::ResultLayout& layout, double) override {
    layout_ = &layout;
    results_.columns = {"time"};
    results_.columns.insert(results_.columns.end(), layout.names.begin(), layout.names.end());
  }
  bool OnRow(double time) override {
    std::vector<double> row = {time};
    for (const double* value : layout_->values) row.push_back(*value);
    if (on_row_) return on_row_(row);
    results_.rows.push_back(std::move(row));
    return true;
  }
  bool OnEnd(const runtime::RunOutcome&) override { return true; }

 private:
  Results& results_;
  const RowCallback& on_row_;
  const runtime::ResultLayout* layout_ = nullptr;
};

std::vector<std::string> Assignments(const std::vector<std::pair<std::string, double>>& values) {
  std::vector<std::string> texts;
  for (const auto& [name, value] : values) texts.push_back(fmt::format("{}={}", name, value));  // shortest exact form
  return texts;
}

}  // namespace

struct Project::State {
  std::vector<std::string> import_paths;
  std::string file;
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  std::optional<ir::Program> program;
};

Project::Project(std::vector<std::string> import_paths) : state_(std::make_unique<State>()) {
  state_->import_paths = std::move(import_paths);
}

Project::~Project() = default;

bool Project::Load(const std::string& path) {
  state_->file = path;
  state_->program = sema::LoadProgram(path, state_->sources, state_->diagnostics, {{}, state_->import_paths});
  return state_->program.has_value();
}

std::vector<std::string> Project::Models() const {
  std::vector<std::string> names;
  if (state_->program) {
    for (const ir::ResolvedModel& model : state_->program->models) {
      if (model.in_main_file) names.push_back(model.name);
    }
  }
  return names;
}

std::vector<std::string> Project::Applications() const {
  std::vector<std::string> names;
  if (state_->program) {
    for (const ir::Application& app : state_->program->applications) {
      if (app.in_main_file) names.push_back(app.name);
    }
  }
  return names;
}

std::vector<std::string> Project::Components(const std::string& application) const {
  std::vector<std::string> names;
  if (!state_->program) return names;
  for (const ir::Application& app : state_->program->applications) {
    if (app.name != application) continue;
    for (const ir::Component& component : app.components) names.push_back(component.name);
  }
  return names;
}

std::vector<std::string> Project::Parameters(const std::string& model) const {
  std::vector<std::string> names;
  if (!state_->program) return names;
  for (const ir::ResolvedModel& resolved : state_->program->models) {
    if (resolved.name != model) continue;
    for (const ir::Variable& parameter : resolved.parameters) names.push_back(parameter.name);
  }
  return names;
}

std::optional<Results> Project::Run(const RunSettings& settings, const RowCallback& on_row) {
  if (!state_->program) return std::nullopt;
  DiagnosticEngine& diagnostics = state_->diagnostics;
  link::RunOverrides request;
  request.file = state_->file;
  request.model = settings.model;
  request.app = settings.app;
  request.solver = settings.solver;
  request.params = Assignments(settings.params);
  request.properties = Assignments(settings.properties);
  request.stop = settings.stop;
  request.step = settings.step;
  request.fs = settings.fs;
  request.output_step = settings.output_step;
  const std::optional<link::RunTarget> target = link::ChooseRunTarget(*state_->program, request, diagnostics);
  if (!target) return std::nullopt;
  const std::optional<link::Algorithms> algorithms = link::ChooseAlgorithms(target->application, request, diagnostics);
  if (!algorithms) return std::nullopt;
  const std::optional<std::vector<link::ComponentCode>> code =
      link::CompileComponents(*state_->program, *target, *algorithms, diagnostics);
  if (!code) return std::nullopt;
  std::optional<link::RunPlan> plan = link::LinkApplication(*target, state_->program->models, *code, request, diagnostics);
  if (!plan) return std::nullopt;
  runtime::SimulatorManager manager;
  if (runtime::MaybeRefusal refusal = manager.Setup(plan->settings, std::move(plan->components), std::move(plan->routes))) {
    link::EmitRefusal(*refusal, diagnostics);
    return std::nullopt;
  }
  Results results;
  RowCollector collector(results, on_row);
  manager.AddObserver(collector);
  const runtime::RunOutcome outcome = manager.Run();
  if (outcome.end == runtime::RunEnd::SolverFailed) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::SolverFailed, runtime::FailureMessage(outcome.failure));
    return std::nullopt;
  }
  return results;
}

std::string Project::DiagnosticsText() const {
  std::ostringstream text;
  RenderConsole(state_->diagnostics, text);
  return text.str();
}

}  // namespace cdpm
