#pragma once

// A system of applications (docs/systems.md): each application has its own
// SimulatorManager (TimeStep, fs, integrators, AdaptiveTimeStep) and runs on
// its own between synchronisation instants, every 1/fs of the system. At an
// instant every value routed between applications is published, then every
// application reads what the others published (Jacobi), so the result does
// not depend on how many threads or ranks ran it.
//
// One period, from t_k to t_k+1 = (k+1)/fs:
//   1. every application (on the threads of this rank) advances to t_k+1 with
//      its inputs from other applications held at their values at t_k;
//   2. every rank publishes its applications' routed values at t_k+1 and its
//      status (a failure or a signal), and gathers everyone's (Transport);
//   3. if any rank failed, every rank stops: the rows up to t_k are kept;
//   4. rank 0 receives the rows of (t_k, t_k+1] and hands them to the observers;
//   5. every application sets its inputs from the gathered values.

#include <csignal>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/manager/observer.h"
#include "runtime/manager/simulator_manager.h"
#include "runtime/refusal/refusal.h"
#include "runtime/system/transport.h"

namespace cdpm::runtime {

// One application of the system, as its own run would set it up; its
// StopTime is the system's, and without split results its output step is
// the system's.
struct SystemApplicationSetup {
  std::string name;  // prefixes its columns: "plant" gives "plant.motor.speed"
  ManagerSettings settings;
  std::vector<ComponentSetup> components;
  std::vector<Route> routes;  // between its own components
  std::optional<int> rank;    // the rank it runs on; none: round robin over the ranks
};

// A value that crosses from one application to another at every instant.
struct SystemRoute {
  std::size_t from_application = 0;
  std::size_t to_application = 0;
  Route route;  // from_component in from_application, to_component in to_application
};

struct SystemSettings {
  double fs = 100;          // synchronisation frequency, Hz
  double stop_time = 10;    // StopTime, s
  double output_step = 0;   // rows of the combined results; 0: every 1/fs
  bool split_results = false;  // rows per application at its own output step instead
  unsigned threads = 0;        // applications advanced at once on this rank; 0: one thread per application
  const volatile std::sig_atomic_t* interrupt_flag = nullptr;
  int interrupt_fd = -1;
};

struct SystemOutcome {
  RunOutcome outcome;       // of the first application to fail, else the system's
  std::string application;  // the application that failed or terminated; empty when none
  std::string component;    // its component that failed, where known
};

// Per application, for `--stats` and NotRealTime.
struct ApplicationStatistics {
  std::string name;
  int rank = 0;
  RunStatistics statistics;
};

// The system's own work, for `--stats` (rank 0's view).
struct SystemStatistics {
  std::size_t periods = 0;    // synchronisation periods advanced
  std::size_t exchanges = 0;  // instants whose values crossed: two at 0, then one per period
  double exchange_seconds = 0;      // in the transport and setting inputs, summed
  double max_exchange_seconds = 0;  // the longest single exchange
  double MeanExchangeSeconds() const { return exchanges == 0 ? 0 : exchange_seconds / static_cast<double>(exchanges); }
};

class SystemRunner {
 public:
  explicit SystemRunner(Transport& transport);
  ~SystemRunner();
  SystemRunner(const SystemRunner&) = delete;
  SystemRunner& operator=(const SystemRunner&) = delete;

  // Checks the settings (every application's cycle divides 1/fs, the output
  // step), sets up the applications placed on this rank and the routes.
  // Collective: called on every rank with the same arguments; a refusal of
  // an application's own setup on one rank is returned on every rank (rank 0
  // has the refusal itself, the others SystemRefusedOnAnotherRank).
  MaybeRefusal Setup(const SystemSettings& settings, std::vector<SystemApplicationSetup> applications,
                     std::vector<SystemRoute> routes);

  // Rank 0 only: the combined results (every column prefixed by its
  // application) or, with split results, application `index`'s own.
  const ResultLayout& layout() const;
  const ResultLayout& application_layout(std::size_t index) const;
  void AddObserver(SimulationObserver& observer);
  void AddApplicationObserver(std::size_t index, SimulationObserver& observer);

  // Collective: runs to StopTime or until any application fails or is interrupted.
  SystemOutcome Run();

  // Rank 0, after Run: every application's statistics, in declaration order.
  const std::vector<ApplicationStatistics>& statistics() const;
  const SystemStatistics& system_statistics() const;
  int rank_of(std::size_t application) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cdpm::runtime
