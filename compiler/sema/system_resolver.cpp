#include "compiler/sema/system_resolver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>

#include "compiler/sema/expr_lowering.h"
#include "compiler/sema/limits.h"
#include "compiler/sema/signal_ends.h"
#include "compiler/sema/suggest.h"
#include "runtime/catalogue/algorithm_catalogue.h"

namespace cdpm::sema {
namespace {

// The same tolerance as the runtime's check (SystemRunner::Setup): fs values are written in decimals.
constexpr double kWholeTolerance = 1e-9;

bool IsWholeMultiple(double ratio) {
  const double nearest = std::round(ratio);
  return nearest >= 1 && std::fabs(ratio - nearest) <= kWholeTolerance * ratio;
}

// The largest rate that divides every rate of `rates` a whole number of
// times, found in decimal steps: rates scaled by 10^k until all are whole,
// then their greatest common divisor. None when no scale up to 10^9 makes them whole.
std::optional<double> LargestCommonRate(const std::vector<double>& rates) {
  for (double scale = 1; scale <= 1e9; scale *= 10) {
    std::uint64_t divisor = 0;
    bool whole = true;
    for (double rate : rates) {
      const double scaled = rate * scale;
      if (scaled > 1e15 || !IsWholeMultiple(scaled)) {
        whole = false;
        break;
      }
      divisor = std::gcd(divisor, static_cast<std::uint64_t>(std::round(scaled)));
    }
    if (whole && divisor > 0) return static_cast<double>(divisor) / scale;
  }
  return std::nullopt;
}

// "system fs values that fit every member: 100, 50, 25, 20 or 10 Hz".
std::string FittingRates(const std::vector<double>& rates) {
  std::optional<double> largest = LargestCommonRate(rates);
  if (!largest) return "no system fs fits every member; give the applications fs values with a common whole fraction";
  std::string text = "system fs values that fit every member: ";
  constexpr int kFractions[] = {1, 2, 4, 5, 10};
  for (std::size_t i = 0; i < std::size(kFractions); ++i) {
    text += fmt::format("{}{}", i == 0 ? "" : (i + 1 == std::size(kFractions) ? " or " : ", "),
                        *largest / kFractions[i]);
  }
  return text + " Hz";
}

// A signal end of a member: the member, the ends' texts and its symbol.
struct ResolvedSystemEnd {
  ir::SystemSignalEnd end;
  ConnectEndSymbol symbol;
};

class SystemResolver {
 public:
  SystemResolver(const SystemEntry& entry, const std::vector<ir::Application>& applications,
                 const std::vector<ModelResolution>& models,
                 const std::unordered_map<std::string, std::uint32_t>& model_index, GlobalScope& globals,
                 DiagnosticEngine& diagnostics)
      : module_(*entry.module),
        ast_system_(*entry.system),
        applications_(applications),
        models_(models),
        model_index_(model_index),
        globals_(globals),
        diagnostics_(diagnostics),
        lowering_(scratch_, globals, diagnostics, nullptr, kMaxLoweredNodesPerModel) {
    system_.name = ast_system_.name.text;
    system_.span = ast_system_.name.span;
    system_.in_main_file = entry.in_main_file;
  }

  ir::System Resolve() {
    ResolveSettings();
    if (ast_system_.members.empty() && !PartlySkipped()) {
      diagnostics_.Emit(ast_system_.name.span, DiagnosticId::SystemWithoutMembers, ast_system_.name.text);
    }
    for (const ast::SystemMember& member : ast_system_.members) ResolveMember(member);
    CheckRates();
    CheckStepCount();
    for (const ast::SystemConnect& connect : ast_system_.connects) ResolveConnect(connect);
    return std::move(system_);
  }

 private:
  // Whether a syntax error skipped text inside the system, which may have held its members.
  bool PartlySkipped() const {
    return std::any_of(module_.syntax_gaps.begin(), module_.syntax_gaps.end(), [&](const ast::SyntaxGap& gap) {
      return gap.span.begin >= ast_system_.span.begin && gap.span.begin < ast_system_.span.end;
    });
  }

  // A number written as literals and arithmetic on them.
  std::optional<double> NumberOf(const ast::Setting& setting) {
    if (!module_.Has(setting.value)) return std::nullopt;
    const ast::Expr& expr = module_.expr(setting.value);
    if (expr.kind == ast::ExprKind::Name && expr.name != "pi") {
      diagnostics_.Emit(expr.span, DiagnosticId::SettingNeedsNumber, setting.name.text, expr.name);
      return std::nullopt;
    }
    Value value = lowering_.LowerNumber(module_, setting.value, Context::Setting);
    if (!value.ok()) return std::nullopt;
    return scratch_.node(value.id).value;
  }

  // False, after reporting it, for a second setting of one name or an indexed one.
  bool FirstPlainSetting(const ast::Setting& setting, std::unordered_map<std::string, SourceSpan>& seen) {
    auto [first, inserted] = seen.try_emplace(setting.name.text, setting.name.span);
    if (!inserted) {
      diagnostics_.Emit(setting.name.span, DiagnosticId::DuplicateSetting, setting.name.text)
          .Note(first->second, DiagnosticId::NoteFirstDefinition, setting.name.text);
      return false;
    }
    if (setting.index != ast::kNoExpr) {
      diagnostics_.Emit(setting.span, DiagnosticId::SettingNotAnArray, setting.name.text);
      return false;
    }
    return true;
  }

  void ResolveSettings() {
    static const std::vector<std::string> kSettings = {"fs", "StopTime"};
    static const std::vector<std::string> kApplicationSettings = {"TimeStep", "AdaptiveTimeStep"};
    std::unordered_map<std::string, SourceSpan> seen;
    for (const ast::Setting& setting : ast_system_.settings) {
      const std::string& name = setting.name.text;
      if (std::find(kApplicationSettings.begin(), kApplicationSettings.end(), name) != kApplicationSettings.end()) {
        diagnostics_.Emit(setting.name.span, DiagnosticId::SystemSettingOfApplication, name);
        continue;
      }
      if (std::find(kSettings.begin(), kSettings.end(), name) == kSettings.end()) {
        diagnostics_.Emit(setting.name.span, DiagnosticId::UnknownSystemSetting, name, SuggestionSuffix(name, kSettings));
        continue;
      }
      if (!FirstPlainSetting(setting, seen)) continue;
      std::optional<double> value = NumberOf(setting);
      if (!value) continue;
      if (!std::isfinite(*value) || *value <= 0) {
        diagnostics_.Emit(module_.expr(setting.value).span, DiagnosticId::SettingNotPositive, name,
                          fmt::format("{}", *value));
        continue;
      }
      if (name == "fs") system_.fs = *value, fs_setting_ = &setting;
      if (name == "StopTime") system_.stop_time = *value, stop_time_setting_ = &setting;
    }
  }

  void ResolveMember(const ast::SystemMember& member) {
    auto [first, inserted] = member_index_.try_emplace(member.name.text, static_cast<std::uint32_t>(system_.members.size()));
    if (!inserted) {
      diagnostics_.Emit(member.name.span, DiagnosticId::DuplicateSystemMember, member.name.text)
          .Note(system_.members[first->second].span, DiagnosticId::NoteFirstDefinition, member.name.text);
      return;
    }
    ir::SystemMember resolved;
    resolved.name = member.name.text;
    resolved.span = member.name.span;
    const ApplicationEntry* application = globals_.applications().Find(member.application.text);
    if (application) {
      resolved.application = static_cast<std::uint32_t>(application - globals_.applications().entries.data());
    } else {
      diagnostics_.Emit(member.application.span, DiagnosticId::UnknownSystemApplication, member.application.text,
                        SuggestionSuffix(member.application.text, globals_.applications().Names()));
    }
    std::unordered_map<std::string, SourceSpan> seen;
    for (const ast::Setting& setting : member.settings) {
      if (setting.name.text != "rank") {
        diagnostics_.Emit(setting.name.span, DiagnosticId::UnknownMemberSetting, setting.name.text,
                          SuggestionSuffix(setting.name.text, {"rank"}));
        continue;
      }
      if (!FirstPlainSetting(setting, seen)) continue;
      std::optional<double> rank = NumberOf(setting);
      if (!rank) continue;
      if (!(*rank >= 0) || std::floor(*rank) != *rank || *rank > double(UINT32_MAX)) {
        diagnostics_.Emit(module_.expr(setting.value).span, DiagnosticId::RankNotWholeNumber, fmt::format("{}", *rank));
        continue;
      }
      resolved.rank = static_cast<std::uint32_t>(*rank);
    }
    member_application_span_.push_back(member.application.span);
    member_known_.push_back(application != nullptr);
    system_.members.push_back(std::move(resolved));
  }

  // The system's StopTime replaces each member's, whose run counts TimeSteps
  // in doubles, exact only up to runtime::kMaxTimeSteps: the member with the
  // smallest TimeStep counts the most.
  void CheckStepCount() {
    const ir::Application* finest = nullptr;
    for (std::size_t i = 0; i < system_.members.size(); ++i) {
      if (!member_known_[i]) continue;  // its application is unknown: no index into applications_
      const ir::Application& application = applications_[system_.members[i].application];
      if (!finest || application.time_step < finest->time_step) finest = &application;
    }
    if (!finest || !stop_time_setting_) return;
    const double steps = system_.stop_time / finest->time_step;
    if (steps <= runtime::kMaxTimeSteps) return;
    diagnostics_.Emit(stop_time_setting_->span, DiagnosticId::TooManyTimeSteps, fmt::format("{}", system_.stop_time),
                      fmt::format("{}", steps), fmt::format("{}", finest->time_step),
                      fmt::format("{}", runtime::kMaxTimeSteps));
  }

  // The system period must hold a whole number of every member's cycles.
  void CheckRates() {
    std::vector<double> rates;
    for (std::size_t i = 0; i < system_.members.size(); ++i) {
      if (member_known_[i]) rates.push_back(applications_[system_.members[i].application].fs);
    }
    for (std::size_t i = 0; i < system_.members.size(); ++i) {
      if (!member_known_[i]) continue;
      const ir::SystemMember& member = system_.members[i];
      const ir::Application& application = applications_[member.application];
      if (IsWholeMultiple(application.fs / system_.fs)) continue;
      auto builder = diagnostics_.Emit(member_application_span_[i], DiagnosticId::SystemFsDoesNotFit,
                                       fmt::format("{}", system_.fs), member.name, application.name,
                                       fmt::format("{}", application.fs), fmt::format("{}", 1 / application.fs),
                                       fmt::format("{}", 1 / system_.fs), FittingRates(rates));
      if (fs_setting_) builder.Note(fs_setting_->span, DiagnosticId::NoteSetHere, "fs");
    }
  }

  std::optional<ResolvedSystemEnd> ResolveEnd(const ast::SystemEndpoint& endpoint) {
    if (endpoint.path.size() != 3) {
      diagnostics_.Emit(endpoint.span, DiagnosticId::SystemEndpointShape, diagnostics_.sources().Text(endpoint.span));
      return std::nullopt;
    }
    const ast::Identifier& member_name = endpoint.path[0];
    const ast::Identifier& component_name = endpoint.path[1];
    auto member = member_index_.find(member_name.text);
    if (member == member_index_.end()) {
      std::vector<std::string> names;
      for (const ir::SystemMember& known : system_.members) names.push_back(known.name);
      diagnostics_.Emit(member_name.span, DiagnosticId::UnknownSystemMember, system_.name, member_name.text,
                        SuggestionSuffix(member_name.text, names));
      return std::nullopt;
    }
    if (!member_known_[member->second]) return std::nullopt;  // its unknown application is reported
    const ir::SystemMember& resolved_member = system_.members[member->second];
    const ir::Application& application = applications_[resolved_member.application];
    std::vector<std::string> component_names;
    const ir::Component* component = nullptr;
    for (const ir::Component& candidate : application.components) {
      component_names.push_back(candidate.name);
      if (candidate.name == component_name.text) component = &candidate;
    }
    if (!component) {
      diagnostics_.Emit(component_name.span, DiagnosticId::UnknownApplicationComponent, application.name,
                        resolved_member.name, component_name.text,
                        SuggestionSuffix(component_name.text, component_names));
      return std::nullopt;
    }
    if (!ComponentModelResolved(resolved_member.application, component->name)) return std::nullopt;
    const ModelResolution& model = models_[component->model];
    const Symbol* symbol = FindModelMember(model, endpoint.path[2], DiagnosticId::UnknownMember, diagnostics_);
    if (!symbol) return std::nullopt;
    auto range = ElementRange(*symbol, module_, endpoint.index, endpoint.span, /*whole_array_allowed=*/false, lowering_,
                              diagnostics_);
    if (!range) return std::nullopt;
    ResolvedSystemEnd end;
    end.end.member = member->second;
    end.end.signal.component = static_cast<std::uint32_t>(component - application.components.data());
    end.end.signal.kind = *VarKindOf(symbol->kind);
    end.end.signal.index = symbol->first + static_cast<std::uint32_t>(range->first);
    end.symbol = {symbol, resolved_member.name + "." + component->name + "." + ElementName(*symbol, range->first),
                  endpoint.span};
    return end;
  }

  // Whether the component's model exists: an unknown one is reported with its application.
  bool ComponentModelResolved(std::uint32_t application, const std::string& component) const {
    const ast::Application& ast_application = *globals_.applications().entries[application].application;
    for (const ast::Component& candidate : ast_application.components) {
      if (candidate.name.text == component) return model_index_.count(candidate.model.text) != 0;
    }
    return false;
  }

  static std::uint64_t InputKey(const ir::SignalEnd& end) { return std::uint64_t(end.component) << 32 | end.index; }

  // The inputs an application connects itself, each with its connect; built
  // once per application so that many system connects stay linear.
  const std::unordered_map<std::uint64_t, SourceSpan>& InsideSources(std::uint32_t application) {
    auto [sources, inserted] = inside_sources_.try_emplace(application);
    if (inserted) {
      for (const ir::Connection& connection : applications_[application].connections) {
        sources->second.emplace(InputKey(connection.to), connection.span);
      }
    }
    return sources->second;
  }

  void ResolveConnect(const ast::SystemConnect& connect) {
    std::optional<ResolvedSystemEnd> from = ResolveEnd(connect.from);
    std::optional<ResolvedSystemEnd> to = ResolveEnd(connect.to);
    if (!from || !to) return;
    if (from->end.member == to->end.member) {
      const ir::SystemMember& member = system_.members[from->end.member];
      const std::string_view within_from = std::string_view(from->symbol.text).substr(member.name.size() + 1);
      const std::string_view within_to = std::string_view(to->symbol.text).substr(member.name.size() + 1);
      diagnostics_.Emit(connect.span, DiagnosticId::SystemConnectWithinMember, member.name, within_from, within_to,
                        applications_[member.application].name);
      return;
    }
    if (!CheckConnectDirections(from->symbol, to->symbol, diagnostics_)) return;
    const std::uint32_t application = system_.members[to->end.member].application;
    const std::unordered_map<std::uint64_t, SourceSpan>& inside = InsideSources(application);
    auto connected = inside.find(InputKey(to->end.signal));
    if (connected != inside.end()) {
      const std::string& name = applications_[application].name;
      diagnostics_.Emit(connect.to.span, DiagnosticId::InputConnectedInApplication, to->symbol.text, name)
          .Note(connected->second, DiagnosticId::NoteConnectedInApplication, to->symbol.text, name);
      return;
    }
    auto [first, inserted] = input_sources_.try_emplace(to->symbol.text, connect.span);
    if (!inserted) {
      diagnostics_.Emit(connect.to.span, DiagnosticId::InputHasTwoSources, to->symbol.text)
          .Note(first->second, DiagnosticId::NoteFirstSource, to->symbol.text);
      return;
    }
    system_.connections.push_back({from->end, to->end, connect.span});
  }

  const ast::Module& module_;
  const ast::System& ast_system_;
  const std::vector<ir::Application>& applications_;
  const std::vector<ModelResolution>& models_;
  const std::unordered_map<std::string, std::uint32_t>& model_index_;
  GlobalScope& globals_;
  DiagnosticEngine& diagnostics_;
  ir::ExprGraph scratch_;
  ExprLowering lowering_;
  ir::System system_;
  const ast::Setting* fs_setting_ = nullptr;
  const ast::Setting* stop_time_setting_ = nullptr;
  std::unordered_map<std::string, std::uint32_t> member_index_;  // name -> resolved member
  std::vector<SourceSpan> member_application_span_;              // resolved member -> its application's name
  std::vector<bool> member_known_;                               // resolved member -> its application exists
  std::unordered_map<std::string, SourceSpan> input_sources_;    // "ctrl.pid.measured" -> first connect
  std::unordered_map<std::uint32_t, std::unordered_map<std::uint64_t, SourceSpan>> inside_sources_;
};

}  // namespace

ir::System ResolveSystem(const SystemEntry& entry, const std::vector<ir::Application>& applications,
                         const std::vector<ModelResolution>& models,
                         const std::unordered_map<std::string, std::uint32_t>& model_index, GlobalScope& globals,
                         DiagnosticEngine& diagnostics) {
  return SystemResolver(entry, applications, models, model_index, globals, diagnostics).Resolve();
}

}  // namespace cdpm::sema
