// `cdpm check FILE`: load and check a file, print its diagnostics and a report.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compiler/analysis/analyse.h"
#include "compiler/analysis/explain_loops.h"
#include "compiler/analysis/node_names.h"
#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/link/component_analysis.h"
#include "compiler/driver/console.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/sema/load_program.h"
#include "compiler/sema/suggest.h"
#include "runtime/catalogue/algorithm_catalogue.h"

namespace cdpm::driver {
namespace {

struct CheckOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;  // --model: report on this model only
  std::string app;    // --app: report on this application and its components' models
  bool json = false;
  bool explain_loops = false;  // print each loop's members and incidence after its model's line
  bool explain_index = false;  // print each reduced DAE's matching and Pantelides steps after its model's line
};

// Larger files are refused before they are read: source offsets are 32-bit,
// and no model needs this much text.
constexpr std::uintmax_t kMaxSourceBytes = 64u * 1024 * 1024;

// What the check found, beyond the diagnostics: one summary line and one
// JSON object per model and per application.
struct CheckResult {
  std::vector<std::string> summaries;
  nlohmann::json models = nlohmann::json::array();
  nlohmann::json applications = nlohmann::json::array();
  nlohmann::json systems = nlohmann::json::array();
  bool nothing_named = false;  // --model or --app names nothing in the file
};


// Whether the main file can be read, or the reason it cannot. LoadProgram
// reads it (and its imports); this tells a usage error from a model error.
bool CheckReadable(const std::string& path, DiagnosticEngine& diagnostics) {
  std::error_code error;
  const auto refuse = [&](const std::string& reason) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::CannotReadFile, path, reason);
    return false;
  };
  if (std::filesystem::is_directory(path, error)) return refuse("it is a directory");
  std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxSourceBytes) return refuse("the file is larger than the 64 MiB limit for source files");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return refuse(std::strerror(errno));
  return true;
}

std::string Counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

std::vector<std::string> NamesOf(const std::vector<ir::Variable>& variables) {
  std::vector<std::string> names;
  names.reserve(variables.size());
  for (const ir::Variable& variable : variables) names.push_back(variable.name);
  return names;
}

// Units of every variable that declares one, by variable name.
nlohmann::json UnitsOf(const ir::ResolvedModel& model) {
  nlohmann::json units = nlohmann::json::object();
  for (const auto* variables : {&model.parameters, &model.inputs, &model.states, &model.algebraics, &model.defined}) {
    for (const ir::Variable& variable : *variables) {
      if (!variable.unit.empty()) units[variable.name] = variable.unit;
    }
  }
  return units;
}

// "1 loop (dtheta.ddt, dphi.ddt)"; several loops are separated by "; ".
std::string LoopSummary(const ir::ResolvedModel& model, const std::vector<analysis::AlgebraicLoop>& loops) {
  std::string text = Counted(loops.size(), "loop");
  if (loops.empty()) return text;
  text += " (";
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (i > 0) text += "; ";
    text += analysis::CompactList(model, loops[i].members);
  }
  return text + ")";
}

nlohmann::json LoopsJson(const ir::ResolvedModel& model, const std::vector<analysis::AlgebraicLoop>& loops) {
  nlohmann::json json = nlohmann::json::array();
  for (const analysis::AlgebraicLoop& loop : loops) {
    std::vector<std::string> members;
    for (analysis::NodeRef member : loop.members) members.push_back(analysis::NodeName(model, member));
    json.push_back({{"members", members}, {"linear", loop.linear}});
  }
  return json;
}

// "pendulum.cdpm:8:5"
std::string LocationText(const SourceManager& sources, SourceSpan span) {
  if (!span.valid()) return "";
  LineColumn at = sources.ResolveBegin(span);
  return fmt::format("{}:{}:{}", sources.file(span.file).path, at.line, at.column);
}

// The index, the differentiated equations with their counts, and the state selection.
nlohmann::json IndexJson(const ir::ResolvedModel& model, const analysis::CheckResult& checked,
                         const SourceManager& sources) {
  if (!checked.index_report) return {{"index", checked.structural_index < 0 ? nlohmann::json() : nlohmann::json(checked.structural_index)}};
  const analysis::IndexReport& report = *checked.index_report;
  nlohmann::json differentiated = nlohmann::json::array();
  for (const analysis::DifferentiatedEquation& entry : report.differentiated) {
    const ir::Equation& equation = model.equations.at(entry.equation);
    differentiated.push_back({{"equation", analysis::EquationText(sources, equation.span)},
                              {"location", LocationText(sources, equation.span)},
                              {"times", entry.times}});
  }
  nlohmann::json choices = nlohmann::json::array();
  for (const analysis::StateChoice& choice : report.choices) {
    choices.push_back({{"candidates", choice.candidates}, {"states", choice.states}, {"constraints", choice.constraints}});
  }
  return {{"index", report.index},
          {"differentiated", differentiated},
          {"dummy_derivatives", report.dummies},
          {"fixed_states", report.fixed_states},
          {"state_sets", choices}};
}

const char* ActionKindName(ir::WhenAction::Kind kind) {
  switch (kind) {
    case ir::WhenAction::Kind::Reinit: return "reinit";
    case ir::WhenAction::Kind::Assign: return "assign";
    case ir::WhenAction::Kind::Terminate: return "terminate";
  }
  return "reinit";
}

// The relations event lowering watches, and the `when` clauses.
nlohmann::json EventsJson(const ir::ResolvedModel& model, const analysis::CheckResult& checked,
                          const SourceManager& sources) {
  nlohmann::json crossings = nlohmann::json::array();
  for (const ir::CrossingInfo& crossing : checked.crossings) {
    crossings.push_back({{"text", crossing.text},
                         {"location", LocationText(sources, crossing.span)},
                         {"kind", crossing.time_sign != 0 ? "time" : "state"},
                         {"strict", crossing.strict}});
  }
  nlohmann::json clauses = nlohmann::json::array();
  for (const ir::WhenClause& clause : model.when_clauses) {
    nlohmann::json actions = nlohmann::json::array();
    nlohmann::json terminate;  // null unless the clause terminates the run
    for (const ir::WhenAction& action : clause.actions) {
      nlohmann::json entry = {{"kind", ActionKindName(action.kind)}, {"location", LocationText(sources, action.span)}};
      if (action.kind == ir::WhenAction::Kind::Reinit) entry["target"] = model.states.at(action.target).name;
      if (action.kind == ir::WhenAction::Kind::Assign) entry["target"] = model.inputs.at(action.target).name;
      if (action.kind == ir::WhenAction::Kind::Terminate) {
        entry["reason"] = action.reason;
        terminate = action.reason;
      }
      actions.push_back(std::move(entry));
    }
    clauses.push_back({{"condition", clause.condition_span.valid() ? analysis::EquationText(sources, clause.condition_span) : ""},
                       {"location", LocationText(sources, clause.span)},
                       {"actions", actions},
                       {"terminate", terminate}});
  }
  return {{"crossings", crossings}, {"when_clauses", clauses}};
}

// ", 1 when block, 2 crossings, 1 time event"; empty for a model without events.
std::string EventSummary(const ir::ResolvedModel& model, const analysis::CheckResult& checked) {
  if (model.when_clauses.empty() && checked.crossings.empty()) return "";
  std::size_t time_events = 0;
  for (const ir::CrossingInfo& crossing : checked.crossings) time_events += crossing.time_sign != 0 ? 1 : 0;
  return ", " + Counted(model.when_clauses.size(), "when block") + ", " +
         Counted(checked.crossings.size() - time_events, "crossing") + ", " + Counted(time_events, "time event");
}

std::vector<std::string> NamesOf(const std::vector<ir::Variable>& variables, ir::VarKind kind) {
  std::vector<std::string> names;
  for (const ir::Variable& variable : variables) {
    if (variable.kind == kind) names.push_back(variable.name);
  }
  return names;
}

nlohmann::json ModelJson(const ir::ResolvedModel& model, const analysis::CheckResult& checked,
                         const SourceManager& sources) {
  std::vector<std::string> outputs;
  for (const ir::Variable& variable : model.defined) {
    if (variable.kind == ir::VarKind::Output) outputs.push_back(variable.name);
  }
  return {{"name", model.name},
          {"class", std::string(analysis::ModelClassName(checked.model_class))},
          {"parameters", NamesOf(model.parameters)},
          {"inputs", NamesOf(model.inputs, ir::VarKind::Input)},
          {"discretes", NamesOf(model.inputs, ir::VarKind::Discrete)},
          {"states", NamesOf(model.states)},
          {"algebraics", NamesOf(model.algebraics)},
          {"outputs", outputs},
          {"loops", LoopsJson(model, checked.loops)},
          {"index_reduction", IndexJson(model, checked, sources)},
          {"events", EventsJson(model, checked, sources)},
          {"units", UnitsOf(model)}};
}

void SummarizeModel(const CheckOptions& options, const ir::ResolvedModel& model, DiagnosticEngine& diagnostics,
                    CheckResult& result) {
  analysis::CheckResult checked = analysis::Check(model, diagnostics);
  const std::string index = checked.index_report ? " of index " + std::to_string(checked.index_report->index) +
                                                     " (reduced to index 1)"
                                               : "";
  result.summaries.push_back("model " + model.name + ": " + std::string(analysis::ModelClassName(checked.model_class)) +
                             index + ", " + Counted(model.states.size(), "state") + ", " +
                             Counted(model.algebraics.size(), "algebraic") + ", " + LoopSummary(model, checked.loops) +
                             EventSummary(model, checked));
  if (options.explain_loops) result.summaries.push_back(analysis::ExplainLoops(model, checked.loops));
  if (options.explain_index && checked.index_report) result.summaries.push_back(checked.index_report->explanation);
  result.models.push_back(ModelJson(model, checked, diagnostics.sources()));
}

// The name of a signal's end, "pend.theta".
std::string EndName(const ir::Program& program, const ir::Application& app, const ir::SignalEnd& end) {
  const ir::Component& component = app.components.at(end.component);
  const ir::ResolvedModel& model = program.models.at(component.model);
  const std::vector<ir::Variable>* variables = &model.defined;
  switch (end.kind) {
    case ir::VarKind::State: variables = &model.states; break;
    case ir::VarKind::Algebraic: variables = &model.algebraics; break;
    case ir::VarKind::Input:
    case ir::VarKind::Discrete: variables = &model.inputs; break;
    case ir::VarKind::Parameter: variables = &model.parameters; break;
    case ir::VarKind::Output:
    case ir::VarKind::Var: break;
  }
  return component.name + "." + variables->at(end.index).name;
}

std::string IntegratorName(const std::optional<ir::IntegratorChoice>& integrator, std::string_view unnamed) {
  return integrator ? integrator->algorithm : std::string(unnamed);
}

nlohmann::json IntegratorJson(const std::optional<ir::IntegratorChoice>& integrator, std::string_view unnamed) {
  nlohmann::json properties = nlohmann::json::object();
  if (integrator) {
    for (const ir::PropertySetting& setting : integrator->properties) properties[setting.name] = setting.value;
  }
  return {{"algorithm", IntegratorName(integrator, unnamed)}, {"properties", properties}};
}

// The form `run` would solve the component in, after analysing it the same way.
std::optional<analysis::EvaluationForm> ComponentForm(const ir::Program& program, const ir::Component& component,
                                                      DiagnosticEngine& diagnostics) {
  std::optional<analysis::AnalysedModel> analysed =
      link::AnalyseComponent(program.models.at(component.model), component.solver_type, component.solver_type_span,
                       link::PassOn::ErrorsOnly, diagnostics);
  if (!analysed) return std::nullopt;
  return analysed->form;
}

void SummarizeApplication(const ir::Program& program, const ir::Application& app, DiagnosticEngine& diagnostics,
                          CheckResult& result) {
  const std::string ode_algorithm = IntegratorName(app.ode_integrator, runtime::kDefaultOdeAlgorithm);
  const std::string dae_algorithm = IntegratorName(app.dae_integrator, runtime::kDefaultDaeAlgorithm);
  std::string components_text;
  nlohmann::json components = nlohmann::json::array();
  for (const ir::Component& component : app.components) {
    const std::string& model = program.models.at(component.model).name;
    std::optional<analysis::EvaluationForm> form = ComponentForm(program, component, diagnostics);
    const bool dae = form == analysis::EvaluationForm::Dae;
    nlohmann::json overrides = nlohmann::json::object();
    for (const ir::Override& value : component.overrides) overrides[value.target] = value.value;
    nlohmann::json json = {{"name", component.name},
                           {"model", model},
                           {"solver_type", std::string(analysis::SolverTypeName(component.solver_type))},
                           {"overrides", overrides}};
    if (form) {
      json["solved_as"] = dae ? "DAE" : "ODE";
      json["algorithm"] = dae ? dae_algorithm : ode_algorithm;
    }
    components.push_back(std::move(json));
    components_text += (components_text.empty() ? "" : ", ") + component.name + ": " + model;
    if (form) components_text += std::string(" by ") + (dae ? dae_algorithm : ode_algorithm);
  }
  nlohmann::json connections = nlohmann::json::array();
  for (const ir::Connection& connection : app.connections) {
    connections.push_back({{"from", EndName(program, app, connection.from)}, {"to", EndName(program, app, connection.to)}});
  }
  result.summaries.push_back(fmt::format("application {}: {}{}, {}, TimeStep {} s, fs {} Hz, StopTime {} s{}", app.name,
                                         Counted(app.components.size(), "component"),
                                         components_text.empty() ? "" : " (" + components_text + ")",
                                         Counted(app.connections.size(), "connection"), app.time_step, app.fs,
                                         app.stop_time, app.adaptive_time_step ? ", AdaptiveTimeStep" : ""));
  result.applications.push_back({{"name", app.name},
                                 {"time_step", app.time_step},
                                 {"fs", app.fs},
                                 {"stop_time", app.stop_time},
                                 {"adaptive_time_step", app.adaptive_time_step},
                                 {"integrators", {{"ODE", IntegratorJson(app.ode_integrator, runtime::kDefaultOdeAlgorithm)},
                                                  {"DAE", IntegratorJson(app.dae_integrator, runtime::kDefaultDaeAlgorithm)}}},
                                 {"components", components},
                                 {"connections", connections}});
}

void SummarizeSystem(const ir::Program& program, const ir::System& system, CheckResult& result) {
  std::string members_text;
  nlohmann::json members = nlohmann::json::array();
  for (const ir::SystemMember& member : system.members) {
    const std::string& application = program.applications.at(member.application).name;
    members.push_back({{"name", member.name},
                       {"application", application},
                       {"rank", member.rank ? nlohmann::json(*member.rank) : nlohmann::json(nullptr)}});
    members_text += (members_text.empty() ? "" : ", ") + member.name + ": " + application;
    if (member.rank) members_text += fmt::format(" on rank {}", *member.rank);
  }
  const auto end_name = [&](const ir::SystemSignalEnd& end) {
    const ir::SystemMember& member = system.members.at(end.member);
    return member.name + "." + EndName(program, program.applications.at(member.application), end.signal);
  };
  std::string connections_text;
  nlohmann::json connections = nlohmann::json::array();
  for (const ir::SystemConnection& connection : system.connections) {
    const std::string from = end_name(connection.from);
    const std::string to = end_name(connection.to);
    connections.push_back({{"from", from}, {"to", to}});
    connections_text += (connections_text.empty() ? "" : ", ") + from + " -> " + to;
  }
  result.summaries.push_back(fmt::format("system {}: fs {} Hz, StopTime {} s, {}{}, {}{}", system.name, system.fs,
                                         system.stop_time, Counted(system.members.size(), "member"),
                                         members_text.empty() ? "" : " (" + members_text + ")",
                                         Counted(system.connections.size(), "connection"),
                                         connections_text.empty() ? "" : " (" + connections_text + ")"));
  result.systems.push_back({{"name", system.name},
                            {"fs", system.fs},
                            {"stop_time", system.stop_time},
                            {"members", members},
                            {"connections", connections}});
}

// What `check` reports on: the application or model named, or everything
// in the checked file itself (imported ones are resolved, and their errors
// shown, but not reported on). An application brings its components' models.
// False after reporting that --model or --app names nothing in the file.
bool Select(const CheckOptions& options, const ir::Program& program, std::vector<const ir::ResolvedModel*>& models,
            std::vector<const ir::Application*>& applications, std::vector<const ir::System*>& systems,
            DiagnosticEngine& diagnostics) {
  const auto add_model = [&](const ir::ResolvedModel& model) {
    if (std::find(models.begin(), models.end(), &model) == models.end()) models.push_back(&model);
  };
  if (!options.app.empty()) {
    std::vector<std::string> names;
    for (const ir::Application& app : program.applications) {
      names.push_back(app.name);
      if (app.name != options.app) continue;
      applications.push_back(&app);
      for (const ir::Component& component : app.components) add_model(program.models.at(component.model));
      return true;
    }
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchApplication, options.app, options.file,
                     sema::SuggestionSuffix(options.app, names));
    return false;
  }
  if (!options.model.empty()) {
    std::vector<std::string> names;
    for (const ir::ResolvedModel& model : program.models) {
      names.push_back(model.name);
      if (model.name != options.model) continue;
      add_model(model);
      return true;
    }
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchModel, options.model, options.file,
                     sema::SuggestionSuffix(options.model, names));
    return false;
  }
  for (const ir::ResolvedModel& model : program.models) {
    if (model.in_main_file) add_model(model);
  }
  for (const ir::Application& app : program.applications) {
    if (app.in_main_file) applications.push_back(&app);
  }
  for (const ir::System& system : program.systems) {
    if (system.in_main_file) systems.push_back(&system);
  }
  return true;
}

CheckResult Summarize(const CheckOptions& options, const ir::Program& program, DiagnosticEngine& diagnostics) {
  CheckResult result;
  std::vector<const ir::ResolvedModel*> models;
  std::vector<const ir::Application*> applications;
  std::vector<const ir::System*> systems;
  if (!Select(options, program, models, applications, systems, diagnostics)) {
    result.nothing_named = true;
    return result;
  }
  for (const ir::ResolvedModel* model : models) SummarizeModel(options, *model, diagnostics, result);
  for (const ir::Application* app : applications) SummarizeApplication(program, *app, diagnostics, result);
  for (const ir::System* system : systems) SummarizeSystem(program, *system, result);
  if (models.empty() && applications.empty() && systems.empty()) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NothingToCheck, options.file);
  }
  return result;
}

CheckResult LoadAndCheck(const CheckOptions& options, SourceManager& sources, DiagnosticEngine& diagnostics) {
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  return program ? Summarize(options, *program, diagnostics) : CheckResult{};
}


// False when standard output could not be written (the error is printed).
bool Report(const CheckOptions& options, const CheckResult& result, const DiagnosticEngine& diagnostics) {
  RenderDiagnostics(diagnostics);
  std::ostringstream out;
  if (options.json) {
    nlohmann::json report = {
        {"models", result.models}, {"applications", result.applications}, {"systems", result.systems}, {"diagnostics", RenderJson(diagnostics)}};
    out << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  } else {
    for (const std::string& summary : result.summaries) {
      out << summary;
      if (summary.empty() || summary.back() != '\n') out << '\n';
    }
  }
  return WriteStandardOutput(out.str());
}

int RunCheck(const CheckOptions& options) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  if (!CheckReadable(options.file, diagnostics)) {
    if (!Report(options, {}, diagnostics)) return kExitUsage;
    // A file that exists but is too large is bad input; one that cannot be opened is a usage error.
    std::error_code error;
    return std::filesystem::is_regular_file(options.file, error) ? kExitModelErrors : kExitUsage;
  }
  CheckResult result = LoadAndCheck(options, sources, diagnostics);
  if (result.nothing_named) {
    RenderDiagnostics(diagnostics);
    return kExitUsage;
  }
  if (!Report(options, result, diagnostics)) return kExitUsage;
  return diagnostics.has_errors() ? kExitModelErrors : kExitSuccess;
}

void InstallCheck(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand("check", "Parse, resolve and classify a file; print its diagnostics");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  CLI::Option* model = command->add_option("--model", options->model, "report on this model only");
  command->add_option("--app", options->app, "report on this application and the models of its components")->excludes(model);
  command->add_flag("--json", options->json, "print one JSON object with the models and diagnostics");
  command->add_flag("--explain-loops", options->explain_loops,
                    "explain each algebraic loop: its members, a cycle, and which equation reads which member");
  command->add_flag("--explain-index", options->explain_index,
                    "explain each DAE of index above 1: the equations Pantelides' algorithm differentiates, the "
                    "matching, and the dummy derivatives and states chosen");
  command->callback([options, &exit_code] { exit_code = RunCheck(*options); });
}

const CommandRegistrar registrar(10, InstallCheck);

}  // namespace
}  // namespace cdpm::driver
