#pragma once

// One algorithm is one small class behind this interface, as odeint's steppers
// are. An algorithm advances one component over one sync step, reports what it
// did, and returns typed failures: it never prints, exits or writes results.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/catalogue/algorithm_catalogue.h"
#include "runtime/catalogue/property_settings.h"
#include "runtime/model/model_instance.h"

namespace cdpm::runtime {

struct StepLimits {
  double time_step = 0.001;        // SimulatorManager TimeStep: the sync and fixed step
  double manager_max_step = 0.001; // TimeStep, or 1/fs with AdaptiveTimeStep
};

// What kind of failure: the numerics, or an allocation that failed (setup or
// step), which no property of the algorithm cures.
enum class FailureKind : std::uint8_t { Solver, OutOfMemory };

struct IntegrationFailure {
  std::string algorithm;
  double time = 0;
  std::string reason;  // the solver's own words, such as "convergence test failures"
  std::string remedy;  // empty when none is known
  FailureKind kind = FailureKind::Solver;
};

struct AdvanceReport {
  double time_reached = 0;
  std::size_t internal_steps = 0;
  std::size_t rejected_steps = 0;  // attempts that failed an error or convergence test and were retried
  // Advance stopped at a located zero crossing (see IntegrationBase::Advance):
  // the indices into model().crossings whose relation changes there.
  bool crossing_found = false;
  std::vector<std::uint32_t> crossed;
};

// The result of an integrator call: success, or a failure that says why.
class Status {
 public:
  static Status Ok() { return Status(); }
  static Status Fail(IntegrationFailure failure) { return Status(std::move(failure)); }
  bool ok() const { return !failed_; }
  const IntegrationFailure& failure() const { return failure_; }

 private:
  Status() = default;
  explicit Status(IntegrationFailure failure) : failed_(true), failure_(std::move(failure)) {}
  bool failed_ = false;
  IntegrationFailure failure_;
};

class IntegrationBase {
 public:
  virtual ~IntegrationBase() = default;

  virtual const AlgorithmInfo& Info() const = 0;

  // Binds the component and starts at `t0` from its y (and yp for a DAE).
  virtual Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                            const StepLimits& limits) = 0;

  // Advances to exactly `t_end`, leaving the solution in the component's y
  // (and yp). With `may_stop_early` (AdaptiveTimeStep) an adaptive algorithm
  // may stop at the end of its own step before `t_end`; report.time_reached
  // says where.
  //
  // Zero crossings (CompiledModel::crossings, docs/solvers.md "Events"): for
  // a model with state crossings, an algorithm watches them over every step
  // it takes. When a relation's live truth (its crossing function's sign)
  // differs from the truth held in its memory slot in u, it locates the
  // earliest such time t* in the step, to a tolerance tied to the step, stops
  // there with the solution at t* in y (yp) and report.time_reached = t*,
  // crossing_found set and the relations that change listed in `crossed`.
  // t* is the right end of the final bracket: the crossed relations already
  // have their new truth at t*. It never touches u: the caller handles the
  // event, then calls Restart(t*) and Advance again. Time events are not
  // searched for: the caller ends an Advance at their time. CrossingWatch
  // (crossing_watch.h) does the watching and locating for an algorithm that
  // can give its solution inside its last step.
  virtual Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) = 0;
  // The size of the step an adaptive algorithm would take next, or 0 when it
  // has none yet or follows the TimeStep grid. With AdaptiveTimeStep the
  // component that would take the shortest step leads each sync step.
  virtual double NextStepSize() const { return 0; }

  // Inputs were changed from outside between sync steps; an algorithm with
  // internal state decides whether its history is still valid.
  virtual void InputsChanged() {}

  // The component's y (and yp for a DAE) were changed at `t`, the time the
  // last Advance reached (or t0): states switched by
  // dynamic state selection, or an event's new values. Continue from them as
  // from a new start at `t`, forgetting every history kept from the old values
  // (SUNDIALS' multistep history, odeint's step taken beyond `t` and its
  // first-same-as-last derivative); an adaptive odeint stepper keeps its step
  // size as the next guess, SUNDIALS starts at order 1 with a new first step,
  // and a DAE algorithm makes the algebraic unknowns and y' consistent with
  // the new differential unknowns, as at the start. Inputs the caller changed
  // with the values are taken into account too.
  virtual Status Restart(double t) = 0;
};

using AlgorithmFactory = std::function<std::unique_ptr<IntegrationBase>()>;

// The code that runs each algorithm of the catalogue. The built-in ones are
// registered on first use; a user's algorithm registers itself, its entry in
// the catalogue and its factory, with an AlgorithmRegistrar.
class AlgorithmRegistry {
 public:
  static AlgorithmRegistry& Instance();

  const AlgorithmInfo& Register(AlgorithmInfo info, AlgorithmFactory factory);
  // For an entry of AlgorithmCatalogue::Instance(); null for one without code.
  std::unique_ptr<IntegrationBase> Create(const AlgorithmInfo& info) const;
  std::unique_ptr<IntegrationBase> Create(std::string_view name) const;  // case-insensitive

 private:
  AlgorithmRegistry();
  struct Factory {
    const AlgorithmInfo* info;
    AlgorithmFactory make;
  };
  std::vector<Factory> factories_;
};

template <typename Algorithm>
struct AlgorithmRegistrar {
  explicit AlgorithmRegistrar(AlgorithmInfo info) {
    AlgorithmRegistry::Instance().Register(std::move(info), [] { return std::make_unique<Algorithm>(); });
  }
};

}  // namespace cdpm::runtime
