#include "runtime/system/system_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "cdpm/check.h"
#include "runtime/manager/time_grid.h"
#include "runtime/system/wire.h"
#include "runtime/system/worker_pool.h"

namespace cdpm::runtime {

namespace {

// Collects an application's rows between exchanges, flat: time, then its columns.
class RowCollector final : public SimulationObserver {
 public:
  void OnStart(const ResultLayout& layout, double) override { layout_ = &layout; }
  bool OnRow(double time) override {
    rows.push_back(time);
    for (const double* value : layout_->values) rows.push_back(*value);
    return true;
  }
  bool OnEnd(const RunOutcome&) override { return true; }

  std::vector<double> rows;

 private:
  const ResultLayout* layout_ = nullptr;
};

// A whole number of `unit` in `span`, within kGridRounding relative; 0 when not.
std::int64_t WholeMultiple(double span, double unit) {
  const double ratio = span / unit;
  const double whole = std::round(ratio);
  return whole >= 1 && std::abs(ratio - whole) <= kGridRounding * ratio ? static_cast<std::int64_t>(whole) : 0;
}

// The largest system fs that every application's fs is a whole multiple of,
// with the same whole fractions of it that sema lists ("100, 50, 25, 20 or
// 10"); empty when none is found among the first fractions of the first
// application's fs.
std::string FittingFs(const std::vector<SystemApplicationSetup>& applications) {
  constexpr std::int64_t kFractionsTried = 100000;
  const double first = applications.front().settings.timing.fs;
  for (std::int64_t n = 1; n <= kFractionsTried; ++n) {
    const double fs = first / static_cast<double>(n);
    const bool fits = std::all_of(applications.begin(), applications.end(), [&](const SystemApplicationSetup& a) {
      return WholeMultiple(a.settings.timing.fs, fs) > 0;
    });
    if (!fits) continue;
    return fmt::format("{:g}, {:g}, {:g}, {:g} or {:g}", fs, fs / 2, fs / 4, fs / 5, fs / 10);
  }
  return {};
}

std::string Prefixed(const std::string& component, const std::string& name) {
  return component.empty() ? name : component + "." + name;
}

constexpr double kStatusOk = 0;
constexpr double kStatusOutputFailed = 1;  // rank 0's observers refused a row
// 2 + i: application i failed or was interrupted.
constexpr double kStatusApplicationBase = 2;

}  // namespace

struct SystemRunner::State {
  struct Application {
    SystemApplicationSetup setup;
    int rank = 0;
    std::vector<std::string> columns;          // its own result columns (no member prefix)
    std::unique_ptr<SimulatorManager> manager;  // on this rank only
    RowCollector collector;
    RunOutcome outcome;
    bool running = true;
    // Rank 0: the values of the row being replayed, and its own layout.
    std::vector<double> row;
    ResultLayout layout;
    std::vector<SimulationObserver*> observers;
  };
  struct CrossingRoute {
    SystemRoute route;
    const double* source = nullptr;  // on the source's rank
    std::size_t slot = 0;            // in the gathered values
  };

  explicit State(Transport& t) : transport(t) {}

  Transport& transport;
  SystemSettings settings;
  double period = 0;
  std::vector<Application> applications;
  std::vector<std::size_t> local;  // this rank's applications, in declaration order
  std::vector<CrossingRoute> routes;
  std::vector<int> counts;  // values each rank publishes: its routes' sources, then its status
  std::vector<double> gathered;
  ResultLayout layout;
  std::vector<double> combined_row;
  std::vector<SimulationObserver*> observers;
  std::vector<ApplicationStatistics> statistics;
  SystemStatistics system_statistics;
  std::unique_ptr<WorkerPool> pool;
  std::string output_error;     // rank 0: an observer's refusal
  std::string transport_error;  // the transport's, when a collective failed
  double first_failure = kStatusOk;  // the lowest status of the instant that stopped the run

  int rank() const { return transport.rank(); }
  MaybeRefusal Validate(const std::vector<SystemRoute>& system_routes) const;
  MaybeRefusal SetUpLocal();
  void BuildLayouts();
  void OnEveryLocal(const std::function<bool(Application&)>& stage);
  bool Cross(bool with_rows, double kept_until, std::size_t period_index, double end_time,
             std::chrono::steady_clock::time_point period_start);
  void Deliver(const std::vector<std::string>& per_rank, bool stopping, double kept_until);
  bool Stop(std::string error);
  SystemOutcome End();
};

SystemRunner::SystemRunner(Transport& transport) : state_(std::make_unique<State>(transport)) {}
SystemRunner::~SystemRunner() = default;

MaybeRefusal SystemRunner::State::Validate(const std::vector<SystemRoute>& system_routes) const {
  if (applications.empty()) return Refusal{.kind = RefusalKind::SystemHasNoApplications};
  if (!(settings.fs > 0)) return Refusal{.kind = RefusalKind::FsNotPositive, .value = settings.fs};
  if (settings.stop_time < 0) return Refusal{.kind = RefusalKind::StopTimeNegative, .value = settings.stop_time};
  if (settings.output_step < 0) return Refusal{.kind = RefusalKind::OutputStepNotPositive, .value = settings.output_step};
  std::vector<SystemApplicationSetup> setups;
  for (const Application& a : applications) setups.push_back(a.setup);
  const double output_step = settings.output_step > 0 ? settings.output_step : period;
  for (const Application& a : applications) {
    const TimingSettings& timing = a.setup.settings.timing;
    if (!(timing.fs > 0)) return Refusal{.kind = RefusalKind::FsNotPositive, .value = timing.fs};
    if (WholeMultiple(period, 1 / timing.fs) == 0) {
      return Refusal{.kind = RefusalKind::SystemPeriodNotWholeCycles,
                     .subject = a.setup.name,
                     .folder = FittingFs(setups),
                     .value = 1 / timing.fs,
                     .bound = period};
    }
    if (!settings.split_results && timing.time_step > 0 && WholeMultiple(output_step, timing.time_step) == 0) {
      return Refusal{.kind = RefusalKind::SystemOutputStepNotWholeSteps,
                     .subject = a.setup.name,
                     .value = output_step,
                     .bound = timing.time_step};
    }
    for (const ComponentSetup& component : a.setup.components) {
      const auto& clauses = component.model->when_clauses;
      if (std::any_of(clauses.begin(), clauses.end(), [](const WhenClause& c) { return c.terminates; })) {
        return Refusal{.kind = RefusalKind::SystemApplicationTerminates, .subject = a.setup.name, .object = component.name};
      }
    }
    if (a.setup.rank && (*a.setup.rank < 0 || *a.setup.rank >= transport.size())) {
      return Refusal{.kind = RefusalKind::SystemRankOutOfRange,
                     .subject = a.setup.name,
                     .value = static_cast<double>(*a.setup.rank),
                     .bound = static_cast<double>(transport.size())};
    }
  }
  std::set<std::tuple<std::size_t, std::size_t, std::uint32_t>> destinations;
  for (const Application& a : applications) {
    for (const Route& route : a.setup.routes) destinations.insert({&a - applications.data(), route.to_component, route.input});
  }
  for (const SystemRoute& r : system_routes) {
    if (r.from_application >= applications.size() || r.to_application >= applications.size()) {
      return Refusal{.kind = RefusalKind::SystemRouteNamesNoApplication};
    }
    const SystemApplicationSetup& from = applications[r.from_application].setup;
    const SystemApplicationSetup& to = applications[r.to_application].setup;
    const Refusal out_of_range{.kind = RefusalKind::SystemRouteOutOfRange, .subject = from.name, .object = to.name};
    if (r.route.from_component >= from.components.size() || r.route.to_component >= to.components.size()) {
      return out_of_range;
    }
    const CompiledModel& source = *from.components[r.route.from_component].model;
    const std::size_t source_size = source.SourceCount(r.route.source);
    const ComponentSetup& receiver = to.components[r.route.to_component];
    if (r.route.from_index >= source_size || r.route.input >= receiver.model->input_count) return out_of_range;
    if (!destinations.insert({r.to_application, r.route.to_component, r.route.input}).second) {
      return Refusal{.kind = RefusalKind::SystemInputHasTwoSources,
                     .subject = to.name,
                     .object = Prefixed(receiver.name, receiver.model->input_names[r.route.input])};
    }
  }
  return {};
}

// Sets up this rank's managers; every rank learns whether any was refused,
// and rank 0 why.
MaybeRefusal SystemRunner::State::SetUpLocal() {
  std::optional<std::size_t> refused;
  Refusal refusal;
  for (std::size_t i : local) {
    Application& a = applications[i];
    a.manager = std::make_unique<SimulatorManager>();
    if (MaybeRefusal r = a.manager->Setup(a.setup.settings, a.setup.components, a.setup.routes)) {
      refused = i;
      refusal = *r;
      break;
    }
    a.manager->AddObserver(a.collector);
  }
  const double mine = refused ? static_cast<double>(*refused) + 1 : 0;
  std::vector<int> ones(static_cast<std::size_t>(transport.size()), 1);
  std::vector<double> all(ones.size());
  if (!transport.AllGather(std::span(&mine, 1), ones, all)) {
    return Refusal{.kind = RefusalKind::SystemTransportFailed, .reason = transport.error()};
  }
  const auto first = std::find_if(all.begin(), all.end(), [](double v) { return v != 0; });
  if (first == all.end()) return {};
  wire::Writer writer;
  if (refused) writer.RefusalOf(refusal);
  std::vector<std::string> per_rank;
  if (!transport.GatherBytes(writer.bytes(), per_rank)) {
    return Refusal{.kind = RefusalKind::SystemTransportFailed, .reason = transport.error()};
  }
  const int refusing_rank = static_cast<int>(first - all.begin());
  if (rank() == 0) return wire::Reader(per_rank[static_cast<std::size_t>(refusing_rank)]).RefusalOf();
  const std::size_t application = static_cast<std::size_t>(*first) - 1;
  return Refusal{.kind = RefusalKind::SystemRefusedOnAnotherRank,
                 .subject = applications[application].setup.name,
                 .value = static_cast<double>(refusing_rank)};
}

void SystemRunner::State::BuildLayouts() {
  std::size_t width = 0;
  for (const Application& a : applications) width += a.columns.size();
  combined_row.assign(width, 0);
  std::size_t column = 0;
  for (Application& a : applications) {
    a.row.assign(a.columns.size(), 0);
    for (std::size_t i = 0; i < a.columns.size(); ++i) {
      a.layout.names.push_back(a.columns[i]);
      a.layout.values.push_back(&a.row[i]);
      layout.names.push_back(a.setup.name + "." + a.columns[i]);
      layout.values.push_back(&combined_row[column++]);
    }
  }
}

MaybeRefusal SystemRunner::Setup(const SystemSettings& settings, std::vector<SystemApplicationSetup> applications,
                                 std::vector<SystemRoute> routes) {
  State& s = *state_;
  s.settings = settings;
  s.period = settings.fs > 0 ? 1 / settings.fs : 0;
  for (std::size_t i = 0; i < applications.size(); ++i) {
    State::Application& a = s.applications.emplace_back();
    a.setup = std::move(applications[i]);
    a.rank = a.setup.rank.value_or(static_cast<int>(i % static_cast<std::size_t>(s.transport.size())));
    a.columns = SimulatorManager::ColumnNames(a.setup.components);
    ManagerSettings& manager = a.setup.settings;
    manager.timing.stop_time = settings.stop_time;
    if (!settings.split_results) manager.timing.output_step = settings.output_step > 0 ? settings.output_step : s.period;
    manager.interrupt_flag = settings.interrupt_flag;
    manager.interrupt_fd = settings.interrupt_fd;
    manager.event_rows = false;
    if (a.rank == s.rank()) s.local.push_back(i);
  }
  if (MaybeRefusal refusal = s.Validate(routes)) return refusal;
  if (MaybeRefusal refusal = s.SetUpLocal()) return refusal;

  s.counts.assign(static_cast<std::size_t>(s.transport.size()), 1);
  for (const SystemRoute& route : routes) ++s.counts[static_cast<std::size_t>(s.applications[route.from_application].rank)];
  std::vector<std::size_t> next_slot(s.counts.size(), 0);
  for (std::size_t r = 1; r < next_slot.size(); ++r) {
    next_slot[r] = next_slot[r - 1] + static_cast<std::size_t>(s.counts[r - 1]);
  }
  for (const SystemRoute& route : routes) {
    State::CrossingRoute& crossing = s.routes.emplace_back();
    crossing.route = route;
    State::Application& from = s.applications[route.from_application];
    crossing.slot = next_slot[static_cast<std::size_t>(from.rank)]++;
    if (from.manager) {
      crossing.source = from.manager->RoutedSource(route.route.from_component, route.route.source, route.route.from_index);
      CDPM_CHECK(crossing.source != nullptr, "a system route validated in range has no source");
    }
  }
  std::size_t total = 0;
  for (int count : s.counts) total += static_cast<std::size_t>(count);
  s.gathered.assign(total, 0);
  const std::size_t threads = settings.threads == 0 ? s.local.size() : std::min<std::size_t>(settings.threads, s.local.size());
  s.pool = std::make_unique<WorkerPool>(static_cast<unsigned>(std::max<std::size_t>(threads, 1)));
  s.BuildLayouts();
  return {};
}

const ResultLayout& SystemRunner::layout() const { return state_->layout; }
const ResultLayout& SystemRunner::application_layout(std::size_t index) const {
  return state_->applications.at(index).layout;
}
void SystemRunner::AddObserver(SimulationObserver& observer) { state_->observers.push_back(&observer); }
void SystemRunner::AddApplicationObserver(std::size_t index, SimulationObserver& observer) {
  state_->applications.at(index).observers.push_back(&observer);
}
const std::vector<ApplicationStatistics>& SystemRunner::statistics() const { return state_->statistics; }
const SystemStatistics& SystemRunner::system_statistics() const { return state_->system_statistics; }
int SystemRunner::rank_of(std::size_t application) const { return state_->applications.at(application).rank; }

void SystemRunner::State::OnEveryLocal(const std::function<bool(Application&)>& stage) {
  pool->Run(local.size(), [&](std::size_t n) {
    Application& a = applications[local[n]];
    a.running = stage(a);
  });
}

bool SystemRunner::State::Stop(std::string error) {
  transport_error = std::move(error);
  return false;
}

// One instant's exchange (steps 2 to 5 at the top of system_runner.h).
// `with_rows`: the applications wrote rows since the last exchange; if the run
// stops here, those after `kept_until` are dropped.
bool SystemRunner::State::Cross(bool with_rows, double kept_until, std::size_t period_index, double end_time,
                                std::chrono::steady_clock::time_point period_start) {
  const auto exchange_start = std::chrono::steady_clock::now();
  std::vector<double> mine;
  for (const CrossingRoute& crossing : routes) {
    if (crossing.source != nullptr) mine.push_back(*crossing.source);
  }
  double status = rank() == 0 && !output_error.empty() ? kStatusOutputFailed : kStatusOk;
  for (std::size_t i : local) {
    if (!applications[i].running) {
      status = kStatusApplicationBase + static_cast<double>(i);
      break;
    }
  }
  mine.push_back(status);
  if (!transport.AllGather(mine, counts, gathered)) return Stop(transport.error());
  // An application's failure outranks an observer's; the first application in declaration order is reported.
  first_failure = kStatusOk;
  std::size_t end = 0;
  for (int count : counts) {
    end += static_cast<std::size_t>(count);
    const double rank_status = gathered[end - 1];
    if (rank_status == kStatusOk) continue;
    const bool earlier_application =
        rank_status >= kStatusApplicationBase && (first_failure < kStatusApplicationBase || rank_status < first_failure);
    if (first_failure == kStatusOk || earlier_application) first_failure = rank_status;
  }
  const bool stopping = first_failure != kStatusOk;
  std::vector<std::string> per_rank;
  if (with_rows) {
    wire::Writer writer;
    for (std::size_t i : local) {
      std::vector<double>& rows = applications[i].collector.rows;
      writer.Count(rows.size());
      for (double value : rows) writer.Number(value);
      rows.clear();
    }
    if (!transport.GatherBytes(writer.bytes(), per_rank)) return Stop(transport.error());
  }
  if (!stopping) {
    for (const CrossingRoute& crossing : routes) {
      Application& to = applications[crossing.route.to_application];
      if (to.manager) to.manager->SetInput(crossing.route.route.to_component, crossing.route.route.input, gathered[crossing.slot]);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - exchange_start).count();
  system_statistics.exchanges += 1;
  system_statistics.exchange_seconds += seconds;
  system_statistics.max_exchange_seconds = std::max(system_statistics.max_exchange_seconds, seconds);
  if (with_rows && rank() == 0) {
    Deliver(per_rank, stopping, kept_until);
    if (!stopping) {
      const auto now = std::chrono::steady_clock::now();
      const CycleReport report{period_index, end_time, {}, std::chrono::duration<double>(now - period_start).count(), now};
      for (SimulationObserver* observer : observers) observer->OnCycle(report);
      for (Application& a : applications) {
        for (SimulationObserver* observer : a.observers) observer->OnCycle(report);
      }
    }
  }
  return !stopping;
}

// Rank 0: the rows of one period, merged by time into the combined layout,
// or replayed per application with split results.
void SystemRunner::State::Deliver(const std::vector<std::string>& per_rank, bool stopping, double kept_until) {
  std::vector<std::vector<double>> rows(applications.size());
  for (std::size_t r = 0; r < per_rank.size(); ++r) {
    wire::Reader reader(per_rank[r]);
    for (std::size_t i = 0; i < applications.size(); ++i) {
      if (applications[i].rank != static_cast<int>(r)) continue;
      rows[i].resize(reader.Count());
      for (double& value : rows[i]) value = reader.Number();
    }
    CDPM_CHECK(reader.done(), "a rank sent more rows than its applications wrote");
  }
  // The rows of each application at or before `kept_until` when the run stops.
  const auto kept = [&](std::size_t i) {
    const std::size_t width = applications[i].columns.size() + 1;
    std::size_t count = rows[i].size() / width;
    if (stopping) {
      std::size_t n = 0;
      while (n < count && rows[i][n * width] <= kept_until) ++n;
      count = n;
    }
    return count;
  };
  if (settings.split_results) {
    for (std::size_t i = 0; i < applications.size(); ++i) {
      Application& a = applications[i];
      const std::size_t width = a.columns.size() + 1;
      for (std::size_t n = 0, count = kept(i); n < count && output_error.empty(); ++n) {
        std::copy_n(rows[i].begin() + static_cast<std::ptrdiff_t>(n * width + 1), a.columns.size(), a.row.begin());
        for (SimulationObserver* observer : a.observers) {
          if (!observer->OnRow(rows[i][n * width])) output_error = observer->error();
        }
      }
    }
    return;
  }
  std::size_t count = kept(0);
  for (std::size_t i = 1; i < applications.size(); ++i) {
    const std::size_t mine = kept(i);
    CDPM_CHECK(stopping || mine == count, "the applications of a system wrote different rows in one period");
    count = std::min(count, mine);
  }
  for (std::size_t n = 0; n < count && output_error.empty(); ++n) {
    std::size_t column = 0;
    for (std::size_t i = 0; i < applications.size(); ++i) {
      const std::size_t width = applications[i].columns.size() + 1;
      const auto first = rows[i].begin() + static_cast<std::ptrdiff_t>(n * width + 1);
      std::copy_n(first, width - 1, combined_row.begin() + static_cast<std::ptrdiff_t>(column));
      column += width - 1;
    }
    for (SimulationObserver* observer : observers) {
      if (!observer->OnRow(rows[0][n * (applications[0].columns.size() + 1)])) output_error = observer->error();
    }
  }
}

SystemOutcome SystemRunner::Run() {
  State& s = *state_;
  if (s.rank() == 0) {
    for (SimulationObserver* observer : s.observers) observer->OnStart(s.layout, s.settings.stop_time);
    for (State::Application& a : s.applications) {
      for (SimulationObserver* observer : a.observers) observer->OnStart(a.layout, s.settings.stop_time);
    }
  }
  const auto never = std::chrono::steady_clock::time_point{};
  bool going = true;
  s.OnEveryLocal([](State::Application& a) { return a.manager->Prepare(a.outcome); });
  going = s.Cross(false, 0, 0, 0, never);
  if (going) {
    s.OnEveryLocal([](State::Application& a) { return a.manager->Begin(a.outcome); });
    going = s.Cross(false, 0, 0, 0, never);
  }
  // The last period ends at StopTime; a StopTime of 0 still has one, for the row at 0.
  const auto periods = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(s.settings.stop_time * s.settings.fs - kGridRounding)));
  double previous = 0;
  for (std::int64_t n = 1; going && n <= periods; ++n) {
    const auto period_start = std::chrono::steady_clock::now();
    const double end_time = n == periods ? s.settings.stop_time : static_cast<double>(n) * s.period;
    s.OnEveryLocal([end_time](State::Application& a) { return a.manager->AdvanceTo(end_time, a.outcome); });
    going = s.Cross(true, previous, static_cast<std::size_t>(n - 1), end_time, period_start);
    ++s.system_statistics.periods;
    previous = end_time;
  }
  return s.End();
}

// Every application finishes; rank 0 gathers their outcomes and statistics
// and tells the observers how the system ended.
SystemOutcome SystemRunner::State::End() {
  wire::Writer writer;
  for (std::size_t i : local) {
    Application& a = applications[i];
    a.outcome = a.manager->Finish(std::move(a.outcome));
    writer.Outcome(a.outcome);
    writer.Statistics(a.manager->statistics());
  }
  std::vector<std::string> per_rank;
  if (transport_error.empty() && !transport.GatherBytes(writer.bytes(), per_rank)) transport_error = transport.error();
  SystemOutcome result;
  if (!transport_error.empty()) {
    result.outcome.end = RunEnd::OutputFailed;
    result.outcome.output_error = "the exchange between ranks failed: " + transport_error;
  } else if (rank() != 0) {
    // Only rank 0 reports; the others know who stopped the run, and the details of their own applications.
    if (first_failure >= kStatusApplicationBase) {
      const auto failed = static_cast<std::size_t>(first_failure - kStatusApplicationBase);
      result.application = applications[failed].setup.name;
      if (applications[failed].manager) {
        result.outcome = applications[failed].outcome;
      } else {
        result.outcome.end = RunEnd::SolverFailed;
      }
      result.component = result.outcome.failed_component;
    } else if (first_failure == kStatusOutputFailed) {
      result.outcome.end = RunEnd::OutputFailed;
    }
    return result;
  } else {
    std::vector<RunOutcome> outcomes(applications.size());
    statistics.assign(applications.size(), {});
    for (std::size_t r = 0; r < per_rank.size(); ++r) {
      wire::Reader reader(per_rank[r]);
      for (std::size_t i = 0; i < applications.size(); ++i) {
        if (applications[i].rank != static_cast<int>(r)) continue;
        outcomes[i] = reader.Outcome();
        statistics[i] = {applications[i].setup.name, applications[i].rank, reader.Statistics()};
      }
    }
    result.outcome.time_reached = settings.stop_time;
    if (first_failure >= kStatusApplicationBase) {
      const auto failed = static_cast<std::size_t>(first_failure - kStatusApplicationBase);
      result.outcome = outcomes[failed];
      result.application = applications[failed].setup.name;
      result.component = result.outcome.failed_component;
    } else if (!output_error.empty()) {
      result.outcome.end = RunEnd::OutputFailed;
      result.outcome.output_error = output_error;
    }
  }
  const auto tell = [&](SimulationObserver* observer) {
    if (!observer->OnEnd(result.outcome) && result.outcome.end == RunEnd::Completed) {
      result.outcome.end = RunEnd::OutputFailed;
      result.outcome.output_error = observer->error();
    }
  };
  for (SimulationObserver* observer : observers) tell(observer);
  for (Application& a : applications) std::for_each(a.observers.begin(), a.observers.end(), tell);
  return result;
}

}  // namespace cdpm::runtime
