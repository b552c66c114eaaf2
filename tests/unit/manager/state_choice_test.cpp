// ChooseStates and ChoiceQuality on matrices whose answers are worked out by hand.

#include "runtime/model/state_choice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using cdpm::runtime::ChoiceQuality;
using cdpm::runtime::ChooseStates;
using cdpm::runtime::StateChoice;
using Columns = std::vector<std::size_t>;

TEST(StateChoice, PendulumPositionRowPicksTheLargerColumnAsDummy) {
  // G = (2x, 2y) at x = 0.6, y = -0.8: the dummy is y, whose pivot 0.8 is larger.
  const std::vector<double> g{1.2, -1.6};
  const StateChoice choice = ChooseStates(g, 1, 2, std::vector<int>{0, 0});
  EXPECT_EQ(choice.dummies, Columns{1});
  EXPECT_EQ(choice.states, Columns{0});
  EXPECT_NEAR(choice.quality, 0.8, 1e-15);  // |y| / L after scaling the row to unit length
  EXPECT_TRUE(choice.valid());
  EXPECT_NEAR(ChoiceQuality(g, 1, 2, Columns{0}), 0.6, 1e-15);
}

TEST(StateChoice, HorizontalPendulumHasOneValidDummy) {
  const std::vector<double> g{2, 0};
  const StateChoice choice = ChooseStates(g, 1, 2, std::vector<int>{0, 1});  // y preferred, but its pivot is 0
  EXPECT_EQ(choice.dummies, Columns{0});
  EXPECT_EQ(choice.states, Columns{1});
  EXPECT_DOUBLE_EQ(choice.quality, 1);
  EXPECT_EQ(ChoiceQuality(g, 1, 2, Columns{1}), 0);
}

TEST(StateChoice, PreferenceWinsAmongComparablePivotsOnly) {
  // 0.6 is at least half of 0.8: the preferred column 0 is the dummy.
  EXPECT_EQ(ChooseStates(std::vector<double>{0.6, 0.8}, 1, 2, std::vector<int>{1, 0}).dummies, Columns{0});
  // 0.3 is less than half of 0.9: the larger pivot wins whatever the preference.
  EXPECT_EQ(ChooseStates(std::vector<double>{0.3, 0.9}, 1, 2, std::vector<int>{1, 0}).dummies, Columns{1});
  // Just at the factor (0.5 of the largest) is still comparable.
  EXPECT_EQ(ChooseStates(std::vector<double>{0.5, 1.0}, 1, 2, std::vector<int>{1, 0}).dummies, Columns{0});
}

TEST(StateChoice, TiesGoToTheLowestColumn) {
  const std::vector<double> g{1, 1, 1};
  EXPECT_EQ(ChooseStates(g, 1, 3, std::vector<int>{0, 0, 0}).dummies, Columns{0});
  EXPECT_EQ(ChooseStates(g, 1, 3, std::vector<int>{0, 2, 2}).dummies, Columns{1});
  EXPECT_EQ(ChooseStates(g, 1, 3, std::vector<int>{0, 2, 2}).states, (Columns{0, 2}));
}

TEST(StateChoice, TwoRowsEliminateBeforeTheSecondPivot) {
  // Rows (3, 4, 0) and (0, 0, 5) scale to (0.6, 0.8, 0) and (0, 0, 1): the
  // first pivot is column 2 (1), the second column 1 (0.8), the state column 0.
  const std::vector<double> g{3, 4, 0, 0, 0, 5};
  const StateChoice choice = ChooseStates(g, 2, 3, std::vector<int>{0, 0, 0});
  EXPECT_EQ(choice.dummies, (Columns{1, 2}));
  EXPECT_EQ(choice.states, Columns{0});
  EXPECT_NEAR(choice.quality, 0.8, 1e-15);
  EXPECT_NEAR(ChoiceQuality(g, 2, 3, Columns{0, 2}), 0.6, 1e-15);
  EXPECT_EQ(ChoiceQuality(g, 2, 3, Columns{0, 1}), 0);
}

TEST(StateChoice, EliminationSeesWhatTheFirstPivotLeft) {
  // Rows (1, 1, 0) and (1, 1, e): after eliminating with column 0, column 1 of
  // the second row is 0 and only column 2 (e) is left, however large column 1 was.
  const double e = 1e-3;
  const std::vector<double> g{1, 1, 0, 1, 1, e};
  const StateChoice choice = ChooseStates(g, 2, 3, std::vector<int>{0, 0, 0});
  EXPECT_EQ(choice.dummies, (Columns{0, 2}));
  EXPECT_EQ(choice.states, Columns{1});
  // det of the scaled block [[1/sqrt2, 0], [1/n, e/n]], n = sqrt(2 + e^2).
  EXPECT_NEAR(choice.quality, e / std::sqrt(2.0) / std::sqrt(2 + e * e), 1e-15);
}

TEST(StateChoice, ScalingARowChangesNothing) {
  const std::vector<double> g{3, 4, 0, 0, 0, 5};
  const std::vector<double> scaled{3e6, 4e6, 0, 0, 0, 5e-6};
  const StateChoice a = ChooseStates(g, 2, 3, std::vector<int>{0, 0, 0});
  const StateChoice b = ChooseStates(scaled, 2, 3, std::vector<int>{0, 0, 0});
  EXPECT_EQ(a.dummies, b.dummies);
  EXPECT_NEAR(a.quality, b.quality, 1e-15);
}

TEST(StateChoice, SingularJacobiansHaveNoValidChoice) {
  // A zero row.
  const StateChoice zero = ChooseStates(std::vector<double>{0, 0}, 1, 2, std::vector<int>{0, 0});
  EXPECT_EQ(zero.quality, 0);
  EXPECT_FALSE(zero.valid());
  EXPECT_EQ(zero.dummies.size(), 1u);
  EXPECT_EQ(zero.states.size(), 1u);
  // Two parallel rows: every 2 x 2 block is singular.
  const StateChoice parallel = ChooseStates(std::vector<double>{1, 2, 3, 2, 4, 6}, 2, 3, std::vector<int>{0, 0, 0});
  EXPECT_FALSE(parallel.valid());
  EXPECT_EQ(parallel.dummies.size(), 2u);
  EXPECT_EQ(parallel.states.size(), 1u);
  // Nearly parallel, below the floor.
  const StateChoice nearly = ChooseStates(std::vector<double>{1, 1, 0, 1, 1, 1e-12}, 2, 3, std::vector<int>{0, 0, 0});
  EXPECT_FALSE(nearly.valid());
  EXPECT_GT(nearly.quality, 0);
}

TEST(StateChoice, NonFiniteJacobianHasNoValidChoice) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ChooseStates(std::vector<double>{1, nan}, 1, 2, std::vector<int>{0, 0}).valid());
  EXPECT_EQ(ChoiceQuality(std::vector<double>{1, nan}, 1, 2, Columns{0}), 0);
}

TEST(StateChoice, SquareJacobianMakesEveryCandidateADummy) {
  const StateChoice choice = ChooseStates(std::vector<double>{0, 2, 3, 0}, 2, 2, std::vector<int>{0, 0});
  EXPECT_EQ(choice.dummies, (Columns{0, 1}));
  EXPECT_TRUE(choice.states.empty());
  EXPECT_DOUBLE_EQ(choice.quality, 1);
}

}  // namespace
