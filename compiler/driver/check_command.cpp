// `cdpm check FILE`: load and check a file, print its diagnostics and a report.

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "compiler/analysis/analyse.h"
#include "compiler/analysis/explain_loops.h"
#include "compiler/analysis/node_names.h"
#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/sema/load_program.h"

namespace cdpm::driver {
namespace {

struct CheckOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;  // --model: accepted for symmetry with `run`; check checks everything
  std::string app;
  bool json = false;
  bool explain_loops = false;  // print each loop's members and incidence after its model's line
};

// Larger files are refused before they are read: source offsets are 32-bit,
// and no model needs this much text.
constexpr std::uintmax_t kMaxSourceBytes = 64u * 1024 * 1024;

// What the check found, beyond the diagnostics: one summary line and one JSON object per model.
struct CheckResult {
  std::vector<std::string> summaries;
  nlohmann::json models = nlohmann::json::array();
};

// Whether the main file can be read, or the reason it cannot. LoadProgram
// reads it (and its imports); this tells a usage error from a model error.
bool CheckReadable(const std::string& path, std::string& reason) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    reason = "it is a directory";
    return false;
  }
  std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxSourceBytes) {
    reason = "the file is larger than the 64 MiB limit for source files";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    reason = std::strerror(errno);
    return false;
  }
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

// Models of the checked file itself are classified and reported; imported ones
// are resolved (and their errors shown) but not analysed here.
CheckResult Summarize(const CheckOptions& options, const ir::Program& program, DiagnosticEngine& diagnostics) {
  CheckResult result;
  for (const ir::ResolvedModel& model : program.models) {
    if (!model.in_main_file) continue;
    analysis::CheckResult checked = analysis::Check(model, diagnostics);
    std::string class_name(analysis::ModelClassName(checked.model_class));
    result.summaries.push_back("model " + model.name + ": " + class_name + ", " +
                               Counted(model.states.size(), "state") + ", " +
                               Counted(model.algebraics.size(), "algebraic") + ", " + LoopSummary(model, checked.loops));
    if (options.explain_loops) result.summaries.push_back(analysis::ExplainLoops(model, checked.loops));
    result.models.push_back({{"name", model.name},
                             {"class", class_name},
                             {"states", NamesOf(model.states)},
                             {"algebraics", NamesOf(model.algebraics)},
                             {"loops", LoopsJson(model, checked.loops)},
                             {"units", UnitsOf(model)}});
  }
  return result;
}

CheckResult LoadAndCheck(const CheckOptions& options, SourceManager& sources, DiagnosticEngine& diagnostics) {
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  return program ? Summarize(options, *program, diagnostics) : CheckResult{};
}

bool StderrWantsColor() { return isatty(STDERR_FILENO) == 1 && std::getenv("NO_COLOR") == nullptr; }

void Report(const CheckOptions& options, const CheckResult& result, const DiagnosticEngine& diagnostics) {
  RenderConsole(diagnostics, std::cerr, ConsoleStyle{StderrWantsColor()});
  if (options.json) {
    nlohmann::json report = {{"models", result.models}, {"diagnostics", RenderJson(diagnostics)}};
    std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    return;
  }
  for (const std::string& summary : result.summaries) {
    std::cout << summary;
    if (summary.empty() || summary.back() != '\n') std::cout << '\n';
  }
}

int RunCheck(const CheckOptions& options) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::string reason;
  if (!CheckReadable(options.file, reason)) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::CannotReadFile, options.file, reason);
    Report(options, {}, diagnostics);
    // A file that exists but is too large is bad input; one that cannot be opened is a usage error.
    std::error_code error;
    return std::filesystem::is_regular_file(options.file, error) ? kExitModelErrors : kExitUsage;
  }
  CheckResult result = LoadAndCheck(options, sources, diagnostics);
  Report(options, result, diagnostics);
  return diagnostics.has_errors() ? kExitModelErrors : kExitSuccess;
}

void InstallCheck(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand("check", "Parse, resolve and classify a file; print its diagnostics");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  CLI::Option* model = command->add_option("--model", options->model, "the model to report on");
  command->add_option("--app", options->app, "the application to report on")->excludes(model);
  command->add_flag("--json", options->json, "print one JSON object with the models and diagnostics");
  command->add_flag("--explain-loops", options->explain_loops,
                    "explain each algebraic loop: its members, a cycle, and which equation reads which member");
  command->callback([options, &exit_code] { exit_code = RunCheck(*options); });
}

const CommandRegistrar registrar(10, InstallCheck);

}  // namespace
}  // namespace cdpm::driver
