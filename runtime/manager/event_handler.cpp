#include "runtime/manager/event_handler.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string Quoted(const std::string& text) { return "`" + text + "`"; }

}  // namespace

double TimeEventSnap(double t) { return kTimeEventSnap * std::max(1.0, std::abs(t)); }

EventHandler::EventHandler(ModelInstance& instance, std::string who, double largest_step)
    : instance_(instance),
      model_(instance.model()),
      who_(std::move(who)),
      largest_step_(largest_step),
      condition_before_(model_.when_clauses.size(), 0),
      firings_(model_.when_clauses.size()),
      crossings_(model_.crossings.size()) {}

Status EventHandler::Fail(double t, std::string reason, std::string remedy) const {
  return Status::Fail({who_, t, std::move(reason), std::move(remedy)});
}

std::string EventHandler::Describe(std::size_t when) const {
  const WhenClause& clause = model_.when_clauses[when];
  return clause.location.empty() ? Quoted(clause.text) : Quoted(clause.text) + " at " + clause.location;
}

Status EventHandler::Evaluate(double t) {
  const int status = instance_.UpdateOutputs(t);
  if (status == kModelOk) return Status::Ok();
  const bool loop = instance_.loop_failure().has_value();
  return Fail(t,
              "evaluating the outputs at an event: " +
                  (loop ? ModelStatusReason(status, instance_) : std::string(ModelStatusText(status))),
              loop ? ModelStatusRemedy(status, instance_, "") : "");
}

bool EventHandler::Memory(std::size_t crossing) const {
  return instance_.u[model_.crossings[crossing].memory_input] != 0;
}

void EventHandler::SetMemory(std::size_t crossing, bool truth) {
  instance_.u[model_.crossings[crossing].memory_input] = truth ? 1 : 0;
}

bool EventHandler::LiveTruth(std::size_t crossing, double t) const {
  const ZeroCrossing& c = model_.crossings[crossing];
  const double value = instance_.out[c.function_output];
  const double g = c.time_event() ? c.time_sign * (t - value) : value;
  return c.strict ? g > 0 : g >= 0;
}

bool EventHandler::TruthAt(std::size_t crossing, double t) const {
  const ZeroCrossing& c = model_.crossings[crossing];
  if (c.time_event() && std::abs(t - instance_.out[c.function_output]) <= TimeEventSnap(t)) return c.time_sign > 0;
  return LiveTruth(crossing, t);
}

bool EventHandler::Condition(std::size_t when) const {
  return instance_.out[model_.when_clauses[when].condition_output] > 0.5;
}

// A time relation changes only at its threshold T, to the truth it has
// after T; one whose memory already differs from that is due now.
void EventHandler::ScheduleTimeEvents(double t) {
  next_time_event_ = kInfinity;
  for (std::size_t i = 0; i < model_.crossings.size(); ++i) {
    const ZeroCrossing& c = model_.crossings[i];
    if (!c.time_event()) continue;
    const double threshold = instance_.out[c.function_output];
    if (std::isnan(threshold) || Memory(i) == (c.time_sign > 0)) continue;
    next_time_event_ = std::min(next_time_event_, std::max(threshold, t));
  }
}

Status EventHandler::Start(double t0) {
  for (int pass = 0;; ++pass) {
    if (Status status = Evaluate(t0); !status.ok()) return status;
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < model_.crossings.size(); ++i) {
      const bool truth = LiveTruth(i, t0);
      if (truth == Memory(i)) continue;
      SetMemory(i, truth);
      changed.push_back(i);
    }
    if (changed.empty()) break;
    if (pass + 1 == kMaxEventIterations) {
      const ZeroCrossing& c = model_.crossings[changed.front()];
      return Fail(t0,
                  fmt::format("the relations do not settle at the start: {}{} still changes after {} evaluations",
                              Quoted(c.text), c.location.empty() ? "" : " at " + c.location, kMaxEventIterations),
                  "make the relation's operands independent of its own truth value at the start");
    }
  }
  for (std::size_t w = 0; w < model_.when_clauses.size(); ++w) condition_before_[w] = Condition(w);
  ScheduleTimeEvents(t0);
  return Status::Ok();
}

Status EventHandler::Missed(double t, std::vector<std::uint32_t>& crossed) {
  crossed.clear();
  if (Status status = Evaluate(t); !status.ok()) return status;
  for (std::uint32_t i = 0; i < model_.crossings.size(); ++i) {
    if (!model_.crossings[i].time_event() && LiveTruth(i, t) != Memory(i)) crossed.push_back(i);
  }
  return Status::Ok();
}

Status EventHandler::Handle(double t, const std::vector<std::uint32_t>& crossed, bool time_event) {
  if (time_event) ++time_events_;
  if (!crossed.empty()) ++state_events_;
  if (Status status = Evaluate(t); !status.ok()) return status;
  // A crossed relation keeps its new truth while its function keeps the
  // value it had at t (near zero, where its live sign is not to be trusted).
  std::vector<double> function_at_event(model_.crossings.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::uint32_t i : crossed) {
    if (Status status = CheckChattering(t, i); !status.ok()) return status;
    function_at_event[i] = instance_.out[model_.crossings[i].function_output];
    SetMemory(i, !Memory(i));
  }
  std::vector<std::size_t> fired;
  for (int pass = 0; pass < kMaxEventIterations; ++pass) {
    ++iterations_;
    if (Status status = Evaluate(t); !status.ok()) return status;
    bool changed = false;
    for (std::size_t i = 0; i < model_.crossings.size(); ++i) {
      if (instance_.out[model_.crossings[i].function_output] == function_at_event[i]) continue;
      const bool truth = TruthAt(i, t);
      if (truth == Memory(i)) continue;
      SetMemory(i, truth);
      changed = true;
    }
    if (changed) continue;  // every condition reads settled relations
    fired.clear();
    for (std::size_t w = 0; w < model_.when_clauses.size(); ++w) {
      const bool now = Condition(w);
      if (now && !condition_before_[w]) fired.push_back(w);
      condition_before_[w] = now;
    }
    if (fired.empty()) {
      ScheduleTimeEvents(t);
      return Status::Ok();
    }
    if (Status status = Fire(t, fired); !status.ok()) return status;
    if (termination_) return Evaluate(t);
  }
  std::string names;
  for (std::size_t w : fired) names += (names.empty() ? "" : ", ") + Describe(w);
  return Fail(t,
              fmt::format("chattering: {} keeps firing at one instant ({} event iterations without a settled state)",
                          names, kMaxEventIterations),
              "make the actions leave the conditions that fired them false (for example with hysteresis: switch "
              "on above one threshold and off below a lower one)");
}

Status EventHandler::Fire(double t, const std::vector<std::size_t>& fired) {
  struct Change {
    WhenAction::Kind kind;
    std::uint32_t target;
    double value;
    std::size_t when;
  };
  std::vector<Change> changes;
  const WhenClause* terminating = nullptr;
  for (std::size_t w : fired) {
    if (Status status = CheckZeno(t, w); !status.ok()) return status;
    const WhenClause& clause = model_.when_clauses[w];
    for (const WhenAction& action : clause.actions) {
      const double value = instance_.out[action.value_output];
      if (!std::isfinite(value)) {
        return Fail(t, fmt::format("the new value of '{}' in {} is {}", action.target_name, Describe(w),
                                   std::isnan(value) ? "NaN" : "infinite"),
                    "check that expression's values just before the event");
      }
      for (const Change& other : changes) {
        if (other.kind != action.kind || other.target != action.target) continue;
        return Fail(t,
                    fmt::format("'{}' is set by {} and by {}, which fire together", action.target_name,
                                Describe(other.when), Describe(w)),
                    "set it in one `when` block, or make the conditions exclude each other");
      }
      changes.push_back({action.kind, action.target, value, w});
    }
    if (clause.terminates && terminating == nullptr) terminating = &clause;
  }
  for (const Change& change : changes) {
    (change.kind == WhenAction::Kind::Reinit ? instance_.y : instance_.u)[change.target] = change.value;
  }
  if (terminating != nullptr) {
    termination_ = Termination{t, who_, terminating->text, terminating->location, terminating->terminate_reason};
  }
  return Status::Ok();
}

Status EventHandler::CheckZeno(double t, std::size_t when) {
  Firings& f = firings_[when];
  if (!std::isnan(f.last)) {
    const double interval = t - f.last;
    const double ratio = interval / f.interval;
    f.shrinking = interval < f.interval ? f.shrinking + 1 : 0;
    f.interval = interval;
    const double short_interval = std::max(kZenoInterval * std::max(1.0, std::abs(t)), kZenoSteps * largest_step_);
    if (f.shrinking >= kZenoFirings && interval < short_interval) {
      // Intervals shrinking by `ratio` each time add up to interval * ratio / (1 - ratio) more.
      return Fail(t,
                  fmt::format("events accumulate (Zeno behaviour): {} fired {} times in a row, each sooner after the "
                              "previous, the last {:.3g} s apart; they would accumulate near t = {:.10g}",
                              Describe(when), f.shrinking + 1, interval, t + interval * ratio / (1 - ratio)),
                  "end the run before it, such as with `terminate(\"at rest\")` in a `when` on a small speed, or "
                  "change the model there (a minimum time between events, hysteresis, or a state that stays at rest)");
    }
  }
  f.last = t;
  return Status::Ok();
}

Status EventHandler::CheckChattering(double t, std::uint32_t crossing) {
  Crossings& c = crossings_[crossing];
  const bool rapid = !std::isnan(c.last) && t - c.last < kChatterInterval * std::max(1.0, std::abs(t));
  c.rapid = rapid ? c.rapid + 1 : 0;
  c.last = t;
  if (c.rapid < kChatterCrossings) return Status::Ok();
  const ZeroCrossing& relation = model_.crossings[crossing];
  return Fail(t,
              fmt::format("chattering: the relation {}{} changed {} times in a row, each within {:.3g} s of the "
                          "previous: the solution slides along its switch (a sliding mode), which events cannot follow",
                          Quoted(relation.text), relation.location.empty() ? "" : " at " + relation.location,
                          c.rapid + 1, kChatterInterval * std::max(1.0, std::abs(t))),
              "switch at two thresholds (hysteresis, as examples/events/relay_hysteresis.cdpm does), or write "
              "noEvent(...) around the relation to let the solver step across the switch without events");
}

}  // namespace cdpm::runtime
