#pragma once

// State crossings with CVODE and IDA (docs/solvers.md "Events"): the solvers
// find the sign changes of the crossing functions themselves (CVodeRootInit,
// IDARootInit, one model evaluation per call of the root function), and the
// CrossingWatch decides at each root whether a relation really left its
// memory (a root of an inactive relation, or a strict relation reaching
// exactly 0, is not one: the solve goes on). SUNDIALS never reports a g
// leaving an exact zero at the start or at a root, so while an active
// relation sits at 0 the solve goes one step at a time, each step checked
// with the watch and a change located on the solver's interpolant.

#include <sundials/sundials_types.h>

#include <algorithm>
#include <cstddef>

#include "runtime/integrators/crossing_watch.h"

namespace cdpm::runtime::sundials_support {

// CVODE's or IDA's modes and return flags.
struct RootModes {
  int normal;
  int one_step;
  int root_return;
  int tstop_return;
};

// What the watch found in a solve; model_status is not kModelOk when one of
// its own evaluations failed.
struct CrossingOutcome {
  bool found = false;
  LocatedCrossing located;
  int model_status = kModelOk;
  double model_time = 0;
};

// A flag no solver returns: the watch's evaluation failed (CrossingOutcome says how).
constexpr int kWatchFailed = -1000;

// One Advance's solve to the stop time with crossings watched. `solve(mode,
// t_reached)` calls CVode or IDASolve and returns its flag; `y` and `yp` are
// the solution it leaves (yp null for CVODE); `solution_at` interpolates in
// the last step. On a crossing, y (yp) and t_reached are the located ones and
// the flag is root_return. Returns the last flag (negative on failure).
template <typename SolveFn>
int SolveWatchingCrossings(CrossingWatch& watch, const RootModes& modes, bool may_stop_early, SolveFn solve,
                           realtype& t_reached, double* y, double* yp, std::size_t size,
                           const CrossingWatch::SolutionAt& solution_at, CrossingOutcome& outcome) {
  for (;;) {
    const bool at_zero = watch.active_at_zero();
    const int flag = solve(may_stop_early || at_zero ? modes.one_step : modes.normal, t_reached);
    if (flag < 0) return flag;
    const bool root = flag == modes.root_return;
    if (root || at_zero) {
      bool changed = false;
      if (int status = watch.Check(t_reached, y, yp, changed)) {
        outcome.model_status = status;
        outcome.model_time = t_reached;
        return kWatchFailed;
      }
      if (changed) {
        // The solver's own root is the located one unless the change can be
        // earlier in the step: a relation leaving 0, which the solver does not see.
        if (at_zero) {
          if (int status = watch.Locate(solution_at, outcome.located)) {
            outcome.model_status = status;
            outcome.model_time = t_reached;
            return kWatchFailed;
          }
        } else {
          watch.AcceptRightEnd(outcome.located);
        }
        std::copy(watch.located_y().begin(), watch.located_y().end(), y);
        if (yp != nullptr) std::copy(watch.located_yp().begin(), watch.located_yp().begin() + size, yp);
        t_reached = outcome.located.time;
        outcome.found = true;
        return modes.root_return;
      }
    }
    if (flag == modes.tstop_return || may_stop_early) return flag;
    if (!root && !at_zero) return flag;  // CV_NORMAL reached the stop time
  }
}

}  // namespace cdpm::runtime::sundials_support
