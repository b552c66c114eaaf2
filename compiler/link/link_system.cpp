#include "compiler/link/link_system.h"

#include <algorithm>
#include <map>

#include "compiler/link/algorithm_choice.h"
#include "compiler/link/compile_components.h"
#include "compiler/link/link_application.h"
#include "compiler/link/quoting.h"
#include "compiler/link/run_target.h"
#include "compiler/sema/suggest.h"

namespace cdpm::link {
namespace {

std::vector<std::string> MemberNames(const ir::System& system) {
  std::vector<std::string> names;
  for (const ir::SystemMember& member : system.members) names.push_back(member.name);
  return names;
}

// --step and --adaptive would set one TimeStep for applications that each have their own.
bool CheckNoApplicationTiming(const ir::Program& program, const ir::System& system, const RunOverrides& request,
                              DiagnosticEngine& diagnostics) {
  std::vector<std::string> applications;
  for (const ir::SystemMember& member : system.members) {
    applications.push_back(program.applications.at(member.application).name);
  }
  if (request.step) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::OptionPerApplication, "--step", system.name, "TimeStep",
                     JoinQuoted(applications));
    return false;
  }
  if (request.adaptive) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::OptionPerApplication, "--adaptive", system.name,
                     "AdaptiveTimeStep = true", JoinQuoted(applications));
    return false;
  }
  return true;
}

// Every --param, MEMBER.COMPONENT.NAME=VALUE, given to its member with
// MEMBER. taken off; nothing when one names no member.
std::optional<std::vector<std::vector<std::string>>> ParamsByMember(const ir::System& system,
                                                                    const RunOverrides& request,
                                                                    DiagnosticEngine& diagnostics) {
  const std::vector<std::string> members = MemberNames(system);
  std::vector<std::vector<std::string>> params(members.size());
  for (const std::string& text : request.params) {
    const std::optional<Assignment> assignment = ParseAssignment("--param", text, diagnostics);
    if (!assignment) return std::nullopt;
    const std::size_t dot = assignment->name.find('.');
    const std::string member = assignment->name.substr(0, dot);
    bool found = false;
    for (std::size_t i = 0; i < members.size() && dot != std::string::npos; ++i) {
      if (members[i] != member) continue;
      params[i].push_back(text.substr(dot + 1));
      found = true;
    }
    if (!found) {
      diagnostics.Emit(SourceSpan{}, DiagnosticId::SystemParamWithoutMember, text, JoinQuoted(members),
                       dot == std::string::npos ? "" : sema::SuggestionSuffix(member, members));
      return std::nullopt;
    }
  }
  return params;
}

// One application's target and compiled models, shared by its members.
struct CompiledTarget {
  RunTarget target;
  Algorithms algorithms;
  std::vector<ComponentCode> code;

  // Whether an algorithm its components use takes the property.
  bool Accepts(runtime::PropertyId id) const {
    return std::any_of(code.begin(), code.end(),
                       [&](const ComponentCode& entry) { return algorithms.For(entry.model->dae).info->Accepts(id); });
  }
};

// An integrator property (--set, --rtol, --atol) goes to every application
// whose algorithms take it, as it goes to every algorithm of an application
// that takes it; one that none takes stays with every application, whose
// linking then says so.
void KeepAcceptedProperties(const RunOverrides& request, const std::vector<const CompiledTarget*>& members,
                            std::size_t member, RunOverrides& member_request) {
  const auto accepted = [&](runtime::PropertyId id) {
    const bool by_any = std::any_of(members.begin(), members.end(), [&](const CompiledTarget* m) { return m->Accepts(id); });
    return !by_any || members[member]->Accepts(id);
  };
  member_request.properties.clear();
  for (const std::string& text : request.properties) {
    const std::optional<runtime::PropertyId> id = runtime::FindProperty(text.substr(0, text.find('=')));
    if (!id || accepted(*id)) member_request.properties.push_back(text);
  }
  if (request.rtol && !accepted(runtime::PropertyId::RelativeTolerance)) member_request.rtol.reset();
  if (request.atol && !accepted(runtime::PropertyId::AbsoluteTolerance)) member_request.atol.reset();
}

}  // namespace

std::optional<SystemPlan> LinkSystem(const ir::Program& program, const ir::System& system, const RunOverrides& request,
                                     bool split_results, DiagnosticEngine& diagnostics) {
  if (!CheckNoApplicationTiming(program, system, request, diagnostics)) return std::nullopt;
  const std::optional<std::vector<std::vector<std::string>>> params = ParamsByMember(system, request, diagnostics);
  if (!params) return std::nullopt;

  SystemPlan plan;
  plan.settings.fs = request.fs.value_or(system.fs);
  plan.settings.stop_time = request.stop.value_or(system.stop_time);
  plan.settings.output_step = split_results ? 0 : request.output_step.value_or(0);
  plan.settings.split_results = split_results;

  std::map<std::uint32_t, CompiledTarget> compiled;  // by application
  bool ok = true;
  for (const ir::SystemMember& member : system.members) {
    if (compiled.count(member.application) != 0) continue;
    std::optional<RunTarget> target = MemberTarget(program, member, request, diagnostics);
    if (!target) return std::nullopt;
    const std::optional<Algorithms> algorithms = ChooseAlgorithms(target->application, request, diagnostics);
    if (!algorithms) return std::nullopt;
    std::optional<std::vector<ComponentCode>> code = CompileComponents(program, *target, *algorithms, diagnostics);
    if (!code) {
      ok = false;  // every application's errors, as CompileComponents reports every component's
      continue;
    }
    compiled.emplace(member.application, CompiledTarget{std::move(*target), *algorithms, std::move(*code)});
  }
  if (!ok) return std::nullopt;
  std::vector<const CompiledTarget*> by_member;
  for (const ir::SystemMember& member : system.members) by_member.push_back(&compiled.at(member.application));

  for (std::size_t i = 0; i < system.members.size(); ++i) {
    const ir::SystemMember& member = system.members[i];
    const CompiledTarget& application = compiled.at(member.application);
    RunOverrides member_request = request;
    member_request.member = member.name;
    member_request.params = (*params)[i];
    KeepAcceptedProperties(request, by_member, i, member_request);
    member_request.stop = plan.settings.stop_time;
    member_request.fs.reset();
    // The combined rows need a row of every member at every system output step.
    member_request.output_step =
        split_results ? request.output_step : request.output_step.value_or(1.0 / plan.settings.fs);
    std::optional<RunPlan> linked =
        LinkApplication(application.target, program.models, application.code, member_request, diagnostics);
    if (!linked) return std::nullopt;
    runtime::SystemApplicationSetup setup;
    setup.name = member.name;
    setup.settings = std::move(linked->settings);
    setup.components = std::move(linked->components);
    setup.routes = std::move(linked->routes);
    if (member.rank) setup.rank = static_cast<int>(*member.rank);
    plan.applications.push_back(std::move(setup));
    plan.adaptive_off_hints.push_back(std::move(linked->adaptive_off_hint));
  }

  for (const ir::SystemConnection& connection : system.connections) {
    const CompiledTarget& from = compiled.at(system.members.at(connection.from.member).application);
    const CompiledTarget& to = compiled.at(system.members.at(connection.to.member).application);
    std::optional<runtime::Route> route =
        ResolveRoute(program.models, {from.target.application, from.code}, connection.from.signal,
                     {to.target.application, to.code}, connection.to.signal, diagnostics);
    if (!route) return std::nullopt;
    plan.routes.push_back({connection.from.member, connection.to.member, *route});
  }
  return plan;
}

}  // namespace cdpm::link
