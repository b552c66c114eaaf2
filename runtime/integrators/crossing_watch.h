#pragma once

// Watching and locating state crossings for an algorithm (docs/solvers.md
// "Events"). A state crossing (CompiledModel::crossings, time_sign == 0) has a
// function g, an output of every evaluation; its relation's live truth is
// g > 0 (strict) or g >= 0, and the truth the model holds is its memory,
// u[memory_input] != 0. A crossing is a relation whose live truth differs
// from its memory.
//
// The watch keeps a left end: the last point where no active relation was
// off its memory. Arm sets it (at the start, after Restart); Check at a later
// point either moves it there or, when an active relation changed, makes the
// point the right end of a bracket that Locate shrinks with Illinois' regula
// falsi (bisection when that stalls) to the earliest change. A relation off
// its memory where the watch is armed (exactly at its zero after an event) is
// inactive until a checked point sees its live truth equal its memory again,
// so a restart never reports the crossing it was restarted at.
//
// Every value of g costs one model evaluation (Rhs, or Residual for a DAE),
// counted as the model's.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/integrators/integration_base.h"
#include "runtime/model/model_instance.h"

namespace cdpm::runtime {

// The located crossing: t* (the right end of the final bracket, where the
// crossed relations already have their new truth) and the indices into
// CompiledModel::crossings that change there.
struct LocatedCrossing {
  double time = 0;
  std::vector<std::uint32_t> crossed;
};

class CrossingWatch {
 public:
  // Puts the solution at t (t1 < t <= t2 of the bracket) into y (and yp for a
  // DAE); returns a ModelStatus.
  using SolutionAt = std::function<int(double t, std::vector<double>& y, std::vector<double>& yp)>;

  // The bracket is shrunk to kRelativeTolerance * (|t2| + |t2 - t1|): far
  // below the 1e-8 asked of event times at tight tolerances, far above the
  // rounding of t (2e-16 |t|), so the bracket always shrinks to it.
  static constexpr double kRelativeTolerance = 1e-12;
  static constexpr int kMaxIterations = 200;

  CrossingWatch() = default;
  explicit CrossingWatch(ModelInstance& component);

  // The model has state crossings; without them no other call is needed.
  bool watching() const { return !state_crossings_.empty(); }
  std::size_t size() const { return state_crossings_.size(); }
  // model().crossings index of the k-th state crossing.
  std::uint32_t crossing(std::size_t k) const { return state_crossings_[k]; }

  // Evaluates g at (t, y, yp) and makes it the left end; relations off their
  // memory there become inactive. yp is ignored for an ODE. Returns a ModelStatus.
  int Arm(double t, const double* y, const double* yp);
  // Evaluates g at a point after the left end. `changed`: an active relation
  // is off its memory there, and the point is the right end for Locate;
  // otherwise it becomes the left end. Returns a ModelStatus.
  int Check(double t, const double* y, const double* yp, bool& changed);
  // Check with g already evaluated at t (a solver's root function values).
  void CheckValues(double t, const double* g, bool& changed);
  // The earliest change in (left, right] of the last Check that changed.
  // After it the located point is the left end of nothing: Arm again (after
  // the caller's event and Restart). Returns a ModelStatus.
  int Locate(const SolutionAt& solution_at, LocatedCrossing& located);
  // The right end of the last Check that changed as the crossing, for a
  // solver that located it itself.
  void AcceptRightEnd(LocatedCrossing& located) const;
  // After a successful Locate: the component's y at the located time, and
  // `report` saying that Advance stopped there at those crossings.
  void StopAt(LocatedCrossing& located, AdvanceReport& report) const;
  // The solution at the located time (valid after a successful Locate).
  const std::vector<double>& located_y() const { return y_hi_; }
  const std::vector<double>& located_yp() const { return yp_hi_; }

  // The values of every state crossing's g at (t, y, yp), for a solver's own
  // root finding (one model evaluation). Returns a ModelStatus.
  int Functions(double t, const double* y, const double* yp, double* g);
  // An active relation sits exactly at g = 0 at the left end. SUNDIALS does
  // not report such a g leaving zero, so an algorithm relying on it checks
  // each of its steps with the watch while this holds.
  bool active_at_zero() const;
  double left_time() const { return t_lo_; }

 private:
  bool LiveTruth(std::size_t k, double g) const;
  bool Memory(std::size_t k) const;
  // Active relations off their memory for the values `g`.
  bool AnyChanged(const std::vector<double>& g) const;
  void MoveLeft(double t, const std::vector<double>& g);

  ModelInstance* component_ = nullptr;
  std::vector<std::uint32_t> state_crossings_;
  std::vector<char> active_;
  double t_lo_ = 0, t_hi_ = 0;
  std::vector<double> g_lo_, g_hi_, g_mid_;
  std::vector<double> y_hi_, yp_hi_, y_mid_, yp_mid_;
  std::vector<double> scratch_;
};

}  // namespace cdpm::runtime
