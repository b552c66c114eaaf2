#include "compiler/link/link_application.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "cdpm/check.h"
#include "compiler/link/quoting.h"
#include "compiler/sema/suggest.h"

namespace cdpm::link {
namespace {

using runtime::AlgorithmInfo;
using runtime::AlgorithmKind;

// A decimal number as the language writes one, with an optional sign: "+1",
// "-2.5e3". A value below the smallest double reads as 0 or a subnormal, as a
// literal does; one beyond the largest is refused. Empty on success, else the problem.
std::string ParseNumber(const std::string& text, double& value) {
  const bool signed_plus = !text.empty() && text.front() == '+';
  const std::string_view digits = std::string_view(text).substr(signed_plus ? 1 : 0);
  const char* end = digits.data() + digits.size();
  const std::from_chars_result parsed = std::from_chars(digits.data(), end, value, std::chars_format::general);
  const bool malformed = digits.empty() || digits.front() == '+' || parsed.ptr != end ||
                         (parsed.ec != std::errc() && parsed.ec != std::errc::result_out_of_range);
  if (malformed) return "is not a number";
  if (parsed.ec == std::errc::result_out_of_range) {
    value = std::strtod(std::string(digits).c_str(), nullptr);
    if (std::isinf(value)) return "is too large for a double";
  }
  if (!std::isfinite(value)) return "is not a finite number";
  return {};
}

runtime::ValueOverride ToOverride(const Settable& settable, double value) {
  using Slot = runtime::ValueOverride::Slot;
  const Slot slot = settable.kind == Settable::Kind::Parameter ? Slot::Parameter
                    : settable.kind == Settable::Kind::Unknown ? Slot::Unknown
                                                               : Slot::Input;
  return {slot, settable.index, value};
}

// The state sets' states and choice inputs, and the relations' memories
// (event lowering's), are the run's to set, not the user's.
bool SetByTheRun(const runtime::CompiledModel& model, Settable slot) {
  if (slot.kind == Settable::Kind::Parameter) return false;
  if (slot.kind == Settable::Kind::Input) {
    for (const runtime::ZeroCrossing& crossing : model.crossings) {
      if (crossing.memory_input == slot.index) return true;
    }
  }
  for (const runtime::StateSet& set : model.state_sets) {
    const std::vector<std::uint32_t>& owned =
        slot.kind == Settable::Kind::Input ? set.selection_inputs : set.state_unknowns;
    if (std::find(owned.begin(), owned.end(), slot.index) != owned.end()) return true;
  }
  return false;
}

std::vector<std::string> SettableNames(const runtime::CompiledModel& model, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& [list, kind] : {std::pair{&model.parameter_names, Settable::Kind::Parameter},
                                   std::pair{&model.unknown_names, Settable::Kind::Unknown},
                                   std::pair{&model.input_names, Settable::Kind::Input}}) {
    for (std::size_t index = 0; index < list->size(); ++index) {
      if (SetByTheRun(model, {kind, static_cast<std::uint32_t>(index)})) continue;
      names.push_back(prefix + (*list)[index]);
    }
  }
  return names;
}

// Where a connection end lives in its component's compiled model: the
// resolved model names it, the compiled one has it under that name.
bool ResolveSignalEnd(std::span<const ir::ResolvedModel> models, CompiledApplication app, const ir::SignalEnd& end,
                      runtime::ResultColumn::Source& source, std::uint32_t& index, DiagnosticEngine& diagnostics) {
  const ir::ResolvedModel& model = models[app.application.components.at(end.component).model];
  const runtime::CompiledModel& code = *app.code[end.component].model;
  std::string name;
  const std::vector<std::string>* names = &code.unknown_names;
  source = runtime::ResultColumn::Source::Unknown;
  switch (end.kind) {
    case ir::VarKind::State: name = model.states.at(end.index).name; break;
    case ir::VarKind::Algebraic:
      name = model.algebraics.at(end.index).name;
      // Solved as an ODE, a DAE computes its algebraics after its outputs in `out`.
      if (!code.dae) {
        names = &code.output_names;
        source = runtime::ResultColumn::Source::Output;
      }
      break;
    case ir::VarKind::Output:
      name = model.defined.at(end.index).name;
      names = &code.output_names;
      source = runtime::ResultColumn::Source::Output;
      break;
    case ir::VarKind::Input:
      name = model.inputs.at(end.index).name;
      names = &code.input_names;
      break;
    case ir::VarKind::Discrete:  // a source: the model holds it in u
      name = model.inputs.at(end.index).name;
      names = &code.input_names;
      source = runtime::ResultColumn::Source::Input;
      break;
    case ir::VarKind::Parameter:
    case ir::VarKind::Var: CDPM_UNREACHABLE("sema connects only outputs, states, algebraics and inputs");
  }
  auto found = std::find(names->begin(), names->end(), name);
  if (found == names->end()) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::SignalEndNotCompiled, code.name, name);
    return false;
  }
  index = static_cast<std::uint32_t>(found - names->begin());
  return true;
}

// The state of linking one request: which algorithms the components use.
class Linker {
 public:
  Linker(const RunTarget& target, std::span<const ir::ResolvedModel> models, std::span<const ComponentCode> code,
         const RunOverrides& request, Algorithms algorithms, DiagnosticEngine& diagnostics)
      : target_(target), models_(models), code_(code), request_(request), algorithms_(std::move(algorithms)),
        diagnostics_(diagnostics) {}

  std::optional<RunPlan> Link() {
    RunPlan plan;
    if (!ComponentSetups(plan.components) || !CheckSolverIsUsed() || !ApplyProperties() || !ApplyParams(plan.components)) {
      return std::nullopt;
    }
    for (runtime::ComponentSetup& setup : plan.components) setup.properties = algorithms_.For(setup.model->dae).properties;
    if (!Routes(plan.routes)) return std::nullopt;
    const ir::Application& app = target_.application;
    plan.settings.timing.time_step = request_.step.value_or(app.time_step);
    plan.settings.timing.fs = request_.fs.value_or(app.fs);
    plan.settings.timing.stop_time = request_.stop.value_or(app.stop_time);
    plan.settings.timing.output_step = request_.output_step.value_or(0);
    plan.settings.adaptive_time_step = request_.adaptive || app.adaptive_time_step;
    plan.settings.realtime = request_.realtime;
    plan.adaptive_off_hint = request_.adaptive ? "leave out --adaptive" : "";
    if (app.adaptive_time_step) {
      plan.adaptive_off_hint += (plan.adaptive_off_hint.empty() ? "" : " and ") +
                                std::string("set AdaptiveTimeStep = false in application ") + Quoted(app.name);
    }
    return plan;
  }

 private:
  bool ComponentSetups(std::vector<runtime::ComponentSetup>& setups) {
    for (std::size_t i = 0; i < code_.size(); ++i) {
      const ir::Component& component = target_.application.components[i];
      const runtime::CompiledModel& model = *code_[i].model;
      (model.dae ? dae_used_ : ode_used_) = true;
      runtime::ComponentSetup setup;
      setup.name = component.name;
      setup.model = code_[i].model;
      setup.algorithm = algorithms_.For(model.dae).info;
      for (const ir::Override& value : component.overrides) {
        const std::vector<Settable> slots = FindSettable(model, value.target);
        if (slots.size() != 1) {
          diagnostics_.Emit(SourceSpan{}, DiagnosticId::OverrideNotSettable, setup.name, value.target);
          return false;
        }
        setup.overrides.push_back(ToOverride(slots.front(), value.value));
      }
      setups.push_back(std::move(setup));
    }
    return true;
  }

  // --solver names an algorithm of a kind no component is solved as. The
  // remedy offered is one the run then accepts: SolverType DAE turns every
  // model into residual form, SolverType ODE solves every loop and index-1
  // DAE inside the evaluation.
  bool CheckSolverIsUsed() {
    if (request_.solver.empty()) return true;
    const AlgorithmInfo* solver = runtime::AlgorithmCatalogue::Instance().Find(request_.solver);
    CDPM_CHECK(solver != nullptr, "--solver was checked when the algorithms were chosen");
    const bool dae = solver->kind == AlgorithmKind::Dae;
    if (dae ? dae_used_ : ode_used_) return true;
    const char* article_kind = dae ? "a DAE" : "an ODE";
    const char* verb = request_.solver_type ? "use" : "add";
    diagnostics_.Emit(SourceSpan{}, DiagnosticId::SolverKindUnused, solver->name, article_kind, article_kind, verb,
                      dae ? "DAE" : "ODE");
    return false;
  }

  // Properties, --rtol and --atol: every used algorithm that has the property gets it.
  bool ApplyProperties() {
    std::vector<Assignment> settings;
    for (const std::string& text : request_.properties) {
      std::optional<Assignment> assignment = ParseAssignment("--set", text, diagnostics_);
      if (!assignment) return false;
      settings.push_back(*assignment);
    }
    if (request_.rtol) settings.push_back({"RelativeTolerance", *request_.rtol});
    if (request_.atol) settings.push_back({"AbsoluteTolerance", *request_.atol});
    for (const Assignment& setting : settings) {
      const std::optional<runtime::PropertyId> id = runtime::FindProperty(setting.name);
      if (!id) {
        std::vector<std::string> known;
        for (int i = 0; i <= static_cast<int>(runtime::PropertyId::StabilityLimitDetection); ++i) {
          known.emplace_back(runtime::PropertyName(static_cast<runtime::PropertyId>(i)));
        }
        diagnostics_.Emit(SourceSpan{}, DiagnosticId::UnknownProperty, setting.name,
                          sema::SuggestionSuffix(setting.name, known), JoinQuoted(known));
        return false;
      }
      bool applied = false;
      std::string missing;
      for (auto [choice, used] : {std::pair{&algorithms_.ode, ode_used_}, std::pair{&algorithms_.dae, dae_used_}}) {
        if (!used) continue;
        if (!choice->info->Accepts(*id)) {
          missing = runtime::MissingPropertyMessage(*choice->info, setting.name);
          continue;
        }
        if (std::optional<std::string> error =
                runtime::ApplyProperty(*choice->info, setting.name, setting.value, choice->properties)) {
          diagnostics_.Emit(SourceSpan{}, DiagnosticId::PropertyRejected, *error);
          return false;
        }
        applied = true;
      }
      if (!applied) {
        diagnostics_.Emit(SourceSpan{}, DiagnosticId::PropertyRejected, missing);
        return false;
      }
    }
    return true;
  }

  bool ApplyParams(std::vector<runtime::ComponentSetup>& setups) {
    for (const std::string& text : request_.params) {
      std::optional<Assignment> assignment = ParseAssignment("--param", text, diagnostics_);
      if (!assignment) return false;
      const std::string& name = assignment->name;
      runtime::ComponentSetup* owner = nullptr;
      std::string member = name;
      if (!target_.single_model) {
        const std::size_t dot = name.find('.');
        const std::string component = dot == std::string::npos ? "" : name.substr(0, dot);
        for (runtime::ComponentSetup& setup : setups) {
          if (setup.name == component) owner = &setup;
        }
        member = dot == std::string::npos ? name : name.substr(dot + 1);
      } else {
        owner = &setups.front();
      }
      std::vector<Settable> slots;
      if (owner != nullptr) slots = FindSettable(*owner->model, member);
      if (slots.empty()) {
        // In a system, names are written MEMBER.COMPONENT.NAME.
        const std::string member_prefix = request_.member.empty() ? "" : request_.member + ".";
        std::string hint;
        if (!target_.single_model && name.find('.') == std::string::npos) {
          hint = member_prefix.empty() ? "; inside an application write COMPONENT.NAME"
                                       : "; inside a system write APPLICATION.COMPONENT.NAME";
        } else {
          std::vector<std::string> all_names;
          for (const runtime::ComponentSetup& setup : setups) {
            for (std::string& known : SettableNames(*setup.model, setup.name.empty() ? "" : setup.name + ".")) {
              all_names.push_back(member_prefix + known);
            }
          }
          hint = sema::SuggestionSuffix(member_prefix + name, all_names);
        }
        diagnostics_.Emit(SourceSpan{}, DiagnosticId::NoSuchSettable, member_prefix + name, hint);
        return false;
      }
      for (const Settable& slot : slots) owner->overrides.push_back(ToOverride(slot, assignment->value));
    }
    return true;
  }

  bool Routes(std::vector<runtime::Route>& routes) {
    const CompiledApplication app{target_.application, code_};
    for (const ir::Connection& connection : target_.application.connections) {
      std::optional<runtime::Route> route = ResolveRoute(models_, app, connection.from, app, connection.to, diagnostics_);
      if (!route) return false;
      routes.push_back(*route);
    }
    return true;
  }

  const RunTarget& target_;
  std::span<const ir::ResolvedModel> models_;
  std::span<const ComponentCode> code_;
  const RunOverrides& request_;
  Algorithms algorithms_;
  DiagnosticEngine& diagnostics_;
  bool ode_used_ = false, dae_used_ = false;
};

}  // namespace

std::optional<runtime::Route> ResolveRoute(std::span<const ir::ResolvedModel> models, CompiledApplication from,
                                           const ir::SignalEnd& from_end, CompiledApplication to,
                                           const ir::SignalEnd& to_end, DiagnosticEngine& diagnostics) {
  runtime::Route route;
  route.from_component = from_end.component;
  route.to_component = to_end.component;
  runtime::ResultColumn::Source destination{};
  if (!ResolveSignalEnd(models, from, from_end, route.source, route.from_index, diagnostics) ||
      !ResolveSignalEnd(models, to, to_end, destination, route.input, diagnostics)) {
    return std::nullopt;
  }
  return route;
}

std::vector<Settable> FindSettable(const runtime::CompiledModel& model, const std::string& name) {
  const std::string element_prefix = name + "[";
  std::vector<Settable> slots;
  for (const auto& [names, kind] : {std::pair{&model.parameter_names, Settable::Kind::Parameter},
                                    std::pair{&model.unknown_names, Settable::Kind::Unknown},
                                    std::pair{&model.input_names, Settable::Kind::Input}}) {
    for (std::size_t index = 0; index < names->size(); ++index) {
      const std::string& candidate = (*names)[index];
      const Settable found{kind, static_cast<std::uint32_t>(index)};
      if (SetByTheRun(model, found)) continue;
      if (candidate == name) return {found};
      if (candidate.compare(0, element_prefix.size(), element_prefix) == 0) slots.push_back(found);
    }
  }
  return slots;
}

std::optional<Assignment> ParseAssignment(const std::string& option, const std::string& text,
                                          DiagnosticEngine& diagnostics) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::AssignmentSyntax, option, text);
    return std::nullopt;
  }
  Assignment assignment{text.substr(0, equals), 0};
  const std::string written = text.substr(equals + 1);
  const std::string value_text = written == "true" ? "1" : written == "false" ? "0" : written;
  const std::string problem = ParseNumber(value_text, assignment.value);
  if (problem.empty()) return assignment;
  if (option == "--set" && runtime::FindProperty(assignment.name) == runtime::PropertyId::StabilityLimitDetection) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::AssignmentValueNotBoolean, text, assignment.name, written);
  } else {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::AssignmentValueNotNumber, option, text, written, problem);
  }
  return std::nullopt;
}

std::optional<RunPlan> LinkApplication(const RunTarget& target, std::span<const ir::ResolvedModel> models,
                                       std::span<const ComponentCode> code, const RunOverrides& request,
                                       DiagnosticEngine& diagnostics) {
  CDPM_CHECK(code.size() == target.application.components.size(), "one compiled model per component");
  std::optional<Algorithms> algorithms = ChooseAlgorithms(target.application, request, diagnostics);
  if (!algorithms) return std::nullopt;
  return Linker(target, models, code, request, std::move(*algorithms), diagnostics).Link();
}

}  // namespace cdpm::link
