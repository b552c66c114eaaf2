// Pantelides' algorithm and the dummy-derivative selection on hand-built
// bipartite graphs whose answers are known from the literature: the
// Cartesian pendulum (index 3; Pantelides 1988, Mattsson and Söderlind 1993)
// and an index-2 system with one choice only.

#include <gtest/gtest.h>

#include "compiler/analysis/dummy_derivatives.h"
#include "compiler/analysis/pantelides.h"

namespace cdpm::analysis {
namespace {

struct PendulumGraph {
  DerivativeGraph graph;
  std::uint32_t x, dx, y, dy, vx, dvx, vy, dvy, lam;
};

// Unknowns 0..4: x, y, vx, vy (states), lam. Equations: x' = vx, y' = vy,
// vx' = -lam x, vy' = -lam y - g, 0 = x^2 + y^2 - L^2.
PendulumGraph Pendulum() {
  PendulumGraph p;
  DerivativeGraph& g = p.graph;
  p.x = g.AddVariable(0, 0), p.dx = g.Differentiate(p.x);
  p.y = g.AddVariable(1, 0), p.dy = g.Differentiate(p.y);
  p.vx = g.AddVariable(2, 0), p.dvx = g.Differentiate(p.vx);
  p.vy = g.AddVariable(3, 0), p.dvy = g.Differentiate(p.vy);
  p.lam = g.AddVariable(4, 0);
  g.incidence = {{p.dx, p.vx}, {p.dy, p.vy}, {p.x, p.dvx, p.lam}, {p.y, p.dvy, p.lam}, {p.x, p.y}};
  g.derivative_of_equation.assign(5, kNoDerivative);
  g.integral_of_equation.assign(5, kNoDerivative);
  return p;
}

TEST(Pantelides, PendulumDifferentiatesTheConstraintTwiceAndThePositionEquationsOnce) {
  PendulumGraph p = Pendulum();
  PantelidesResult result = RunPantelides(p.graph, 100);
  ASSERT_TRUE(result.converged);
  std::vector<std::uint32_t> times(5, 0);
  for (std::uint32_t e = 0; e < 5; ++e) {
    for (std::uint32_t at = p.graph.derivative_of_equation[e]; at != kNoDerivative;
         at = p.graph.derivative_of_equation[at]) {
      ++times[e];
    }
  }
  EXPECT_EQ(times, (std::vector<std::uint32_t>{1, 1, 0, 0, 2}));
  // Second derivatives of the positions, nothing else new.
  EXPECT_EQ(p.graph.variable_count(), 11u);
  EXPECT_NE(p.graph.derivative_of_variable[p.dx], kNoDerivative);
  EXPECT_NE(p.graph.derivative_of_variable[p.dy], kNoDerivative);
  EXPECT_EQ(p.graph.derivative_of_variable[p.dvx], kNoDerivative);
  // Every equation's highest form is matched to a distinct highest derivative.
  std::vector<bool> matched(p.graph.equation_count(), false);
  std::size_t count = 0;
  for (std::uint32_t v = 0; v < p.graph.variable_count(); ++v) {
    std::uint32_t e = result.equation_of_variable[v];
    if (e == kNoDerivative) continue;
    EXPECT_TRUE(p.graph.highest(v));
    EXPECT_EQ(p.graph.derivative_of_equation[e], kNoDerivative);
    EXPECT_FALSE(matched[e]);
    matched[e] = true;
    ++count;
  }
  EXPECT_EQ(count, 5u);
  // Step 1 finds the constraint involves no highest derivative; step 2 that its
  // derivative competes with x' = vx and y' = vy for x' and y'.
  ASSERT_EQ(result.steps.size(), 2u);
  EXPECT_EQ(result.steps[0].equation, 4u);
  EXPECT_TRUE(result.steps[0].variables.empty());
  EXPECT_EQ(result.steps[1].variables, (std::vector<std::uint32_t>{p.dx, p.dy}));
}

TEST(Pantelides, StopsAtTheDifferentiationLimit) {
  PendulumGraph p = Pendulum();
  EXPECT_FALSE(RunPantelides(p.graph, 2).converged);
}

TEST(DummyDerivatives, PendulumLeavesOneStateOfEachLevelToTheRun) {
  PendulumGraph p = Pendulum();
  ASSERT_TRUE(RunPantelides(p.graph, 100).converged);
  std::optional<DummySelection> selection = SelectDummyDerivatives(p.graph);
  ASSERT_TRUE(selection);
  EXPECT_TRUE(selection->fixed.empty());
  ASSERT_EQ(selection->sets.size(), 2u);
  // Accelerations: 3 equations (both differentiated position equations and the
  // twice-differentiated constraint) over x'', y'', vx', vy'.
  const DerivativeSet& accelerations = selection->sets[0];
  EXPECT_EQ(accelerations.level, 2u);
  EXPECT_EQ(accelerations.equations.size(), 3u);
  EXPECT_EQ(accelerations.candidates.size(), 4u);
  EXPECT_EQ(accelerations.state_count(), 1u);
  // Velocities: the once-differentiated constraint over x', y'.
  const DerivativeSet& velocities = selection->sets[1];
  EXPECT_EQ(velocities.candidates, (std::vector<std::uint32_t>{p.dx, p.dy}));
  EXPECT_EQ(velocities.state_count(), 1u);
  // Nothing is integrated for certain: x, y, vx, vy all depend on the choice.
  for (std::uint32_t v : {p.x, p.y, p.vx, p.vy}) EXPECT_FALSE(selection->Integrated(p.graph, v));
}

TEST(DummyDerivatives, ForcedChoiceIsFixed) {
  // x' = -z, 0 = x - sin t: index 2, x' must be the dummy.
  DerivativeGraph g;
  std::uint32_t x = g.AddVariable(0, 0), dx = g.Differentiate(x), z = g.AddVariable(1, 0);
  g.incidence = {{dx, z}, {x}};
  g.derivative_of_equation.assign(2, kNoDerivative);
  g.integral_of_equation.assign(2, kNoDerivative);
  ASSERT_TRUE(RunPantelides(g, 100).converged);
  EXPECT_EQ(g.Level(g.derivative_of_equation[1]), 1u);
  std::optional<DummySelection> selection = SelectDummyDerivatives(g);
  ASSERT_TRUE(selection);
  EXPECT_TRUE(selection->sets.empty());
  ASSERT_EQ(selection->fixed.size(), 1u);
  EXPECT_TRUE(selection->dummy[dx]);
  EXPECT_FALSE(selection->Integrated(g, x));
}

}  // namespace
}  // namespace cdpm::analysis
