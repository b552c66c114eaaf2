// `cdpm run FILE`: compile a model or an application and simulate it with the
// SimulatorManager, writing results as CSV (docs/output.md).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "compiler/analysis/analyse.h"
#include "compiler/jit/compile_model.h"
#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/driver/component_analysis.h"
#include "compiler/driver/console.h"
#include "compiler/driver/solver_type_option.h"
#include "compiler/sema/load_program.h"
#include "compiler/sema/suggest.h"
#include "runtime/integrators/linear_algebra_memory.h"
#include "runtime/integrators/property_settings.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/output/csv_writer.h"
#include "runtime/output/plot_writer.h"
#include "runtime/output/progress_bar.h"

namespace cdpm::driver {
namespace {

using runtime::AlgorithmInfo;
using runtime::AlgorithmKind;
using runtime::AlgorithmRegistry;

// A run interrupted by signal N exits with 128 + N, as shells report it.
constexpr int kExitSignalBase = 128;

struct RunOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;
  std::string app;
  std::string solver;
  std::string solver_type;
  std::vector<std::string> settings;  // --set Property=Value
  std::optional<double> rtol, atol;
  std::vector<std::string> params;    // --param NAME=VALUE
  std::optional<double> stop, step, fs, output_step;
  bool adaptive = false;
  std::string output;
  bool stats = false;
  bool realtime = false;
  std::string plot;
  std::string plot_vars;
};

// A usage error (exit 2), with the message to print.
struct UsageError {
  std::string message;
};

// The signal that interrupted the run, 0 until one does; then the read end of
// g_interrupt_pipe becomes readable, to wake a real-time sleep at once.
volatile std::sig_atomic_t g_interrupted = 0;
int g_interrupt_pipe[2] = {-1, -1};

extern "C" void OnInterrupt(int signal) {
  g_interrupted = signal;
  if (g_interrupt_pipe[1] >= 0) {
    const int saved_errno = errno;
    [[maybe_unused]] const ssize_t written = write(g_interrupt_pipe[1], "!", 1);
    errno = saved_errno;
  }
}

bool StderrWantsColor() { return isatty(STDERR_FILENO) == 1 && std::getenv("NO_COLOR") == nullptr; }

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + Quoted(name);
  return list;
}

// A decimal number as the language writes one, with an optional sign: "+1",
// "-2.5e3". A value below the smallest double reads as 0 or a subnormal, as a
// literal does; one beyond the largest is refused.
std::optional<double> ParseNumber(const std::string& text, std::string& problem) {
  const bool signed_plus = !text.empty() && text.front() == '+';
  const std::string_view digits = std::string_view(text).substr(signed_plus ? 1 : 0);
  double value = 0;
  const char* end = digits.data() + digits.size();
  const std::from_chars_result parsed = std::from_chars(digits.data(), end, value, std::chars_format::general);
  const bool malformed = digits.empty() || digits.front() == '+' || parsed.ptr != end ||
                         (parsed.ec != std::errc() && parsed.ec != std::errc::result_out_of_range);
  if (malformed) {
    problem = "is not a number";
    return std::nullopt;
  }
  if (parsed.ec == std::errc::result_out_of_range) {
    value = std::strtod(std::string(digits).c_str(), nullptr);
    if (std::isinf(value)) {
      problem = "is too large for a double";
      return std::nullopt;
    }
  }
  if (!std::isfinite(value)) {
    problem = "is not a finite number";
    return std::nullopt;
  }
  return value;
}

// "NAME=VALUE" split and the value parsed; what went wrong otherwise.
// `true` and `false` stand for 1 and 0, as in an application's settings.
std::optional<UsageError> SplitAssignment(const std::string& option, const std::string& text, std::string& name,
                                          double& value) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    return UsageError{option + " expects NAME=VALUE, not " + Quoted(text)};
  }
  name = text.substr(0, equals);
  const std::string written = text.substr(equals + 1);
  const std::string value_text = written == "true" ? "1" : written == "false" ? "0" : written;
  std::string problem;
  const std::optional<double> number = ParseNumber(value_text, problem);
  if (!number) {
    if (option == "--set" && runtime::FindProperty(name) == runtime::PropertyId::StabilityLimitDetection) {
      return UsageError{"--set " + Quoted(text) + ": " + name + " must be true or false, not " + Quoted(written)};
    }
    return UsageError{option + " " + Quoted(text) + ": " + Quoted(written) + " " + problem};
  }
  value = *number;
  return std::nullopt;
}

// ---- Choosing what to run -------------------------------------------------

// One component of the run, before compilation.
struct PlannedComponent {
  std::string name;  // empty for a single model run
  std::uint32_t model = 0;
  ir::SolverType solver_type = ir::SolverType::Auto;
  SourceSpan solver_type_span;  // where the application chose solver_type; invalid otherwise
  std::vector<ir::Override> overrides;
};

struct RunTarget {
  const ir::Application* application = nullptr;  // null: a model in the default application
  ir::Application default_application;
  std::vector<PlannedComponent> components;
};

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

std::optional<std::uint32_t> FindModel(const ir::Program& program, const std::string& name) {
  for (std::uint32_t i = 0; i < program.models.size(); ++i) {
    if (program.models[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<UsageError> ChooseTarget(const ir::Program& program, const RunOptions& options, RunTarget& target) {
  const std::vector<std::string> applications = MainFileNames(program, true);
  const std::vector<std::string> models = MainFileNames(program, false);
  std::string app_name = options.app;
  std::string model_name = options.model;
  if (app_name.empty() && model_name.empty()) {
    if (applications.size() == 1) {
      app_name = applications.front();
    } else if (applications.empty() && models.size() == 1) {
      model_name = models.front();
    } else if (applications.empty() && models.empty()) {
      return UsageError{Quoted(options.file) + " has no model or application to run"};
    } else {
      std::string choices;
      if (!applications.empty()) choices += "applications " + JoinQuoted(applications);
      if (!models.empty()) choices += std::string(choices.empty() ? "" : "; ") + "models " + JoinQuoted(models);
      return UsageError{Quoted(options.file) + " holds several things to run; choose one with --app NAME or --model NAME (" +
                        choices + ")"};
    }
  }
  if (!app_name.empty()) {
    for (const ir::Application& app : program.applications) {
      if (app.name != app_name) continue;
      target.application = &app;
      for (const ir::Component& component : app.components) {
        target.components.push_back(
            {component.name, component.model, component.solver_type, component.solver_type_span, component.overrides});
      }
      return std::nullopt;
    }
    std::vector<std::string> all;
    for (const ir::Application& app : program.applications) all.push_back(app.name);
    return UsageError{"no application " + Quoted(app_name) + " in " + Quoted(options.file) +
                      sema::SuggestionSuffix(app_name, all) +
                      (all.empty() ? "" : " (applications: " + JoinQuoted(all) + ")")};
  }
  const std::optional<std::uint32_t> model = FindModel(program, model_name);
  if (!model) {
    std::vector<std::string> all;
    for (const ir::ResolvedModel& m : program.models) all.push_back(m.name);
    return UsageError{"no model " + Quoted(model_name) + " in " + Quoted(options.file) +
                      sema::SuggestionSuffix(model_name, all) + (all.empty() ? "" : " (models: " + JoinQuoted(all) + ")")};
  }
  target.components.push_back({"", *model, ir::SolverType::Auto, {}, {}});
  return std::nullopt;
}

std::optional<UsageError> ApplySolverType(const RunOptions& options, RunTarget& target) {
  if (options.solver_type.empty()) return std::nullopt;
  std::optional<ir::SolverType> type = ParseSolverType(options.solver_type);
  if (!type) return UsageError{SolverTypeUsageError(options.solver_type)};
  for (PlannedComponent& component : target.components) {
    component.solver_type = *type;
    component.solver_type_span = {};
  }
  return std::nullopt;
}

// ---- Algorithms and their properties ----------------------------------------

struct AlgorithmChoice {
  const AlgorithmInfo* info = nullptr;
  runtime::Properties properties;
  bool used = false;
};

struct Algorithms {
  AlgorithmChoice ode, dae;
  AlgorithmChoice& For(bool dae_model) { return dae_model ? dae : ode; }
};

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const AlgorithmInfo* info : AlgorithmRegistry::Instance().All()) names.push_back(info->name);
  return names;
}

std::optional<UsageError> FindAlgorithm(const std::string& name, const AlgorithmInfo*& info) {
  info = AlgorithmRegistry::Instance().Find(name);
  if (info != nullptr) return std::nullopt;
  const std::vector<std::string> names = AlgorithmNames();
  return UsageError{"unknown integration algorithm " + Quoted(name) + sema::SuggestionSuffix(name, names) +
                    " (algorithms: " + JoinQuoted(names) + ")"};
}

// The application's integrators (RungeKutta4 and IDA when unnamed), or
// --solver for its kind; then the properties of the application's integrator
// block of that kind that the chosen algorithm has.
std::optional<UsageError> ChooseAlgorithms(const RunOptions& options, const ir::Application& app, Algorithms& algorithms) {
  const AlgorithmInfo* solver = nullptr;
  if (!options.solver.empty()) {
    if (std::optional<UsageError> error = FindAlgorithm(options.solver, solver)) return error;
  }
  const auto choose = [&](AlgorithmChoice& choice, const std::optional<ir::IntegratorChoice>& integrator,
                          AlgorithmKind kind, const char* unnamed) -> std::optional<UsageError> {
    const std::string name = integrator ? integrator->algorithm : unnamed;
    choice.info = solver != nullptr && solver->kind == kind ? solver : AlgorithmRegistry::Instance().Find(name);
    if (choice.info == nullptr) return UsageError{"this build has no integration algorithm " + Quoted(name)};
    if (!integrator) return std::nullopt;
    for (const ir::PropertySetting& setting : integrator->properties) {
      const std::optional<runtime::PropertyId> id = runtime::FindProperty(setting.name);
      if (id && !choice.info->Accepts(*id)) continue;
      if (std::optional<std::string> error = runtime::ApplyProperty(*choice.info, setting.name, setting.value, choice.properties)) {
        return UsageError{*error};
      }
    }
    return std::nullopt;
  };
  if (std::optional<UsageError> error = choose(algorithms.ode, app.ode_integrator, AlgorithmKind::Ode, kDefaultOdeAlgorithm)) return error;
  return choose(algorithms.dae, app.dae_integrator, AlgorithmKind::Dae, kDefaultDaeAlgorithm);
}

// ---- Compiling -----------------------------------------------------------

struct CompiledComponent {
  std::shared_ptr<const runtime::CompiledModel> model;
  const ir::ResolvedModel* resolved = nullptr;
  bool ode_form_possible = false;  // an ODE, or an ODE with a loop that SolverType ODE solves inline
};

// The number of unknowns of the analysed model, as the compiled one will have.
std::size_t UnknownCount(const analysis::AnalysedModel& analysed) {
  return analysed.form == analysis::EvaluationForm::Dae ? analysed.unknowns.size() : analysed.model.states.size();
}

// Compiles each (model, SolverType) pair once, with Jacobians only when the
// algorithm of its form uses them; false after reporting errors, or with
// `too_large` when the algorithm's dense matrices would not fit in memory,
// which is known before compiling for an algorithm without a sparse solver.
bool CompileComponents(const ir::Program& program, const RunTarget& target, Algorithms& algorithms,
                       DiagnosticEngine& diagnostics, std::vector<CompiledComponent>& compiled,
                       std::optional<UsageError>& too_large) {
  std::map<std::pair<std::uint32_t, ir::SolverType>, CompiledComponent> cache;
  const std::uint64_t available = runtime::AvailableMemoryBytes();
  bool ok = true;
  for (const PlannedComponent& component : target.components) {
    const ir::ResolvedModel& resolved = program.models.at(component.model);
    auto key = std::make_pair(component.model, component.solver_type);
    auto found = cache.find(key);
    if (found == cache.end()) {
      std::optional<analysis::AnalysedModel> analysed = AnalyseComponent(
          resolved, component.solver_type, component.solver_type_span, PassOn::Everything, diagnostics);
      if (!analysed) {
        ok = false;
        compiled.push_back({nullptr, &resolved});
        continue;
      }
      const AlgorithmInfo& algorithm = *algorithms.For(analysed->form == analysis::EvaluationForm::Dae).info;
      if (!algorithm.sparse_linear_solver) {
        const std::string who = component.name.empty() ? "model " + Quoted(resolved.name) : "component " + Quoted(component.name);
        if (std::optional<std::string> error =
                runtime::CheckDenseMatrixMemory(algorithm, who, UnknownCount(*analysed), false, available)) {
          too_large = UsageError{*error};
          return false;
        }
      }
      jit::CompileOptions compile_options;
      compile_options.jacobians = algorithm.uses_jacobian;
      llvm::Expected<runtime::CompiledModel> code = jit::CompileModel(*analysed, compile_options);
      if (!code) {
        diagnostics.Emit(resolved.span, DiagnosticId::CannotCompileModel, resolved.name, llvm::toString(code.takeError()));
        ok = false;
        compiled.push_back({nullptr, &resolved});
        continue;
      }
      CompiledComponent entry{std::make_shared<const runtime::CompiledModel>(std::move(*code)), &resolved,
                              analysed->model_class != analysis::ModelClass::Dae};
      found = cache.emplace(key, std::move(entry)).first;
    }
    compiled.push_back(found->second);
  }
  return ok;
}

// --set, --rtol and --atol: every used algorithm that has the property gets it.
std::optional<UsageError> ApplyPropertyOptions(const RunOptions& options, Algorithms& algorithms) {
  std::vector<std::pair<std::string, double>> settings;
  for (const std::string& text : options.settings) {
    std::string name;
    double value = 0;
    if (std::optional<UsageError> error = SplitAssignment("--set", text, name, value)) return error;
    settings.emplace_back(name, value);
  }
  if (options.rtol) settings.emplace_back("RelativeTolerance", *options.rtol);
  if (options.atol) settings.emplace_back("AbsoluteTolerance", *options.atol);
  for (const auto& [name, value] : settings) {
    const std::optional<runtime::PropertyId> id = runtime::FindProperty(name);
    if (!id) {
      std::vector<std::string> known;
      for (int i = 0; i <= static_cast<int>(runtime::PropertyId::StabilityLimitDetection); ++i) {
        known.emplace_back(runtime::PropertyName(static_cast<runtime::PropertyId>(i)));
      }
      return UsageError{"unknown integrator property " + Quoted(name) + sema::SuggestionSuffix(name, known) +
                        " (properties: " + JoinQuoted(known) + ")"};
    }
    bool applied = false;
    std::string missing;
    for (AlgorithmChoice* choice : {&algorithms.ode, &algorithms.dae}) {
      if (!choice->used) continue;
      if (!choice->info->Accepts(*id)) {
        missing = runtime::MissingPropertyMessage(*choice->info, name);
        continue;
      }
      if (std::optional<std::string> error = runtime::ApplyProperty(*choice->info, name, value, choice->properties)) {
        return UsageError{*error};
      }
      applied = true;
    }
    if (!applied) return UsageError{missing};
  }
  return std::nullopt;
}

// ---- Values set before the run -------------------------------------------------

// Where NAME lives in a compiled model: a parameter, a state or algebraic's
// start value, or an input's default. An array's name without an index
// stands for every element, as in a component's override.
std::vector<runtime::ValueOverride> FindSettable(const runtime::CompiledModel& model, const std::string& name) {
  using Slot = runtime::ValueOverride::Slot;
  const std::string element_prefix = name + "[";
  std::vector<runtime::ValueOverride> slots;
  for (const auto& [names, slot] : {std::pair{&model.parameter_names, Slot::Parameter},
                                    std::pair{&model.unknown_names, Slot::Unknown},
                                    std::pair{&model.input_names, Slot::Input}}) {
    for (std::size_t index = 0; index < names->size(); ++index) {
      const std::string& candidate = (*names)[index];
      if (candidate == name) return {runtime::ValueOverride{slot, index, 0}};
      if (candidate.compare(0, element_prefix.size(), element_prefix) == 0) slots.push_back({slot, index, 0});
    }
  }
  return slots;
}

std::vector<std::string> SettableNames(const runtime::CompiledModel& model, const std::string& prefix) {
  std::vector<std::string> names;
  for (const std::vector<std::string>* list : {&model.parameter_names, &model.unknown_names, &model.input_names}) {
    for (const std::string& name : *list) names.push_back(prefix + name);
  }
  return names;
}

std::optional<UsageError> ApplyParamOptions(const RunOptions& options, const RunTarget& target,
                                            std::vector<runtime::ComponentSetup>& setups) {
  std::vector<std::string> all_names;
  for (const runtime::ComponentSetup& setup : setups) {
    for (std::string& name : SettableNames(*setup.model, setup.name.empty() ? "" : setup.name + ".")) {
      all_names.push_back(std::move(name));
    }
  }
  for (const std::string& text : options.params) {
    std::string name;
    double value = 0;
    if (std::optional<UsageError> error = SplitAssignment("--param", text, name, value)) return error;
    runtime::ComponentSetup* owner = nullptr;
    std::string member = name;
    if (target.application != nullptr) {
      const std::size_t dot = name.find('.');
      const std::string component = dot == std::string::npos ? "" : name.substr(0, dot);
      for (runtime::ComponentSetup& setup : setups) {
        if (setup.name == component) owner = &setup;
      }
      member = dot == std::string::npos ? name : name.substr(dot + 1);
    } else {
      owner = &setups.front();
    }
    std::vector<runtime::ValueOverride> slots;
    if (owner != nullptr) slots = FindSettable(*owner->model, member);
    if (slots.empty()) {
      const std::string hint = target.application != nullptr && name.find('.') == std::string::npos
                                   ? "; inside an application write COMPONENT.NAME"
                                   : sema::SuggestionSuffix(name, all_names);
      return UsageError{"--param: no parameter, start value or input named " + Quoted(name) + hint};
    }
    for (runtime::ValueOverride& slot : slots) {
      slot.value = value;
      owner->overrides.push_back(slot);
    }
  }
  return std::nullopt;
}

// ---- Building the SimulatorManager's setup ----------------------------------

runtime::ManagerSettings Timing(const RunOptions& options, const ir::Application& app) {
  runtime::ManagerSettings settings;
  settings.timing.time_step = options.step.value_or(app.time_step);
  settings.timing.fs = options.fs.value_or(app.fs);
  settings.timing.stop_time = options.stop.value_or(app.stop_time);
  settings.timing.output_step = options.output_step.value_or(0);
  settings.adaptive_time_step = options.adaptive || app.adaptive_time_step;
  settings.realtime = options.realtime;
  settings.interrupt_flag = &g_interrupted;
  settings.interrupt_fd = g_interrupt_pipe[0];
  return settings;
}

std::optional<std::string> SignalSlot(const CompiledComponent& component, const ir::SignalEnd& end,
                                      runtime::ResultColumn::Source& source, std::uint32_t& index) {
  const ir::ResolvedModel& model = *component.resolved;
  const runtime::CompiledModel& code = *component.model;
  std::string name;
  const std::vector<std::string>* names = &code.unknown_names;
  source = runtime::ResultColumn::Source::Unknown;
  switch (end.kind) {
    case ir::VarKind::State: name = model.states.at(end.index).name; break;
    case ir::VarKind::Algebraic: name = model.algebraics.at(end.index).name; break;
    case ir::VarKind::Output:
      name = model.defined.at(end.index).name;
      names = &code.output_names;
      source = runtime::ResultColumn::Source::Output;
      break;
    case ir::VarKind::Input:
      name = model.inputs.at(end.index).name;
      names = &code.input_names;
      break;
    default: return "a connection end is not an output, state, algebraic or input";
  }
  auto found = std::find(names->begin(), names->end(), name);
  if (found == names->end()) return "the compiled model '" + code.name + "' has no '" + name + "'";
  index = static_cast<std::uint32_t>(found - names->begin());
  return std::nullopt;
}

std::optional<std::string> Routes(const ir::Application& app, const std::vector<CompiledComponent>& compiled,
                                  std::vector<runtime::Route>& routes) {
  for (const ir::Connection& connection : app.connections) {
    runtime::Route route;
    route.from_component = connection.from.component;
    route.to_component = connection.to.component;
    runtime::ResultColumn::Source ignored{};
    if (std::optional<std::string> error =
            SignalSlot(compiled.at(connection.from.component), connection.from, route.source, route.from_index)) {
      return error;
    }
    if (std::optional<std::string> error = SignalSlot(compiled.at(connection.to.component), connection.to, ignored, route.input)) {
      return error;
    }
    routes.push_back(route);
  }
  return std::nullopt;
}

std::optional<UsageError> ComponentSetups(const RunTarget& target, const std::vector<CompiledComponent>& compiled,
                                          Algorithms& algorithms, std::vector<runtime::ComponentSetup>& setups) {
  for (std::size_t i = 0; i < compiled.size(); ++i) {
    const runtime::CompiledModel& model = *compiled[i].model;
    AlgorithmChoice& choice = algorithms.For(model.dae);
    choice.used = true;
    runtime::ComponentSetup setup;
    setup.name = target.components[i].name;
    setup.model = compiled[i].model;
    setup.algorithm = choice.info->name;
    for (const ir::Override& value : target.components[i].overrides) {
      std::vector<runtime::ValueOverride> slots = FindSettable(model, value.target);
      if (slots.size() != 1) {
        return UsageError{"component " + Quoted(setup.name) + " sets " + Quoted(value.target) + ", which its model cannot take"};
      }
      slots.front().value = value.value;
      setup.overrides.push_back(slots.front());
    }
    setups.push_back(std::move(setup));
  }
  return std::nullopt;
}

// --solver names an algorithm of a kind no component is solved as. The
// remedy offered is one the run then accepts: SolverType DAE turns every
// model into residual form, SolverType ODE only models without algebraics
// or residual equations (an ODE whose loop made it a DAE under Auto).
std::optional<UsageError> CheckSolverIsUsed(const RunOptions& options, const Algorithms& algorithms,
                                            const std::vector<CompiledComponent>& compiled) {
  if (options.solver.empty()) return std::nullopt;
  const AlgorithmInfo* solver = AlgorithmRegistry::Instance().Find(options.solver);
  const bool dae = solver->kind == AlgorithmKind::Dae;
  if ((dae ? algorithms.dae : algorithms.ode).used) return std::nullopt;
  const std::string problem = Quoted(solver->name) + " is " + (dae ? "a DAE" : "an ODE") +
                              " algorithm, but no component of this run is solved as " + (dae ? "a DAE" : "an ODE");
  const std::string verb = options.solver_type.empty() ? "add" : "use";
  if (dae) return UsageError{problem + "; " + verb + " --solver-type DAE"};
  for (const CompiledComponent& component : compiled) {
    if (component.ode_form_possible) continue;
    return UsageError{problem + ": model " + Quoted(component.resolved->name) +
                      " has algebraics or residual equations, which only a DAE algorithm solves; use --solver IDA"};
  }
  return UsageError{problem + "; " + verb + " --solver-type ODE"};
}

// Notes on what the run will do that the user may not expect.
void PrintStartNotes(const RunOptions& options, const ir::Application& app, const runtime::SimulatorManager& manager) {
  std::string turn_off = options.adaptive ? "leave out --adaptive" : "";
  if (app.adaptive_time_step) {
    turn_off += (turn_off.empty() ? "" : " and ") + std::string("set AdaptiveTimeStep = false in application ") +
                Quoted(app.name);
  }
  for (const std::string& note : manager.StartNotes(turn_off)) PrintNote(note);
}

// The layout columns `--plot-vars` names; all when empty.
std::optional<UsageError> PlotColumns(const std::string& list, const runtime::ResultLayout& layout,
                                      std::vector<std::size_t>& columns) {
  std::size_t start = 0;
  while (start < list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string name = list.substr(start, comma - start);
    start = comma + 1;
    if (name.empty()) continue;
    auto found = std::find(layout.names.begin(), layout.names.end(), name);
    if (found == layout.names.end()) {
      return UsageError{"--plot-vars: no result column " + Quoted(name) + sema::SuggestionSuffix(name, layout.names)};
    }
    columns.push_back(static_cast<std::size_t>(found - layout.names.begin()));
  }
  return std::nullopt;
}

// ---- Running -----------------------------------------------------------------

// SIGINT, SIGTERM, SIGHUP and SIGQUIT end the run the same way: the handler
// only records the signal; the run finishes its row, marks the results and
// renames them into place, and cdpm exits with 128 + the signal.
constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

class SignalHandlers {
 public:
  SignalHandlers() {
    g_interrupted = 0;
    if (pipe2(g_interrupt_pipe, O_CLOEXEC | O_NONBLOCK) != 0) g_interrupt_pipe[0] = g_interrupt_pipe[1] = -1;
    struct sigaction action{};
    action.sa_handler = OnInterrupt;  // no SA_RESTART: a blocking call returns EINTR
    sigemptyset(&action.sa_mask);
    for (int signal : kInterruptSignals) sigaddset(&action.sa_mask, signal);
    for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i) {
      sigaction(kInterruptSignals[i], &action, &previous_[i]);
    }
  }
  ~SignalHandlers() {
    for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i) sigaction(kInterruptSignals[i], &previous_[i], nullptr);
    for (int& fd : g_interrupt_pipe) {
      if (fd >= 0) close(fd);
      fd = -1;
    }
  }
  SignalHandlers(const SignalHandlers&) = delete;
  SignalHandlers& operator=(const SignalHandlers&) = delete;

 private:
  struct sigaction previous_[std::size(kInterruptSignals)]{};
};

int ReportOutcome(const runtime::RunOutcome& outcome, const runtime::SimulatorManager& manager, const RunOptions& options) {
  const runtime::RunStatistics& statistics = manager.statistics();
  if (options.stats) std::cerr << runtime::FormatStatistics(statistics);
  if (statistics.realtime && statistics.not_realtime_cycles > 0) {
    PrintWarning(fmt::format("NotRealTime: {} of {} cycles overran their period of {:g} s", statistics.not_realtime_cycles,
                             statistics.cycles, manager.grid().cycle_period()));
  }
  switch (outcome.end) {
    case runtime::RunEnd::Completed: return kExitSuccess;
    case runtime::RunEnd::SolverFailed:
      PrintError(runtime::FailureMessage(outcome.failure));
      if (!outcome.failure.remedy.empty()) PrintNote(outcome.failure.remedy);
      return kExitSolverFailed;
    case runtime::RunEnd::Interrupted:
    {
      const int signal = outcome.signal > 0 ? outcome.signal : SIGINT;
      PrintError(fmt::format("interrupted by SIG{} at t = {:.10g}; the rows computed so far are kept",
                             sigabbrev_np(signal), outcome.time_reached));
      return kExitSignalBase + signal;
    }
    case runtime::RunEnd::OutputFailed:
      PrintError(outcome.output_error);
      return kExitUsage;
  }
  return kExitUsage;
}

// The signal handlers are installed before it is called (RunCommand).
int Simulate(const RunOptions& options, runtime::SimulatorManager& manager) {
  std::vector<std::size_t> plot_columns;
  if (std::optional<UsageError> error = PlotColumns(options.plot_vars, manager.layout(), plot_columns)) {
    PrintError(error->message);
    return kExitUsage;
  }
  runtime::OutputSink sink;
  if (!options.output.empty()) {
    if (std::optional<std::string> error = sink.Open(options.output)) {
      PrintError(*error);
      return kExitUsage;
    }
  }
  runtime::CsvWriter csv(sink);
  manager.AddObserver(csv);
  std::optional<runtime::ProgressBar> progress;
  if (runtime::ProgressBar::Wanted()) manager.AddObserver(progress.emplace());
  std::optional<runtime::PlotWriter> plot;
  if (!options.plot.empty()) manager.AddObserver(plot.emplace(options.plot, plot_columns));

  const runtime::RunOutcome outcome = manager.Run();
  const int code = ReportOutcome(outcome, manager, options);
  if (plot && !plot->error().empty()) {
    PrintError(plot->error());
    return code == kExitSuccess ? kExitUsage : code;
  }
  return code;
}

bool HasControlCharacter(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const unsigned char byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  });
}

// What a path names, to tell whether two paths name one file: the device and
// inode of an existing file (a symbolic or hard link, `./m.cdpm` and `m.cdpm`
// are one file), else its canonical path.
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string canonical;

  explicit FileIdentity(const std::string& path) {
    struct stat info{};
    if (stat(path.c_str(), &info) == 0) {
      exists = true;
      device = info.st_dev;
      inode = info.st_ino;
      return;
    }
    std::error_code error;
    canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error).string();
    if (error) canonical = path;
  }
  bool operator==(const FileIdentity& other) const {
    return exists == other.exists && (exists ? device == other.device && inode == other.inode : canonical == other.canonical);
  }
};

// -o and --plot must not name a file the run reads (the model file, one of its
// imports) or each other; checked after loading, before anything is written.
std::optional<UsageError> CheckOutputsAreNotInputs(const RunOptions& options, const SourceManager& sources) {
  std::vector<std::pair<std::string, std::string>> outputs;  // (option, path)
  if (!options.output.empty()) outputs.emplace_back("-o", options.output);
  if (!options.plot.empty()) outputs.emplace_back("--plot", options.plot);
  for (const auto& [option, path] : outputs) {
    const FileIdentity output(path);
    for (std::size_t i = 0; i < sources.file_count(); ++i) {
      const std::string& input = sources.file(static_cast<FileId>(i)).path;
      if (FileIdentity(input) == output) {
        return UsageError{option + " " + Quoted(path) + " names " + (i == 0 ? "the model file " : "the imported file ") +
                          Quoted(input) + ", which the run reads; choose another file"};
      }
    }
  }
  if (outputs.size() == 2 && FileIdentity(options.output) == FileIdentity(options.plot)) {
    return UsageError{"-o " + Quoted(options.output) + " and --plot " + Quoted(options.plot) + " name the same file"};
  }
  return std::nullopt;
}

// Checks what can be checked before compiling anything: the file, the output path, the option values.
std::optional<UsageError> CheckOptionsEarly(const RunOptions& options) {
  std::error_code error;
  if (!std::filesystem::exists(options.file, error)) return UsageError{"cannot read " + Quoted(options.file) + ": no such file"};
  if (std::filesystem::is_directory(options.file, error)) return UsageError{"cannot read " + Quoted(options.file) + ": it is a directory"};
  if (access(options.file.c_str(), R_OK) != 0) return UsageError{"cannot read " + Quoted(options.file) + ": " + std::strerror(errno)};
  if (!options.output.empty()) {
    if (std::optional<std::string> unwritable = runtime::OutputSink::CheckWritable(options.output)) return UsageError{*unwritable};
  }
  if (!options.plot.empty()) {
    if (HasControlCharacter(options.plot)) {
      return UsageError{"the plot file name must not contain control characters (a newline, a tab, ...)"};
    }
    const std::string bad_name = runtime::PlotWriter::CheckFileName(options.plot);
    if (!bad_name.empty()) return UsageError{bad_name};
    if (std::optional<std::string> unwritable = runtime::OutputSink::CheckWritable(options.plot, "the plot")) {
      return UsageError{*unwritable};
    }
  } else if (!options.plot_vars.empty()) {
    return UsageError{"--plot-vars needs --plot FILE"};
  }
  if (!options.solver.empty()) {
    const AlgorithmInfo* solver = nullptr;
    if (std::optional<UsageError> unknown = FindAlgorithm(options.solver, solver)) return unknown;
  }
  return std::nullopt;
}

// 0 is the manager's word for "every process cycle"; on the command line
// it would be a row every zero seconds.
std::optional<UsageError> CheckOutputStep(const RunOptions& options) {
  if (!options.output_step || *options.output_step > 0) return std::nullopt;
  return UsageError{fmt::format("--output-step must be a positive number of seconds, not {}; leave it out for a row every "
                                "process cycle (1/fs)",
                                *options.output_step)};
}

int RunCommand(const RunOptions& options) {
  std::optional<UsageError> early = CheckOptionsEarly(options);
  if (!early) early = CheckOutputStep(options);
  if (early) {
    PrintError(early->message);
    return kExitUsage;
  }
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  auto report_diagnostics = [&] { RenderConsole(diagnostics, std::cerr, ConsoleStyle{StderrWantsColor()}); };
  if (!program) {
    report_diagnostics();
    return kExitModelErrors;
  }
  if (std::optional<UsageError> error = CheckOutputsAreNotInputs(options, sources)) {
    report_diagnostics();
    PrintError(error->message);
    return kExitUsage;
  }
  RunTarget target;
  std::optional<UsageError> usage = ChooseTarget(*program, options, target);
  if (!usage) usage = ApplySolverType(options, target);
  if (usage) {
    report_diagnostics();
    PrintError(usage->message);
    return kExitUsage;
  }
  const ir::Application& app = target.application != nullptr ? *target.application : target.default_application;
  Algorithms algorithms;
  if (std::optional<UsageError> error = ChooseAlgorithms(options, app, algorithms)) {
    report_diagnostics();
    PrintError(error->message);
    return kExitUsage;
  }
  std::vector<CompiledComponent> compiled;
  std::optional<UsageError> too_large;
  const bool compiled_ok = CompileComponents(*program, target, algorithms, diagnostics, compiled, too_large);
  report_diagnostics();
  if (too_large) {
    PrintError(too_large->message);
    return kExitUsage;
  }
  if (!compiled_ok || diagnostics.has_errors()) return kExitModelErrors;

  std::vector<runtime::ComponentSetup> setups;
  std::vector<runtime::Route> routes;
  usage = ComponentSetups(target, compiled, algorithms, setups);
  if (!usage) usage = CheckSolverIsUsed(options, algorithms, compiled);
  if (!usage) usage = ApplyPropertyOptions(options, algorithms);
  if (!usage) usage = ApplyParamOptions(options, target, setups);
  if (usage) {
    PrintError(usage->message);
    return kExitUsage;
  }
  for (runtime::ComponentSetup& setup : setups) setup.properties = algorithms.For(setup.model->dae).properties;
  if (std::optional<std::string> error = Routes(app, compiled, routes)) {
    PrintError(*error);
    return kExitModelErrors;
  }
  // Installed before the manager is set up, which takes the handlers'
  // descriptor (Timing), and before the results file is made, so that no
  // signal can end cdpm and leave that file half made.
  const SignalHandlers handlers;
  runtime::SimulatorManager manager;
  if (std::optional<std::string> error = manager.Setup(Timing(options, app), std::move(setups), std::move(routes))) {
    PrintError(*error);
    return kExitUsage;
  }
  PrintStartNotes(options, app, manager);
  return Simulate(options, manager);
}

void InstallRun(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Compile and simulate a model or an application; write CSV results");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  CLI::Option* model = command->add_option("--model", options->model, "the model to run in the default application");
  command->add_option("--app", options->app, "the application to run")->excludes(model);
  command->add_option("--solver", options->solver, "the ODE or DAE algorithm (by its kind), overriding the application's");
  AddSolverTypeOption(*command, options->solver_type);
  // One value per occurrence, so that `--set A=1 FILE` leaves FILE alone.
  command->add_option("--set", options->settings, "an integrator property, Property=Value; repeatable")
      ->allow_extra_args(false);
  command->add_option("--rtol", options->rtol, "RelativeTolerance");
  command->add_option("--atol", options->atol, "AbsoluteTolerance");
  command->add_option("--param", options->params, "a parameter, start value or input default, NAME=VALUE; repeatable")
      ->allow_extra_args(false);
  command->add_option("--stop", options->stop, "StopTime, s");
  command->add_option("--step", options->step, "TimeStep, s");
  command->add_option("--fs", options->fs, "process frequency, Hz");
  command->add_flag("--adaptive", options->adaptive, "AdaptiveTimeStep = true");
  command->add_option("--output-step", options->output_step, "interval between result rows, s (default 1/fs)");
  command->add_option("-o", options->output, "results file (default: standard output)");
  command->add_flag("--stats", options->stats, "print solver statistics to standard error at the end");
  command->add_flag("--realtime", options->realtime, "pace cycles to the wall clock; report NotRealTime cycles");
  command->add_option("--plot", options->plot, "also draw the results against time (.svg or .png)");
  command->add_option("--plot-vars", options->plot_vars, "the variables to plot, comma-separated");
  command->callback([options, &exit_code] { exit_code = RunCommand(*options); });
}

const CommandRegistrar registrar(20, InstallRun);

}  // namespace
}  // namespace cdpm::driver
