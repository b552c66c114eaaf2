#pragma once

// The dummy-derivative method (Mattsson and Söderlind, 1993) on the graph
// Pantelides' algorithm leaves: level by level from the highest derivatives
// down, each group of differentiated equations needs as many of the
// derivatives it involves to become algebraic unknowns ("dummies") as it has
// equations. A group with exactly as many candidates as equations makes them
// all dummies. A group with more leaves the choice of which candidates stay
// states to the run: a state set (Mattsson, Olsson and Elmqvist, 2000), since
// which choice is regular depends on where the solution is (a pendulum through
// the horizontal and through the bottom needs both x and y as states, each in
// its turn).

#include <cstdint>
#include <optional>
#include <vector>

#include "compiler/analysis/pantelides.h"

namespace cdpm::analysis {

inline constexpr std::uint32_t kNotInSet = UINT32_MAX;

struct DerivativeSet {
  std::uint32_t level = 0;                  // how many times its equations are differentiated
  std::vector<std::uint32_t> equations;     // the constraint rows
  std::vector<std::uint32_t> candidates;    // derivatives, of which equations.size() become dummies
  std::size_t state_count() const { return candidates.size() - equations.size(); }
};

struct DummySelection {
  std::vector<bool> dummy;             // per variable: a fixed dummy derivative
  std::vector<std::uint32_t> set_of;   // per variable: the state set it is a candidate of, or kNotInSet
  std::vector<DerivativeSet> fixed;    // the groups whose candidates are all dummies
  std::vector<DerivativeSet> sets;     // the groups the run chooses in
  // A variable is not integrated when its derivative is a dummy or a set candidate.
  bool Integrated(const DerivativeGraph& graph, std::uint32_t variable) const;
};

// None when a group has fewer derivatives than equations (no regular choice exists).
std::optional<DummySelection> SelectDummyDerivatives(const DerivativeGraph& graph);

}  // namespace cdpm::analysis
