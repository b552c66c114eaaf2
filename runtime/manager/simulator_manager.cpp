#include "runtime/manager/simulator_manager.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <new>
#include <optional>

#include <fmt/format.h>

#include "cdpm/check.h"
#include "runtime/integrators/linear_algebra_memory.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/manager/event_handler.h"
#include "runtime/manager/realtime_pacer.h"
#include "runtime/manager/state_selection.h"

namespace cdpm::runtime {

struct SimulatorManager::Component {
  ComponentSetup setup;
  const AlgorithmInfo* info = nullptr;
  std::unique_ptr<ModelInstance> instance;
  std::unique_ptr<IntegrationBase> integrator;
  std::unique_ptr<StateSelection> state_selection;  // null without state sets
  std::unique_ptr<EventHandler> events;             // null without events
  bool outputs_routed = false;  // its outputs feed a route, so they are needed every step
  bool outputs_current = false;
  ComponentStatistics statistics;
};

namespace {

double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string Prefixed(const std::string& component, const std::string& name) {
  return component.empty() ? name : component + "." + name;
}

std::size_t SlotSize(const CompiledModel& model, ValueOverride::Slot slot) {
  switch (slot) {
    case ValueOverride::Slot::Parameter: return model.parameter_count;
    case ValueOverride::Slot::Unknown: return model.unknown_count;
    case ValueOverride::Slot::Input: return model.input_count;
  }
  return 0;
}

}  // namespace

SimulatorManager::SimulatorManager() = default;
SimulatorManager::~SimulatorManager() = default;

MaybeRefusal SimulatorManager::Setup(const ManagerSettings& settings, std::vector<ComponentSetup> components,
                                     std::vector<Route> routes) {
  settings_ = settings;
  if (MaybeRefusal refusal = TimeGrid::Make(settings.timing, grid_)) return refusal;
  if (components.empty()) return Refusal{.kind = RefusalKind::NoComponents};
  for (ComponentSetup& setup : components) {
    if (MaybeRefusal refusal = AddComponent(std::move(setup))) return refusal;
  }
  for (const Route& route : routes) {
    if (MaybeRefusal refusal = AddRoute(route)) return refusal;
  }
  if (MaybeRefusal refusal = CheckMinTimeSteps()) return refusal;
  if (MaybeRefusal refusal = ChooseSplitter()) return refusal;
  BuildLayout();
  return {};
}

StepLimits SimulatorManager::Limits() const {
  StepLimits limits;
  limits.time_step = grid_.time_step();
  limits.manager_max_step = settings_.adaptive_time_step ? grid_.cycle_period() : grid_.time_step();
  return limits;
}

// A MinTimeStep above the largest step the algorithm may take cannot be met.
MaybeRefusal SimulatorManager::CheckMinTimeSteps() const {
  const StepLimits limits = Limits();
  for (const std::unique_ptr<Component>& component : components_) {
    const Properties& properties = component->setup.properties;
    const double max_step = EffectiveMaxStep(properties, limits);
    if (properties.min_time_step <= max_step) continue;
    Refusal refusal{.kind = RefusalKind::MinTimeStepAboveMaxTimeStep,
                    .object = component->info->name,
                    .value = properties.min_time_step,
                    .bound = max_step};
    if (properties.max_time_step <= 0) {
      refusal.kind = RefusalKind::MinTimeStepAboveSyncStep;
      refusal.folder = settings_.adaptive_time_step ? "1/fs" : "TimeStep";
    }
    return refusal;
  }
  return {};
}

// The component whose events split every component's sync step: one with a
// `when` that terminates (the last row is at its time), or with event rows
// any component with state events. Two cannot both split: the first to
// advance would already be past the other's event. Time events need no
// splitter: they are known before the step, so with event rows every
// component's step ends at every component's time events.
MaybeRefusal SimulatorManager::ChooseSplitter() {
  std::string why_first;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const CompiledModel& model = *components_[i]->setup.model;
    const bool terminates = std::any_of(model.when_clauses.begin(), model.when_clauses.end(),
                                        [](const WhenClause& clause) { return clause.terminates; });
    const bool state_events = std::any_of(model.crossings.begin(), model.crossings.end(),
                                          [](const ZeroCrossing& crossing) { return !crossing.time_event(); });
    if (settings_.event_rows && model.has_events()) split_for_event_rows_ = true;
    if (!terminates && !(settings_.event_rows && state_events)) continue;
    const std::string why = terminates ? "it has a `when` that terminates" : "--event-rows and it has state events";
    if (!splitter_) {
      splitter_ = i;
      why_first = why;
      continue;
    }
    return Refusal{.kind = RefusalKind::TwoComponentsSplitSteps,
                   .subject = components_[*splitter_]->setup.name,
                   .object = components_[i]->setup.name,
                   .folder = why_first,
                   .reason = why};
  }
  return {};
}

std::vector<std::string> SimulatorManager::StartNotes(const std::string& how_to_turn_adaptive_off) const {
  std::vector<ComponentSetup> setups;
  for (const std::unique_ptr<Component>& component : components_) setups.push_back(component->setup);
  return StartNotes(settings_, setups, !links_.empty(), how_to_turn_adaptive_off);
}

std::vector<std::string> SimulatorManager::StartNotes(const ManagerSettings& settings,
                                                      const std::vector<ComponentSetup>& components, bool routed,
                                                      const std::string& how_to_turn_adaptive_off) {
  std::vector<std::string> notes;
  TimeGrid grid;
  if (!settings.adaptive_time_step || TimeGrid::Make(settings.timing, grid)) return notes;
  const auto fixed_step = std::find_if(components.begin(), components.end(),
                                       [](const ComponentSetup& c) { return !c.algorithm->error_estimation; });
  if (fixed_step != components.end()) {
    const std::string who = fixed_step->name.empty() ? "the model" : "component '" + fixed_step->name + "'";
    notes.push_back("AdaptiveTimeStep has no effect: " + who + " uses " + fixed_step->algorithm->name +
                    ", a fixed-step algorithm, so every sync step stays one TimeStep; choose an adaptive "
                    "algorithm (such as DormandPrince or CvodeBDF) for steps that stretch");
    return notes;
  }
  if (routed) {
    notes.push_back(fmt::format(
        "AdaptiveTimeStep: routed signals are exchanged at the end of each stretched sync step (up to 1/fs = {:g} s) "
        "instead of every TimeStep = {:g} s, which can change how a closed loop behaves; {} to exchange them every "
        "TimeStep",
        grid.cycle_period(), grid.time_step(), how_to_turn_adaptive_off));
  }
  return notes;
}

MaybeRefusal SimulatorManager::AddComponent(ComponentSetup setup) {
  auto component = std::make_unique<Component>();
  const CompiledModel& model = *setup.model;
  const std::string who = setup.name.empty() ? "model '" + model.name + "'" : "component '" + setup.name + "'";
  CDPM_CHECK(setup.algorithm != nullptr, "a component is set up without an algorithm");
  component->info = setup.algorithm;
  const bool wants_dae = component->info->kind == AlgorithmKind::Dae;
  if (wants_dae != model.dae) {
    return Refusal{.kind = model.dae ? RefusalKind::DaeModelOdeAlgorithm : RefusalKind::OdeModelDaeAlgorithm,
                   .subject = who,
                   .object = component->info->name};
  }
  const bool sparse = component->info->sparse_linear_solver && UsesSparseLinearSolver(model);
  if (std::optional<std::string> error =
          CheckDenseMatrixMemory(*component->info, who, model.unknown_count, sparse, AvailableMemoryBytes())) {
    return Refusal{.kind = RefusalKind::DenseMatricesTooLarge, .subject = who, .reason = *error};
  }
  component->integrator = AlgorithmRegistry::Instance().Create(*component->info);
  if (component->integrator == nullptr) {
    return Refusal{.kind = RefusalKind::AlgorithmNotInBuild, .object = component->info->name};
  }
  component->instance = std::make_unique<ModelInstance>(model);
  ModelInstance& instance = *component->instance;
  std::vector<unsigned char> preset(model.parameter_count + model.unknown_count + model.input_count, 0);
  for (const ValueOverride& value : setup.overrides) {
    if (value.index >= SlotSize(model, value.slot)) return Refusal{.kind = RefusalKind::OverrideOutOfRange, .subject = who};
    switch (value.slot) {
      case ValueOverride::Slot::Parameter:
        instance.p[value.index] = value.value;
        preset[value.index] = 1;
        break;
      case ValueOverride::Slot::Unknown:
        instance.y[value.index] = value.value;
        preset[model.parameter_count + value.index] = 1;
        break;
      case ValueOverride::Slot::Input:
        instance.u[value.index] = value.value;
        preset[model.parameter_count + model.unknown_count + value.index] = 1;
        break;
    }
  }
  if (model.initialize != nullptr) {
    const int status = instance.Initialize(preset.data());
    if (status != kModelOk) {
      return Refusal{.kind = RefusalKind::StartValuesFailed, .subject = who, .reason = ModelStatusText(status)};
    }
  }
  if (!model.state_sets.empty()) {
    component->state_selection = std::make_unique<StateSelection>(model, setup.name.empty() ? "" : who);
  }
  if (model.has_events()) {
    const double largest_step =
        component->info->error_estimation ? EffectiveMaxStep(setup.properties, Limits()) : grid_.time_step();
    component->events = std::make_unique<EventHandler>(instance, who, largest_step);
  }
  component->statistics.name = setup.name;
  component->statistics.algorithm = component->info->name;
  component->statistics.state_sets = model.state_sets.size();
  component->statistics.has_events = model.has_events();
  component->setup = std::move(setup);
  components_.push_back(std::move(component));
  return {};
}

MaybeRefusal SimulatorManager::AddRoute(const Route& route) {
  if (route.from_component >= components_.size() || route.to_component >= components_.size()) {
    return Refusal{.kind = RefusalKind::RouteNamesNoComponent};
  }
  Component& from = *components_[route.from_component];
  Component& to = *components_[route.to_component];
  const double* source = SourceValue(from, route.source, route.from_index);
  if (source == nullptr || route.input >= to.setup.model->input_count) {
    return Refusal{.kind = RefusalKind::RouteOutOfRange, .subject = from.setup.name, .object = to.setup.name};
  }
  for (const Link& link : links_) {
    if (link.destination == &to.instance->u[route.input]) {
      return Refusal{.kind = RefusalKind::InputHasTwoSources,
                     .subject = Prefixed(to.setup.name, to.setup.model->input_names[route.input])};
    }
  }
  from.outputs_routed = from.outputs_routed || route.source == ResultColumn::Source::Output;
  links_.push_back({source, &to.instance->u[route.input], &to});
  return {};
}

const double* SimulatorManager::SourceValue(Component& component, ResultColumn::Source source, std::uint32_t index) {
  if (index >= component.setup.model->SourceCount(source)) return nullptr;
  ModelInstance& instance = *component.instance;
  switch (source) {
    case ResultColumn::Source::Output: return &instance.out[index];
    case ResultColumn::Source::Input: return &instance.u[index];
    case ResultColumn::Source::Unknown: return &instance.y[index];
  }
  return nullptr;
}

void SimulatorManager::BuildLayout() {
  for (std::size_t owner = 0; owner < components_.size(); ++owner) {
    const std::unique_ptr<Component>& component = components_[owner];
    const CompiledModel& model = *component->setup.model;
    for (const ResultColumn& column : model.columns) {
      column_owner_.push_back(owner);
      layout_.names.push_back(Prefixed(component->setup.name, column.name));
      ModelInstance& instance = *component->instance;
      switch (column.source) {
        case ResultColumn::Source::Output: layout_.values.push_back(&instance.out[column.index]); break;
        case ResultColumn::Source::Input: layout_.values.push_back(&instance.u[column.index]); break;
        case ResultColumn::Source::Unknown: layout_.values.push_back(&instance.y[column.index]); break;
      }
    }
  }
}

// Only algorithms that control their own error may stretch the sync step;
// with any fixed-step component the grid stays at TimeStep.
bool SimulatorManager::StretchesSyncSteps() const {
  if (!settings_.adaptive_time_step) return false;
  return std::all_of(components_.begin(), components_.end(),
                     [](const std::unique_ptr<Component>& c) { return c->info->error_estimation; });
}

bool SimulatorManager::StateSelectionAtStart(StartPhase phase, RunOutcome& outcome) {
  for (const std::unique_ptr<Component>& component : components_) {
    if (!component->state_selection) continue;
    StateSelection& selection = *component->state_selection;
    const Status status = phase == StartPhase::Choose
                              ? selection.Start(*component->instance, *component->info, 0.0)
                              : selection.CheckStarts(*component->instance, *component->info, 0.0);
    if (phase == StartPhase::Choose) component->outputs_current = false;
    if (!status.ok()) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = component->setup.name;
      outcome.failure = status.failure();
      return false;
    }
  }
  return true;
}

bool SimulatorManager::InitializeIntegrators(RunOutcome& outcome) {
  const StepLimits limits = Limits();
  for (const std::unique_ptr<Component>& component : components_) {
    Status status = Status::Ok();
    try {
      status = component->integrator->Initialize(*component->instance, 0.0, component->setup.properties, limits);
    } catch (const std::bad_alloc&) {
      status = OutOfMemory(*component->info, 0.0, "while setting up");
    }
    if (!status.ok()) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = component->setup.name;
      outcome.failure = status.failure();
      return false;
    }
  }
  return true;
}

// The component whose next step is shortest, so that a stretched sync step
// samples no component's inputs more coarsely than its own steps. A
// component without unknowns controls no error and leads only when all are so.
std::size_t SimulatorManager::ShortestStepper() const {
  std::optional<std::size_t> leader;
  double leader_step = 0;  // 0: not known
  for (std::size_t i = 0; i < components_.size(); ++i) {
    if (components_[i]->instance->size() == 0) continue;
    const double step = components_[i]->integrator->NextStepSize();
    const bool shorter = step > 0 && (leader_step == 0 || step < leader_step);
    if (!leader || shorter) {
      leader = i;
      leader_step = step;
    }
  }
  return leader.value_or(0);
}

bool SimulatorManager::StartEvents(RunOutcome& outcome) {
  for (const std::unique_ptr<Component>& component : components_) {
    if (!component->events) continue;
    component->outputs_current = false;
    const Status status = component->events->Start(0.0);
    if (!status.ok()) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = component->setup.name;
      outcome.failure = status.failure();
      return false;
    }
  }
  return true;
}

bool SimulatorManager::Step(std::size_t i, double from, double to, bool early, AdvanceReport& report,
                            RunOutcome& outcome) {
  Component& component = *components_[i];
  Status status = Status::Ok();
  try {
    status = component.integrator->Advance(to, early, report);
  } catch (const std::bad_alloc&) {
    status = OutOfMemory(*component.info, from, "while stepping");
  }
  component.statistics.steps += report.internal_steps;
  component.statistics.failures += report.rejected_steps;
  cycle_steps_[i] += report.internal_steps;
  component.outputs_current = false;
  if (status.ok() && (early || report.crossing_found) && (!(report.time_reached > from) || report.time_reached > to)) {
    status = Status::Fail({component.info->name, from, "the step did not advance within the sync step", ""});
  }
  if (!status.ok()) {
    ++component.statistics.failures;
    outcome.end = RunEnd::SolverFailed;
    outcome.failed_component = component.setup.name;
    outcome.failure = status.failure();
    return false;
  }
  if (!early && !report.crossing_found) report.time_reached = to;
  return true;
}

bool SimulatorManager::AdvanceToEvent(std::size_t i, double from, double to, bool early, double& reached,
                                      PendingEvent& pending, RunOutcome& outcome) {
  EventHandler& events = *components_[i]->events;
  pending = {};
  reached = from;
  const double due = events.next_time_event();
  if (due <= from + TimeEventSnap(from)) {
    pending.any = pending.time = true;
    return true;
  }
  // A time event ends the advance at its time, exactly; one within rounding of `to` is handled at `to`.
  const bool time_event_ahead = due <= to + TimeEventSnap(to);
  const double stop = time_event_ahead && due < to - TimeEventSnap(to) ? due : to;
  AdvanceReport report;
  if (!Step(i, from, stop, early, report, outcome)) return false;
  reached = report.time_reached;
  pending.time = time_event_ahead && reached == stop;
  if (report.crossing_found) {
    pending.crossed = std::move(report.crossed);
  } else if (Status status = events.Missed(reached, pending.crossed); !status.ok()) {
    outcome.end = RunEnd::SolverFailed;
    outcome.failed_component = components_[i]->setup.name;
    outcome.failure = status.failure();
    return false;
  }
  pending.any = pending.time || !pending.crossed.empty();
  return true;
}

bool SimulatorManager::HandleEvent(std::size_t i, double t, const PendingEvent& pending, RunOutcome& outcome) {
  Component& component = *components_[i];
  EventHandler& events = *component.events;
  component.outputs_current = false;
  Status status = events.Handle(t, pending.crossed, pending.time);
  component.statistics.state_events = events.state_events();
  component.statistics.time_events = events.time_events();
  component.statistics.event_iterations = events.iterations();
  if (status.ok() && !events.termination()) {
    try {
      status = component.integrator->Restart(t);
    } catch (const std::bad_alloc&) {
      status = OutOfMemory(*component.info, t, "while restarting after an event");
    }
  }
  if (!status.ok()) {
    outcome.end = RunEnd::SolverFailed;
    outcome.failed_component = component.setup.name;
    outcome.failure = status.failure();
    return false;
  }
  if (events.termination()) outcome.terminated = events.termination();
  return true;
}

bool SimulatorManager::AdvanceComponent(std::size_t i, double from, double to, bool early, double& reached,
                                        RunOutcome& outcome) {
  Component& component = *components_[i];
  if (!component.events) {
    AdvanceReport report;
    if (!Step(i, from, to, early, report, outcome)) return false;
    reached = report.time_reached;
    return true;
  }
  double now = from;
  for (;;) {
    PendingEvent pending;
    double stopped = now;
    if (!AdvanceToEvent(i, now, to, early, stopped, pending, outcome)) return false;
    const bool advanced = stopped > now;
    now = stopped;
    if (pending.any && !HandleEvent(i, now, pending, outcome)) return false;
    CDPM_CHECK(!outcome.terminated, "a component that terminates splits the sync step");
    if (now >= to || (early && advanced)) break;
  }
  reached = now;
  return true;
}

bool SimulatorManager::AdvanceSplit(double t, double target, bool may_stop_early, double& reached,
                                    RunOutcome& outcome) {
  // An event row shows the values before the event: none is needed where a row at that time already does.
  const auto event_row = [&](double time, bool before) {
    if (!settings_.event_rows || (before && last_row_time_ == time)) return true;
    return Record(time, outcome);
  };
  // With event rows, the components other than the splitter have time events
  // only (ChooseSplitter): they are met here, with rows, not inside their advance.
  const auto scheduled = [&](std::size_t i) {
    return settings_.event_rows && components_[i]->events && (!splitter_ || i != *splitter_);
  };
  const auto due_at = [&](double time) {
    std::vector<std::size_t> due;
    for (std::size_t i = 0; i < components_.size(); ++i) {
      if (scheduled(i) && components_[i]->events->next_time_event() <= time + TimeEventSnap(time)) due.push_back(i);
    }
    return due;
  };
  double now = t;
  for (;;) {
    std::vector<std::size_t> due = due_at(now);
    PendingEvent pending;
    bool advanced = false;
    if (due.empty()) {
      double stop = target;
      for (std::size_t i = 0; i < components_.size(); ++i) {
        if (scheduled(i)) stop = std::min(stop, components_[i]->events->next_time_event());
      }
      if (stop > target - TimeEventSnap(target)) stop = target;
      double stopped = stop;
      if (splitter_ && !AdvanceToEvent(*splitter_, now, stop, may_stop_early, stopped, pending, outcome)) return false;
      advanced = stopped > now;
      for (std::size_t i = 0; advanced && i < components_.size(); ++i) {
        if (splitter_ && i == *splitter_) continue;
        double unused = 0;
        AdvanceReport report;
        const bool ok = scheduled(i) ? Step(i, now, stopped, false, report, outcome)
                                     : AdvanceComponent(i, now, stopped, false, unused, outcome);
        if (!ok) return false;
      }
      now = stopped;
      due = due_at(now);
    }
    if (pending.any || !due.empty()) {
      if (!event_row(now, true)) return false;
      if (pending.any && !HandleEvent(*splitter_, now, pending, outcome)) return false;
      for (std::size_t i : due) {
        PendingEvent time_event;
        time_event.any = time_event.time = true;
        if (!HandleEvent(i, now, time_event, outcome)) return false;
      }
      if (!event_row(now, false)) return false;
      if (outcome.terminated) break;
    }
    if (now >= target || (may_stop_early && advanced)) break;
  }
  reached = now;
  return true;
}

bool SimulatorManager::AdvanceAll(double t, double target, bool may_stop_early, double& reached,
                                  RunOutcome& outcome) {
  if (splitter_ || split_for_event_rows_) return AdvanceSplit(t, target, may_stop_early, reached, outcome);
  // A stretched sync step ends where its leader's step ends; the others follow it there.
  const std::size_t leader = may_stop_early ? ShortestStepper() : 0;
  double sync_end = target;
  for (std::size_t n = 0; n < components_.size(); ++n) {
    // The leader first, then the others in declaration order.
    const std::size_t i = n == 0 ? leader : n - (n <= leader ? 1 : 0);
    const bool early = may_stop_early && n == 0;
    double component_reached = sync_end;
    if (!AdvanceComponent(i, t, sync_end, early, component_reached, outcome)) return false;
    if (early) sync_end = component_reached;
  }
  reached = sync_end;
  return true;
}

// The choice is reviewed on the outputs at t, which the row and the routes
// then use unless a switch changed them.
bool SimulatorManager::ReviewStateSelection(double t, RunOutcome& outcome) {
  for (const std::unique_ptr<Component>& component : components_) {
    if (!component->state_selection) continue;
    ModelInstance& instance = *component->instance;
    if (!component->outputs_current) {
      const int status = instance.UpdateOutputs(t);
      if (status != kModelOk) {
        outcome.end = RunEnd::SolverFailed;
        outcome.failed_component = component->setup.name;
        outcome.failure = {component->info->name, t, std::string("evaluating the outputs: ") + ModelStatusText(status), ""};
        return false;
      }
      component->outputs_current = true;
    }
    std::size_t switched_sets = 0;
    Status status = component->state_selection->Review(instance, *component->info, t, switched_sets);
    if (status.ok() && switched_sets > 0) {
      component->outputs_current = false;
      component->statistics.state_switches += switched_sets;
      try {
        status = component->integrator->Restart(t);
      } catch (const std::bad_alloc&) {
        status = OutOfMemory(*component->info, t, "while restarting");
      }
    }
    if (!status.ok()) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = component->setup.name;
      outcome.failure = status.failure();
      return false;
    }
  }
  return true;
}

bool SimulatorManager::UpdateOutputs(double t, bool for_row, RunOutcome& outcome) {
  for (const std::unique_ptr<Component>& component : components_) {
    if (component->outputs_current || component->setup.model->output_count == 0) continue;
    if (!for_row && !component->outputs_routed) continue;
    const int status = component->instance->UpdateOutputs(t);
    if (status != kModelOk) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = component->setup.name;
      // A failed loop is described as the integrators describe it; other statuses keep the short text.
      const bool loop = component->instance->loop_failure().has_value();
      outcome.failure = {component->info->name, t,
                         "evaluating the outputs: " +
                             (loop ? ModelStatusReason(status, *component->instance) : std::string(ModelStatusText(status))),
                         loop ? ModelStatusRemedy(status, *component->instance, "") : ""};
      return false;
    }
    component->outputs_current = true;
  }
  return true;
}

void SimulatorManager::Exchange() {
  for (const Link& link : links_) Deliver(*link.receiver, *link.destination, *link.source);
}

bool SimulatorManager::Deliver(Component& receiver, double& input, double value) {
  if (input == value) return false;
  input = value;
  receiver.outputs_current = false;
  receiver.integrator->InputsChanged();
  return true;
}

bool SimulatorManager::Record(double t, RunOutcome& outcome) {
  if (!UpdateOutputs(t, true, outcome)) return false;
  for (std::size_t i = 0; i < layout_.values.size(); ++i) {
    if (!std::isfinite(*layout_.values[i])) {
      outcome.end = RunEnd::SolverFailed;
      outcome.failed_component = components_[column_owner_[i]]->setup.name;
      outcome.failure = {components_[column_owner_[i]]->info->name, t, "'" + layout_.names[i] + "' is NaN or infinite",
                         "check the model's equations near this time"};
      return false;
    }
  }
  last_row_time_ = t;
  for (SimulationObserver* observer : observers_) {
    if (!observer->OnRow(t)) {
      outcome.end = RunEnd::OutputFailed;
      outcome.output_error = observer->error();
      return false;
    }
  }
  return true;
}

void SimulatorManager::EndCycle(std::size_t index, double end_time, double compute_seconds,
                                std::chrono::steady_clock::time_point wall_clock) {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    ComponentStatistics& s = components_[i]->statistics;
    const std::size_t steps = cycle_steps_[i];
    s.last_cycle_steps = steps;
    s.min_cycle_steps = index == 0 ? steps : std::min(s.min_cycle_steps, steps);
    s.max_cycle_steps = std::max(s.max_cycle_steps, steps);
  }
  statistics_.cycles = index + 1;
  statistics_.compute_seconds += compute_seconds;
  statistics_.last_cycle_seconds = compute_seconds;
  statistics_.max_cycle_seconds = std::max(statistics_.max_cycle_seconds, compute_seconds);
  const CycleReport report{index, end_time, cycle_steps_, compute_seconds, wall_clock};
  for (SimulationObserver* observer : observers_) observer->OnCycle(report);
  std::fill(cycle_steps_.begin(), cycle_steps_.end(), 0);
}

RunOutcome SimulatorManager::Run() {
  RunOutcome outcome;
  if (Prepare(outcome) && Begin(outcome)) AdvanceTo(grid_.stop_time(), outcome);
  return Finish(std::move(outcome));
}

bool SimulatorManager::Prepare(RunOutcome& outcome) {
  wall_start_ = std::chrono::steady_clock::now();
  cpu_start_ = ProcessCpuSeconds();
  cycle_steps_.assign(components_.size(), 0);
  statistics_.realtime = settings_.realtime;
  for (SimulationObserver* observer : observers_) observer->OnStart(layout_, grid_.stop_time());
  if (!StateSelectionAtStart(StartPhase::Choose, outcome)) return false;
  // Memories settle before any output is routed (a Step's output depends on
  // its own), then again in Begin once every input holds its routed start value.
  if (!StartEvents(outcome)) return false;
  if (!UpdateOutputs(0, true, outcome)) return false;
  Exchange();
  return true;
}

bool SimulatorManager::Begin(RunOutcome& outcome) {
  if (!StartEvents(outcome)) return false;
  if (!InitializeIntegrators(outcome)) return false;
  for (const std::unique_ptr<Component>& component : components_) component->outputs_current = false;
  if (!UpdateOutputs(0, true, outcome)) return false;
  if (!StateSelectionAtStart(StartPhase::CheckGivenStarts, outcome)) return false;
  Exchange();
  return true;
}

bool SimulatorManager::StartSteps(RunOutcome& outcome) {
  if (!Record(0, outcome)) return false;
  steps_started_ = true;
  stretch_ = StretchesSyncSteps();
  next_output_ = grid_.steps_per_output();
  next_cycle_ = grid_.steps_per_cycle();
  cycle_start_ = std::chrono::steady_clock::now();
  pacer_ = std::make_unique<RealtimePacer>(grid_.cycle_period(), settings_.interrupt_flag, settings_.interrupt_fd);
  return true;
}

bool SimulatorManager::Stopped(RunOutcome& outcome) const {
  outcome.time_reached = t_;
  return false;
}

bool SimulatorManager::finished() const { return terminated_ || (steps_started_ && k_ >= grid_.step_count()); }

bool SimulatorManager::AdvanceTo(double time, RunOutcome& outcome) {
  // Inputs set from outside reach this application's own routes before it advances.
  if (inputs_set_) {
    inputs_set_ = false;
    if (!UpdateOutputs(t_, false, outcome)) return Stopped(outcome);
    Exchange();
  }
  if (!steps_started_ && !StartSteps(outcome)) return Stopped(outcome);
  const std::int64_t last = grid_.step_count();
  const std::int64_t until =
      time >= grid_.stop_time() ? last : std::clamp<std::int64_t>(std::llround(time / grid_.time_step()), 0, last);
  while (k_ < until) {
    if (settings_.interrupt_flag != nullptr && *settings_.interrupt_flag != 0) {
      outcome.end = RunEnd::Interrupted;
      outcome.signal = *settings_.interrupt_flag;
      return Stopped(outcome);
    }
    const std::int64_t target_k = stretch_ ? std::min({next_output_, next_cycle_, until}) : k_ + 1;
    const double target = grid_.Time(target_k);
    double reached = target;
    if (!AdvanceAll(t_, target, stretch_, reached, outcome)) return Stopped(outcome);
    ++statistics_.sync_steps;
    if (outcome.terminated) {  // the last row, at the event
      t_ = reached;
      terminated_ = true;
      if (last_row_time_ != t_) Record(t_, outcome);
      return Stopped(outcome);
    }
    const bool on_grid = reached >= target;
    if (on_grid) k_ = target_k;
    t_ = on_grid ? target : reached;
    if (!ReviewStateSelection(t_, outcome)) return Stopped(outcome);
    if (!UpdateOutputs(t_, false, outcome)) return Stopped(outcome);
    // An event row after an event at this instant is this row already.
    if (on_grid && (k_ == next_output_ || k_ == last)) {
      if (last_row_time_ != t_ && !Record(t_, outcome)) return Stopped(outcome);
      next_output_ += grid_.steps_per_output();
    }
    Exchange();
    if (on_grid && (k_ == next_cycle_ || k_ == last)) {
      const auto now = std::chrono::steady_clock::now();
      EndCycle(cycle_index_++, t_, std::chrono::duration<double>(now - cycle_start_).count(), now);
      next_cycle_ += grid_.steps_per_cycle();
      cycle_start_ = now;
      if (settings_.realtime) {
        if (!pacer_->WaitForCycleEnd()) ++statistics_.not_realtime_cycles;
        cycle_start_ = std::chrono::steady_clock::now();
      }
    }
  }
  outcome.time_reached = t_;
  return true;
}

const double* SimulatorManager::RoutedSource(std::size_t component, ResultColumn::Source source, std::uint32_t index) {
  if (component >= components_.size()) return nullptr;
  Component& from = *components_[component];
  const double* value = SourceValue(from, source, index);
  if (value != nullptr && source == ResultColumn::Source::Output) from.outputs_routed = true;
  return value;
}

void SimulatorManager::SetInput(std::size_t component, std::uint32_t input, double value) {
  Component& to = *components_[component];
  CDPM_CHECK(input < to.setup.model->input_count, "an input set from outside is out of range");
  if (Deliver(to, to.instance->u[input], value)) inputs_set_ = true;
}

std::vector<std::string> SimulatorManager::ColumnNames(const std::vector<ComponentSetup>& components) {
  std::vector<std::string> names;
  for (const ComponentSetup& component : components) {
    for (const ResultColumn& column : component.model->columns) names.push_back(Prefixed(component.name, column.name));
  }
  return names;
}

RunOutcome SimulatorManager::Finish(RunOutcome outcome) {
  // A run that wrote its first row is measured; one that failed before keeps no times.
  if (steps_started_) {
    statistics_.terminated = outcome.terminated;
    statistics_.simulated_seconds = t_;
    statistics_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    statistics_.cpu_seconds = ProcessCpuSeconds() - cpu_start_;
  }
  if (outcome.end == RunEnd::SolverFailed && outcome.time_reached < outcome.failure.time) {
    outcome.time_reached = outcome.failure.time;
  }
  statistics_.components.clear();
  for (const std::unique_ptr<Component>& component : components_) {
    ComponentStatistics s = component->statistics;
    s.rhs_evaluations = component->instance->counts().rhs;
    s.jacobian_evaluations = component->instance->counts().jacobian;
    statistics_.components.push_back(std::move(s));
  }
  for (SimulationObserver* observer : observers_) {
    if (!observer->OnEnd(outcome) && outcome.end == RunEnd::Completed) {
      outcome.end = RunEnd::OutputFailed;
      outcome.output_error = observer->error();
    }
  }
  return outcome;
}

}  // namespace cdpm::runtime
