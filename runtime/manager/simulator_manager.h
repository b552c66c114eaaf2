#pragma once

// CDPSim's SimulatorManager: advances every component over the TimeStep grid,
// each with its own integrator, exchanges routed signals at every sync step,
// groups steps into cycles of 1/fs (paced to the wall clock in real time), and
// hands results to observers.
//
// One sync step, from t_k to t_k+1 (Jacobi order, see docs/output.md):
//   1. every component advances over the step, in declaration order, with its
//      inputs held at the values routed at t_k;
//   2. outputs are evaluated at t_k+1 (with those held inputs);
//   3. at an output instant, observers receive a row;
//   4. routes copy every source's value at t_k+1 to its destination input,
//      all reading values published in 2, so no component sees another's
//      newer value within a step.
// A component with state sets (dynamic state selection, state_selection.h)
// chooses its states before its integrator starts, and reviews the choice
// after 1; when it switches, its integrator restarts at t_k+1.
//
// A component with events (event_handler.h) advances in 1 to the end of the
// step or to its next time event, whichever comes first; where its
// integrator stops at a crossing, or reaches a time event, or where a
// relation is found changed after an advance (an algorithm that does not
// watch crossings: late by at most that advance), the event is handled and
// the integrator restarts there, and the component continues to the end of
// the step. Its inputs stay held and routes are still exchanged only in 4.
// A component that can split the step (one with a `when` that terminates,
// or any component with events when event rows are wanted) advances first
// (and leads a stretched step): at each of its events the others advance to
// the event's time, so that an event row or the last row shows every
// component at that time. An application may have one such component.

#include <chrono>
#include <csignal>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/manager/observer.h"
#include "runtime/manager/realtime_pacer.h"
#include "runtime/manager/run_statistics.h"
#include "runtime/manager/time_grid.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::runtime {

struct ManagerSettings {
  TimingSettings timing;
  bool adaptive_time_step = false;  // sync steps may stretch up to 1/fs
  bool realtime = false;            // pace cycles to the wall clock
  // Set asynchronously to the signal's number (SIGINT, SIGTERM, ...); checked
  // once per sync step.
  const volatile std::sig_atomic_t* interrupt_flag = nullptr;
  // Readable once the flag is set (a self-pipe), so that a real-time sleep wakes at once; -1: none.
  int interrupt_fd = -1;
  // A row just before and one just after each event, at its time (`--event-rows`).
  bool event_rows = false;
};

// A parameter, start value or input default set before the run.
struct ValueOverride {
  enum class Slot : std::uint8_t { Parameter, Unknown, Input } slot = Slot::Parameter;
  std::size_t index = 0;
  double value = 0;
};

struct ComponentSetup {
  std::string name;  // prefixes the result columns ("pend.theta"); empty: no prefix
  std::shared_ptr<const CompiledModel> model;
  const AlgorithmInfo* algorithm = nullptr;  // an entry of AlgorithmCatalogue::Instance()
  Properties properties;
  std::vector<ValueOverride> overrides;
};

// Copies a component's unknown, output or discrete (Source::Input) to another component's input.
struct Route {
  std::size_t from_component = 0;
  ResultColumn::Source source = ResultColumn::Source::Output;
  std::uint32_t from_index = 0;
  std::size_t to_component = 0;
  std::uint32_t input = 0;
};

class SimulatorManager {
 public:
  SimulatorManager();
  ~SimulatorManager();
  SimulatorManager(const SimulatorManager&) = delete;
  SimulatorManager& operator=(const SimulatorManager&) = delete;

  // Checks the settings, creates the components and their integrators and
  // evaluates start values. Returns the refusal that prevents the run.
  MaybeRefusal Setup(const ManagerSettings& settings, std::vector<ComponentSetup> components,
                     std::vector<Route> routes);

  // What the user should know before the run starts: AdaptiveTimeStep that
  // has no effect, or that exchanges routed signals less often than every
  // TimeStep (`how_to_turn_adaptive_off` completes that note). After Setup.
  std::vector<std::string> StartNotes(const std::string& how_to_turn_adaptive_off) const;
  // The same notes before Setup, from what Setup would be given (`routed`:
  // there are routes), for an application run by a SystemRunner on any rank.
  static std::vector<std::string> StartNotes(const ManagerSettings& settings,
                                             const std::vector<ComponentSetup>& components, bool routed,
                                             const std::string& how_to_turn_adaptive_off);

  void AddObserver(SimulationObserver& observer) { observers_.push_back(&observer); }

  // Prepare, Begin, AdvanceTo(StopTime), Finish.
  RunOutcome Run();

  // Stepping, for a system of applications (runtime/system/system_runner.h),
  // which sets inputs from other applications after Prepare, after Begin and
  // after each AdvanceTo. False when the run ended (the outcome says why).
  // The start up to the first exchange of routed signals.
  bool Prepare(RunOutcome& outcome);
  // The integrators' start, with the inputs set since Prepare.
  bool Begin(RunOutcome& outcome);
  // Sync steps until `time`, a grid instant or StopTime, with the inputs set
  // since the last call held; the first call writes the row at 0 first.
  // False when the run stopped before `time`: a failure, an interrupt, an
  // observer's refusal or a `when` that terminated.
  bool AdvanceTo(double time, RunOutcome& outcome);
  bool finished() const;  // StopTime reached, or a `when` terminated the run
  // The statistics completed and the observers told; the last call.
  RunOutcome Finish(RunOutcome outcome);

  // Where a component's unknown, output or discrete (Source::Input) lives,
  // for a route out of the application; its outputs are then kept current at
  // every sync step. Nullptr when out of range.
  const double* RoutedSource(std::size_t component, ResultColumn::Source source, std::uint32_t index);
  // A component's input, set from outside between the stepping calls.
  void SetInput(std::size_t component, std::uint32_t input, double value);

  // The result columns that Setup gives `components` (layout().names), for a
  // process that shows the results of an application it does not run.
  static std::vector<std::string> ColumnNames(const std::vector<ComponentSetup>& components);

  const TimeGrid& grid() const { return grid_; }
  const ResultLayout& layout() const { return layout_; }
  const RunStatistics& statistics() const { return statistics_; }

 private:
  struct Component;
  struct Link {
    const double* source;
    double* destination;
    Component* receiver;
  };

  MaybeRefusal AddComponent(ComponentSetup setup);
  MaybeRefusal AddRoute(const Route& route);
  void BuildLayout();
  bool StretchesSyncSteps() const;
  StepLimits Limits() const;
  MaybeRefusal CheckMinTimeSteps() const;
  MaybeRefusal ChooseSplitter();
  // Before the integrators start, each state set's choice; once the start is
  // consistent, the check that the start values the user gave are kept.
  enum class StartPhase : bool { Choose, CheckGivenStarts };
  bool StateSelectionAtStart(StartPhase phase, RunOutcome& outcome);
  bool InitializeIntegrators(RunOutcome& outcome);
  bool ReviewStateSelection(double t, RunOutcome& outcome);
  std::size_t ShortestStepper() const;
  bool StartEvents(RunOutcome& outcome);
  bool AdvanceAll(double t, double target, bool may_stop_early, double& reached, RunOutcome& outcome);
  // Events found by an advance and not yet handled.
  struct PendingEvent {
    bool any = false;
    bool time = false;                   // a time event is due
    std::vector<std::uint32_t> crossed;  // state crossings
  };
  // One Advance of component i from `from` towards `to`, counted in its statistics.
  bool Step(std::size_t i, double from, double to, bool early, AdvanceReport& report, RunOutcome& outcome);
  // Component i over [from, to], handling its events on the way.
  bool AdvanceComponent(std::size_t i, double from, double to, bool early, double& reached, RunOutcome& outcome);
  // Component i (with events) from `from` to `to` or to its first event, which it leaves pending.
  bool AdvanceToEvent(std::size_t i, double from, double to, bool early, double& reached, PendingEvent& pending,
                      RunOutcome& outcome);
  bool HandleEvent(std::size_t i, double t, const PendingEvent& pending, RunOutcome& outcome);
  // A sync step led by the component that splits steps (see the top of this file).
  bool AdvanceSplit(double t, double target, bool may_stop_early, double& reached, RunOutcome& outcome);
  bool UpdateOutputs(double t, bool for_row, RunOutcome& outcome);
  void Exchange();
  // Sets a receiver's input to `value`; when that changes it, the receiver's
  // outputs are stale and its integrator is told. True when it changed.
  static bool Deliver(Component& receiver, double& input, double value);
  // Where `component`'s value of `source` number `index` lives; nullptr when out of range.
  static const double* SourceValue(Component& component, ResultColumn::Source source, std::uint32_t index);
  bool Record(double t, RunOutcome& outcome);
  // The first AdvanceTo: the row at 0, and the sync steps' counters.
  bool StartSteps(RunOutcome& outcome);
  // Where the stepping ended early: the outcome's time is the last instant reached.
  bool Stopped(RunOutcome& outcome) const;
  void EndCycle(std::size_t index, double end_time, double compute_seconds,
                std::chrono::steady_clock::time_point wall_clock);

  ManagerSettings settings_;
  TimeGrid grid_;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<Link> links_;
  std::vector<SimulationObserver*> observers_;
  ResultLayout layout_;
  std::vector<std::size_t> column_owner_;  // the component of each result column
  RunStatistics statistics_;
  std::vector<std::size_t> cycle_steps_;
  std::optional<std::size_t> splitter_;  // the component that splits sync steps at its events
  bool split_for_event_rows_ = false;    // --event-rows and some component has events
  double last_row_time_ = std::numeric_limits<double>::quiet_NaN();  // the time of the last row written

  // The stepping's place between calls (Prepare ... Finish).
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_ = 0;
  bool steps_started_ = false;  // the row at 0 is written
  bool inputs_set_ = false;     // SetInput changed an input since the last exchange
  bool terminated_ = false;
  bool stretch_ = false;
  std::int64_t k_ = 0;  // the grid instant reached
  std::int64_t next_output_ = 0;
  std::int64_t next_cycle_ = 0;
  std::size_t cycle_index_ = 0;
  double t_ = 0;
  std::chrono::steady_clock::time_point cycle_start_;
  std::unique_ptr<RealtimePacer> pacer_;
};

}  // namespace cdpm::runtime
