#pragma once

// The events of one component (CompiledModel::crossings, when_clauses): the
// memories of its relations, the `when` conditions as they were before each
// event, and what an event does (docs/output.md "Events").
//
// At the start every memory takes its relation's live truth (re-evaluated
// until none changes) and each condition is recorded: a condition true at
// the start does not fire. At an event at t (a located or missed state
// crossing, or a time event) the crossed relations take their new truth, the
// others their truth at t (a time relation its right limit), then, until
// nothing changes (event iteration):
//   - the outputs are evaluated; a relation whose truth changed takes it and
//     the outputs are evaluated again before any condition is read;
//   - every `when` whose condition went false -> true fires; the values of
//     all fired actions are computed before any is applied, then applied
//     together (reinit -> y, assignment -> u);
//   - a fired block that terminates ends the run after its actions.
// Limits that end a run with a failure naming the `when` and the time:
//   kMaxEventIterations passes at one instant (chattering), two fired blocks
//   setting one variable, a non-finite action value, and Zeno behaviour: a
//   `when` that fires kZenoFirings times in a row, each time sooner after its
//   previous firing, the last interval below kZenoInterval * max(1, |t|) or
//   below kZenoSteps of the largest step the component's algorithm may take
//   (an algorithm that compares signs at the ends of its steps cannot see a
//   relation that changes and changes back within one step: a bouncing
//   ball's flight shorter than a step would fall through the floor); and a
//   relation that crosses kChatterCrossings times in a row, each within
//   kChatterInterval * max(1, |t|) of its previous crossing: the solution
//   slides along the relation's switching surface (a relay without
//   hysteresis), which events cannot follow, since each only advances time
//   by the locator's tolerance.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/manager/run_statistics.h"
#include "runtime/model/model_instance.h"

namespace cdpm::runtime {

inline constexpr int kMaxEventIterations = 100;
inline constexpr int kZenoFirings = 10;
inline constexpr double kZenoInterval = 1e-4;
inline constexpr double kZenoSteps = 2;
inline constexpr int kChatterCrossings = 50;
inline constexpr double kChatterInterval = 1e-9;
// A time event this close (relative, times max(1, |t|)) to the end of an
// advance is handled at that end, so that a threshold that is a sync instant
// up to rounding (0.30000000000000004) leaves no sliver of a step.
inline constexpr double kTimeEventSnap = 1e-14;

double TimeEventSnap(double t);

class EventHandler {
 public:
  // `who` names the component in failures ("model 'Ball'", "component 'ball'");
  // `largest_step` is the longest step its algorithm may take.
  EventHandler(ModelInstance& instance, std::string who, double largest_step);

  // Before the integrator starts, after the instance's start values.
  Status Start(double t0);

  // When the next time event is due (its threshold, or now for one missed),
  // +infinity for none. Valid from Start on, updated by every Handle.
  double next_time_event() const { return next_time_event_; }

  // After an advance to `t` that located no crossing: evaluates the outputs
  // and lists the state relations whose live truth differs from their memory
  // (an algorithm that does not watch, or a crossing it did not see).
  Status Missed(double t, std::vector<std::uint32_t>& crossed);

  // Handles an event at t: state relations `crossed` (indices into
  // CompiledModel::crossings) take their new truth; with `time_event`, the
  // time relations due at t theirs. The outputs are current at the end.
  Status Handle(double t, const std::vector<std::uint32_t>& crossed, bool time_event);

  // Set once a fired block terminated the run.
  const std::optional<Termination>& termination() const { return termination_; }

  std::size_t state_events() const { return state_events_; }
  std::size_t time_events() const { return time_events_; }
  std::size_t iterations() const { return iterations_; }

 private:
  struct Firings {  // for the Zeno rule
    double last = std::numeric_limits<double>::quiet_NaN();
    double interval = std::numeric_limits<double>::infinity();
    int shrinking = 0;  // consecutive firings, each sooner after the previous than the one before
  };

  Status Evaluate(double t);
  bool Memory(std::size_t crossing) const;
  void SetMemory(std::size_t crossing, bool truth);
  bool LiveTruth(std::size_t crossing, double t) const;
  bool TruthAt(std::size_t crossing, double t) const;  // a time relation: its right limit at t
  bool Condition(std::size_t when) const;
  Status Fire(double t, const std::vector<std::size_t>& fired);
  Status CheckZeno(double t, std::size_t when);
  Status CheckChattering(double t, std::uint32_t crossing);
  void ScheduleTimeEvents(double t);
  Status Fail(double t, std::string reason, std::string remedy) const;
  std::string Describe(std::size_t when) const;

  ModelInstance& instance_;
  const CompiledModel& model_;
  std::string who_;
  double largest_step_;
  std::vector<unsigned char> condition_before_;  // each when's condition before the current instant
  std::vector<Firings> firings_;
  struct Crossings {  // for the chattering rule
    double last = std::numeric_limits<double>::quiet_NaN();
    int rapid = 0;  // consecutive crossings, each within kChatterInterval of the previous
  };
  std::vector<Crossings> crossings_;
  double next_time_event_ = std::numeric_limits<double>::infinity();
  std::optional<Termination> termination_;
  std::size_t state_events_ = 0;
  std::size_t time_events_ = 0;
  std::size_t iterations_ = 0;
};

}  // namespace cdpm::runtime
