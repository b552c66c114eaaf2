#include "compiler/sema/application_resolver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "compiler/sema/expr_lowering.h"
#include "compiler/sema/limits.h"
#include "compiler/sema/signal_ends.h"
#include "compiler/sema/suggest.h"
#include "runtime/catalogue/algorithm_catalogue.h"

namespace cdpm::sema {
namespace {

using runtime::AlgorithmInfo;
using runtime::AlgorithmKind;
using runtime::PropertyId;

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
  return text;
}

// Reports a setting whose name was already given, with a note at the first.
class SeenSettings {
 public:
  // `index_text` tells `T[1]` from `T[2]`; empty for plain names.
  bool FirstTime(const ast::Setting& setting, DiagnosticEngine& diagnostics, std::string_view index_text = {}) {
    std::string key = setting.name.text;
    if (!index_text.empty()) key.append("[").append(index_text).append("]");
    auto [it, inserted] = first_.try_emplace(key, setting.name.span);
    if (!inserted) {
      diagnostics.Emit(setting.name.span, DiagnosticId::DuplicateSetting, key)
          .Note(it->second, DiagnosticId::NoteFirstDefinition, key);
    }
    return inserted;
  }

 private:
  std::unordered_map<std::string, SourceSpan> first_;
};

class ApplicationResolver {
 public:
  ApplicationResolver(const ApplicationEntry& entry, const std::vector<ModelResolution>& models,
                      const std::unordered_map<std::string, std::uint32_t>& model_index, GlobalScope& globals,
                      DiagnosticEngine& diagnostics)
      : module_(*entry.module),
        ast_application_(*entry.application),
        models_(models),
        model_index_(model_index),
        diagnostics_(diagnostics),
        lowering_(scratch_, globals, diagnostics, nullptr, kMaxLoweredNodesPerModel) {
    application_.name = ast_application_.name.text;
    application_.span = ast_application_.name.span;
    application_.in_main_file = entry.in_main_file;
  }

  ir::Application Resolve() {
    ResolveSettings();
    for (const ast::Integrator& integrator : ast_application_.integrators) ResolveIntegrator(integrator);
    for (const ast::Component& component : ast_application_.components) ResolveComponent(component);
    for (const ast::Connect& connect : ast_application_.connects) ResolveConnect(connect);
    return std::move(application_);
  }

 private:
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

  std::optional<double> PositiveNumberOf(const ast::Setting& setting, bool zero_allowed = false) {
    std::optional<double> value = NumberOf(setting);
    if (!value) return std::nullopt;
    if (!std::isfinite(*value) || *value < 0 || (*value == 0 && !zero_allowed)) {
      diagnostics_.Emit(module_.expr(setting.value).span,
                        zero_allowed ? DiagnosticId::SettingNegative : DiagnosticId::SettingNotPositive,
                        setting.name.text, fmt::format("{}", *value));
      return std::nullopt;
    }
    return value;
  }

  std::optional<std::int64_t> PositiveIntegerOf(const ast::Setting& setting) {
    std::optional<double> value = PositiveNumberOf(setting);
    if (!value) return std::nullopt;
    if (std::floor(*value) != *value || *value > 1e15) {
      diagnostics_.Emit(module_.expr(setting.value).span, DiagnosticId::SettingNeedsInteger, setting.name.text,
                        fmt::format("{}", *value));
      return std::nullopt;
    }
    return static_cast<std::int64_t>(*value);
  }

  // One of `words`, spelled exactly; a near miss gets a suggestion.
  std::optional<std::size_t> WordOf(const ast::Setting& setting, const std::vector<std::string>& words,
                                    DiagnosticId id) {
    if (!module_.Has(setting.value)) return std::nullopt;
    const ast::Expr& expr = module_.expr(setting.value);
    if (expr.kind == ast::ExprKind::Name) {
      for (std::size_t i = 0; i < words.size(); ++i) {
        if (words[i] == expr.name) return i;
      }
    }
    std::string written = expr.kind == ast::ExprKind::Name ? expr.name : std::string(diagnostics_.sources().Text(expr.span));
    diagnostics_.Emit(expr.span, id, setting.name.text, written, SuggestionSuffix(written, words));
    return std::nullopt;
  }

  bool NoIndex(const ast::Setting& setting) {
    if (setting.index == ast::kNoExpr) return true;
    diagnostics_.Emit(setting.span, DiagnosticId::SettingNotAnArray, setting.name.text);
    return false;
  }

  void ResolveSettings() {
    static const std::vector<std::string> kSettings = {"TimeStep", "fs", "AdaptiveTimeStep", "StopTime"};
    SeenSettings seen;
    const ast::Setting* time_step = nullptr;
    const ast::Setting* fs = nullptr;
    const ast::Setting* stop_time = nullptr;
    for (const ast::Setting& setting : ast_application_.settings) {
      const std::string& name = setting.name.text;
      if (std::find(kSettings.begin(), kSettings.end(), name) == kSettings.end()) {
        diagnostics_.Emit(setting.name.span, DiagnosticId::UnknownSetting, name, SuggestionSuffix(name, kSettings));
        continue;
      }
      if (!seen.FirstTime(setting, diagnostics_) || !NoIndex(setting)) continue;
      if (name == "AdaptiveTimeStep") {
        if (auto word = WordOf(setting, {"false", "true"}, DiagnosticId::SettingNeedsBoolean)) {
          application_.adaptive_time_step = *word == 1;
        }
        continue;
      }
      std::optional<double> value = PositiveNumberOf(setting);
      if (!value) continue;
      if (name == "TimeStep") application_.time_step = *value, time_step = &setting;
      if (name == "fs") application_.fs = *value, fs = &setting;
      if (name == "StopTime") application_.stop_time = *value, stop_time = &setting;
    }
    CheckCycleAgainstTimeStep(time_step, fs);
    CheckStepCount(time_step, stop_time);
  }

  // The run counts TimeSteps in doubles, exact only up to runtime::kMaxTimeSteps.
  void CheckStepCount(const ast::Setting* time_step, const ast::Setting* stop_time) {
    const double steps = application_.stop_time / application_.time_step;
    if (steps <= runtime::kMaxTimeSteps) return;
    auto builder = diagnostics_.Emit(stop_time ? stop_time->span : time_step->span, DiagnosticId::TooManyTimeSteps,
                                     fmt::format("{}", application_.stop_time), fmt::format("{}", steps),
                                     fmt::format("{}", application_.time_step), fmt::format("{}", runtime::kMaxTimeSteps));
    if (stop_time && time_step) builder.Note(time_step->span, DiagnosticId::NoteSetHere, "TimeStep");
  }

  // One process cycle (1/fs) holds a whole number of TimeSteps: the
  // SimulatorManager exchanges signals at steps and writes results at cycles.
  void CheckCycleAgainstTimeStep(const ast::Setting* time_step, const ast::Setting* fs) {
    double cycle = 1.0 / application_.fs;
    SourceSpan where = time_step ? time_step->span : (fs ? fs->span : application_.span);
    if (application_.time_step > cycle * (1 + 1e-9)) {
      auto builder = diagnostics_.Emit(where, DiagnosticId::TimeStepExceedsCycle, fmt::format("{}", application_.time_step),
                                       fmt::format("{}", cycle));
      if (fs && time_step) builder.Note(fs->span, DiagnosticId::NoteSetHere, "fs");
      return;
    }
    double steps = cycle / application_.time_step;
    if (std::fabs(steps - std::round(steps)) > 1e-6 * steps) {
      auto builder = diagnostics_.Emit(where, DiagnosticId::CycleNotMultipleOfTimeStep, fmt::format("{}", cycle),
                                       fmt::format("{}", application_.time_step));
      if (fs && time_step) builder.Note(fs->span, DiagnosticId::NoteSetHere, "fs");
    }
  }

  void ResolveIntegrator(const ast::Integrator& integrator) {
    const runtime::AlgorithmCatalogue& catalogue = runtime::AlgorithmCatalogue::Instance();
    const AlgorithmInfo* info = catalogue.Find(integrator.algorithm.text);
    if (!info) {
      diagnostics_.Emit(integrator.algorithm.span, DiagnosticId::UnknownIntegrator, integrator.algorithm.text,
                        SuggestionSuffix(integrator.algorithm.text, catalogue.Names()));
      return;
    }
    bool ode = info->kind == AlgorithmKind::Ode;
    std::optional<ir::IntegratorChoice>& slot = ode ? application_.ode_integrator : application_.dae_integrator;
    if (slot) {
      diagnostics_.Emit(integrator.algorithm.span, DiagnosticId::SecondIntegratorOfKind, ode ? "ODE" : "DAE",
                        info->name)
          .Note(slot->span, DiagnosticId::NoteFirstIntegrator, ode ? "ODE" : "DAE", slot->algorithm);
      return;
    }
    ir::IntegratorChoice choice;
    choice.algorithm = info->name;
    choice.span = integrator.algorithm.span;
    SeenSettings seen;
    for (const ast::Setting& property : integrator.properties) {
      if (!seen.FirstTime(property, diagnostics_) || !NoIndex(property)) continue;
      if (auto setting = ResolveProperty(*info, property)) choice.properties.push_back(*setting);
    }
    CheckStepBounds(choice);
    slot = std::move(choice);
  }

  // The algorithms that have property `id`, or that have properties at all when it is not one.
  static std::string AlgorithmsWith(std::optional<PropertyId> id) {
    std::vector<std::string> names;
    for (const AlgorithmInfo* info : runtime::AlgorithmCatalogue::Instance().All()) {
      if (id ? info->Accepts(*id) : !info->properties.empty()) names.push_back(info->name);
    }
    return id ? "it is a property of " + JoinNames(names) : "algorithms with properties: " + JoinNames(names);
  }

  std::optional<ir::PropertySetting> ResolveProperty(const AlgorithmInfo& info, const ast::Setting& property) {
    std::optional<PropertyId> id = runtime::FindProperty(property.name.text);
    if (!id || !info.Accepts(*id)) {
      std::vector<std::string> accepted;
      for (PropertyId known : info.properties) accepted.emplace_back(runtime::PropertyName(known));
      if (accepted.empty()) {
        diagnostics_.Emit(property.name.span, DiagnosticId::AlgorithmTakesNoProperties, info.name, property.name.text,
                          AlgorithmsWith(id));
        return std::nullopt;
      }
      auto builder = diagnostics_.Emit(property.name.span, DiagnosticId::PropertyNotAccepted, info.name,
                                       property.name.text, JoinNames(accepted));
      std::string suggestion = BestSuggestion(property.name.text, accepted);
      if (!suggestion.empty()) builder.Note(property.name.span, DiagnosticId::NoteDidYouMean, suggestion);
      return std::nullopt;
    }
    std::optional<double> value = PropertyValue(info, *id, property);
    if (!value) return std::nullopt;
    return ir::PropertySetting{std::string(runtime::PropertyName(*id)), *value, property.span};
  }

  std::optional<double> PropertyValue(const AlgorithmInfo& info, PropertyId id, const ast::Setting& property) {
    switch (id) {
      case PropertyId::RelativeTolerance:
      case PropertyId::AbsoluteTolerance: return PositiveNumberOf(property);
      case PropertyId::MinTimeStep:
      case PropertyId::MaxTimeStep: return PositiveNumberOf(property, /*zero_allowed=*/true);
      case PropertyId::MaxNumSteps: {
        auto steps = PositiveIntegerOf(property);
        return steps ? std::optional<double>(double(*steps)) : std::nullopt;
      }
      case PropertyId::MaxOrder: {
        auto order = PositiveIntegerOf(property);
        if (!order) return std::nullopt;
        if (*order > info.max_order) {
          diagnostics_.Emit(module_.expr(property.value).span, DiagnosticId::MaxOrderTooHigh, info.name, info.max_order,
                            *order);
          return std::nullopt;
        }
        return double(*order);
      }
      case PropertyId::StabilityLimitDetection: {
        auto word = WordOf(property, {"false", "true"}, DiagnosticId::SettingNeedsBoolean);
        return word ? std::optional<double>(double(*word)) : std::nullopt;
      }
    }
    return std::nullopt;
  }

  void CheckStepBounds(const ir::IntegratorChoice& choice) {
    const ir::PropertySetting* min_step = nullptr;
    const ir::PropertySetting* max_step = nullptr;
    for (const ir::PropertySetting& property : choice.properties) {
      if (property.name == "MinTimeStep") min_step = &property;
      if (property.name == "MaxTimeStep") max_step = &property;
    }
    if (min_step && max_step && min_step->value > 0 && max_step->value > 0 && min_step->value > max_step->value) {
      diagnostics_.Emit(min_step->span, DiagnosticId::MinStepAboveMaxStep, fmt::format("{}", min_step->value),
                        fmt::format("{}", max_step->value))
          .Note(max_step->span, DiagnosticId::NoteSetHere, "MaxTimeStep");
    }
    // Without MaxTimeStep, a step is at most what the manager allows (runtime::EffectiveMaxStep).
    const double manager_max_step = application_.adaptive_time_step ? 1.0 / application_.fs : application_.time_step;
    if (min_step && !max_step && min_step->value > manager_max_step) {
      diagnostics_.Emit(min_step->span, DiagnosticId::MinStepAboveManagerStep, fmt::format("{}", min_step->value),
                        application_.adaptive_time_step ? "1/fs" : "TimeStep", fmt::format("{}", manager_max_step));
    }
  }

  void ResolveComponent(const ast::Component& component) {
    auto [it, inserted] = component_index_.try_emplace(component.name.text,
                                                       static_cast<std::uint32_t>(application_.components.size()));
    if (!inserted) {
      diagnostics_.Emit(component.name.span, DiagnosticId::DuplicateComponent, component.name.text)
          .Note(ast_application_.components[component_ast_index_[it->second]].name.span,
                DiagnosticId::NoteFirstDefinition, component.name.text);
      return;
    }
    component_ast_index_.push_back(static_cast<std::uint32_t>(&component - ast_application_.components.data()));
    ir::Component resolved;
    resolved.name = component.name.text;
    resolved.span = component.name.span;
    auto model = model_index_.find(component.model.text);
    const ModelResolution* resolution = nullptr;
    if (model == model_index_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, index] : model_index_) names.push_back(name);
      diagnostics_.Emit(component.model.span, DiagnosticId::UnknownModel, component.model.text,
                        SuggestionSuffix(component.model.text, names));
    } else {
      resolved.model = model->second;
      resolution = &models_[model->second];
    }
    SeenSettings seen;
    for (const ast::Setting& setting : component.settings) {
      std::string_view index_text;
      if (module_.Has(setting.index)) index_text = diagnostics_.sources().Text(module_.expr(setting.index).span);
      if (!seen.FirstTime(setting, diagnostics_, index_text)) continue;
      if (setting.name.text == "SolverType") {
        if (!NoIndex(setting)) continue;
        auto word = WordOf(setting, {"Auto", "ODE", "DAE"}, DiagnosticId::InvalidSolverType);
        if (word) resolved.solver_type = static_cast<ir::SolverType>(*word), resolved.solver_type_span = setting.span;
        continue;
      }
      if (resolution) ResolveOverride(*resolution, setting, resolved);
    }
    application_.components.push_back(std::move(resolved));
  }

  void ResolveOverride(const ModelResolution& model, const ast::Setting& setting, ir::Component& component) {
    const Symbol* symbol = FindModelMember(model, setting.name, DiagnosticId::UnknownOverride, diagnostics_);
    if (!symbol) return;
    ast::DeclKind kind = symbol->kind;
    if (kind != ast::DeclKind::Parameter && kind != ast::DeclKind::State && kind != ast::DeclKind::Algebraic &&
        kind != ast::DeclKind::Input && kind != ast::DeclKind::Discrete) {
      diagnostics_.Emit(setting.name.span, DiagnosticId::OverrideNotAllowed, DeclKindName(kind), symbol->name(),
                        model.model.name)
          .Note(symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol->name());
      return;
    }
    auto range = ElementRange(*symbol, module_, setting.index, setting.span, /*whole_array_allowed=*/true, lowering_,
                              diagnostics_);
    std::optional<double> value = NumberOf(setting);
    if (!range || !value) return;
    if (!std::isfinite(*value)) {
      diagnostics_.Emit(module_.expr(setting.value).span, DiagnosticId::OverrideNotFinite, setting.name.text,
                        std::isnan(*value) ? std::string("NaN") : fmt::format("{}", *value));
      return;
    }
    for (std::int64_t element = range->first; element < range->second; ++element) {
      component.overrides.push_back({ElementName(*symbol, element), *value, setting.span});
    }
  }

  struct ResolvedEnd {
    ir::SignalEnd end;
    const Symbol* symbol;
    std::string text;  // "pend.theta" or "pend.T[3]"
  };

  std::optional<ResolvedEnd> ResolveEndpoint(const ast::Endpoint& endpoint) {
    auto component = component_index_.find(endpoint.component.text);
    if (component == component_index_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, index] : component_index_) names.push_back(name);
      diagnostics_.Emit(endpoint.component.span, DiagnosticId::UnknownComponent, endpoint.component.text,
                        SuggestionSuffix(endpoint.component.text, names));
      return std::nullopt;
    }
    const ir::Component& resolved = application_.components[component->second];
    auto model = model_index_.find(ast_application_.components[component_ast_index_[component->second]].model.text);
    if (model == model_index_.end()) return std::nullopt;  // its unknown model is reported
    const ModelResolution& resolution = models_[resolved.model];
    const Symbol* symbol = FindModelMember(resolution, endpoint.member, DiagnosticId::UnknownMember, diagnostics_);
    if (!symbol) return std::nullopt;
    auto range = ElementRange(*symbol, module_, endpoint.index, endpoint.span, /*whole_array_allowed=*/false, lowering_,
                              diagnostics_);
    if (!range) return std::nullopt;
    ir::SignalEnd end;
    end.component = component->second;
    end.kind = *VarKindOf(symbol->kind);
    end.index = symbol->first + static_cast<std::uint32_t>(range->first);
    return ResolvedEnd{end, symbol, resolved.name + "." + ElementName(*symbol, range->first)};
  }

  void ResolveConnect(const ast::Connect& connect) {
    std::optional<ResolvedEnd> from = ResolveEndpoint(connect.from);
    std::optional<ResolvedEnd> to = ResolveEndpoint(connect.to);
    if (!from || !to) return;
    if (!CheckConnectDirections({from->symbol, from->text, connect.from.span}, {to->symbol, to->text, connect.to.span},
                                diagnostics_)) {
      return;
    }
    auto [first, inserted] = input_sources_.try_emplace(to->text, connect.span);
    if (!inserted) {
      diagnostics_.Emit(connect.to.span, DiagnosticId::InputHasTwoSources, to->text)
          .Note(first->second, DiagnosticId::NoteFirstSource, to->text);
      return;
    }
    application_.connections.push_back({from->end, to->end, connect.span});
  }

  const ast::Module& module_;
  const ast::Application& ast_application_;
  const std::vector<ModelResolution>& models_;
  const std::unordered_map<std::string, std::uint32_t>& model_index_;
  DiagnosticEngine& diagnostics_;
  ir::ExprGraph scratch_;
  ExprLowering lowering_;
  ir::Application application_;
  std::unordered_map<std::string, std::uint32_t> component_index_;  // name -> resolved component
  std::vector<std::uint32_t> component_ast_index_;                  // resolved component -> AST component
  std::unordered_map<std::string, SourceSpan> input_sources_;       // "ctrl.measured" -> first connect
};

}  // namespace

ir::Application ResolveApplication(const ApplicationEntry& entry, const std::vector<ModelResolution>& models,
                                   const std::unordered_map<std::string, std::uint32_t>& model_index,
                                   GlobalScope& globals, DiagnosticEngine& diagnostics) {
  return ApplicationResolver(entry, models, model_index, globals, diagnostics).Resolve();
}

}  // namespace cdpm::sema
