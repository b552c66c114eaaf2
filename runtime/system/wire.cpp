#include "runtime/system/wire.h"

#include <cstring>

#include "cdpm/check.h"

namespace cdpm::runtime::wire {

void Writer::Raw(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
void Writer::Number(double value) { Raw(&value, sizeof value); }
void Writer::Count(std::uint64_t value) { Raw(&value, sizeof value); }
void Writer::Text(std::string_view text) {
  Count(text.size());
  Raw(text.data(), text.size());
}

void Writer::Outcome(const RunOutcome& outcome) {
  CDPM_CHECK(!outcome.terminated, "a system member that terminates is refused at Setup");
  Count(static_cast<std::uint64_t>(outcome.end));
  Number(outcome.time_reached);
  Text(outcome.failure.algorithm);
  Number(outcome.failure.time);
  Text(outcome.failure.reason);
  Text(outcome.failure.remedy);
  Count(static_cast<std::uint64_t>(outcome.failure.kind));
  Text(outcome.failed_component);
  Text(outcome.output_error);
  Count(static_cast<std::uint64_t>(outcome.signal));
}

void Writer::Statistics(const RunStatistics& s) {
  CDPM_CHECK(!s.terminated, "a system member that terminates is refused at Setup");
  Count(s.components.size());
  for (const ComponentStatistics& c : s.components) {
    Text(c.name);
    Text(c.algorithm);
    for (std::size_t count : {c.steps, c.rhs_evaluations, c.jacobian_evaluations, c.failures, c.last_cycle_steps,
                              c.min_cycle_steps, c.max_cycle_steps, c.state_sets, c.state_switches, c.state_events,
                              c.time_events, c.event_iterations}) {
      Count(count);
    }
    Count(c.has_events ? 1 : 0);
  }
  Count(s.sync_steps);
  Count(s.cycles);
  for (double seconds : {s.simulated_seconds, s.wall_seconds, s.cpu_seconds, s.compute_seconds, s.last_cycle_seconds,
                         s.max_cycle_seconds}) {
    Number(seconds);
  }
  Count(s.realtime ? 1 : 0);
  Count(s.not_realtime_cycles);
}

void Writer::RefusalOf(const Refusal& refusal) {
  Count(static_cast<std::uint64_t>(refusal.kind));
  for (const std::string* text : {&refusal.subject, &refusal.object, &refusal.folder, &refusal.reason}) Text(*text);
  Number(refusal.value);
  Number(refusal.bound);
}

void Reader::Raw(void* data, std::size_t size) {
  CDPM_CHECK(offset_ + size <= bytes_.size(), "bytes from another rank end early");
  std::memcpy(data, bytes_.data() + offset_, size);
  offset_ += size;
}

double Reader::Number() {
  double value = 0;
  Raw(&value, sizeof value);
  return value;
}

std::uint64_t Reader::Count() {
  std::uint64_t value = 0;
  Raw(&value, sizeof value);
  return value;
}

std::string Reader::Text() {
  std::string text(Count(), '\0');
  Raw(text.data(), text.size());
  return text;
}

RunOutcome Reader::Outcome() {
  RunOutcome outcome;
  outcome.end = static_cast<RunEnd>(Count());
  outcome.time_reached = Number();
  outcome.failure.algorithm = Text();
  outcome.failure.time = Number();
  outcome.failure.reason = Text();
  outcome.failure.remedy = Text();
  outcome.failure.kind = static_cast<FailureKind>(Count());
  outcome.failed_component = Text();
  outcome.output_error = Text();
  outcome.signal = static_cast<int>(Count());
  return outcome;
}

RunStatistics Reader::Statistics() {
  RunStatistics s;
  s.components.resize(Count());
  for (ComponentStatistics& c : s.components) {
    c.name = Text();
    c.algorithm = Text();
    for (std::size_t* count : {&c.steps, &c.rhs_evaluations, &c.jacobian_evaluations, &c.failures, &c.last_cycle_steps,
                               &c.min_cycle_steps, &c.max_cycle_steps, &c.state_sets, &c.state_switches,
                               &c.state_events, &c.time_events, &c.event_iterations}) {
      *count = Count();
    }
    c.has_events = Count() != 0;
  }
  s.sync_steps = Count();
  s.cycles = Count();
  for (double* seconds : {&s.simulated_seconds, &s.wall_seconds, &s.cpu_seconds, &s.compute_seconds,
                          &s.last_cycle_seconds, &s.max_cycle_seconds}) {
    *seconds = Number();
  }
  s.realtime = Count() != 0;
  s.not_realtime_cycles = Count();
  return s;
}

Refusal Reader::RefusalOf() {
  Refusal refusal;
  refusal.kind = static_cast<RefusalKind>(Count());
  for (std::string* text : {&refusal.subject, &refusal.object, &refusal.folder, &refusal.reason}) *text = Text();
  refusal.value = Number();
  refusal.bound = Number();
  return refusal;
}

}  // namespace cdpm::runtime::wire
