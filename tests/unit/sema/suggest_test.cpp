#include "compiler/sema/suggest.h"

#include <gtest/gtest.h>

namespace cdpm::sema {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);  // the textbook example: k->s, e->i, +g
  EXPECT_EQ(EditDistance("thetta", "theta"), 1u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("same", "same"), 0u);
}

TEST(BestSuggestion, PicksTheNearestVisibleName) {
  EXPECT_EQ(BestSuggestion("thetta", {"phi", "theta", "dtheta", "dphi"}), "theta");
  EXPECT_EQ(BestSuggestion("dphii", {"phi", "theta", "dtheta", "dphi"}), "dphi");
}

TEST(BestSuggestion, PrefersACaseOnlyDifference) {
  // "timestep" is two case changes from "TimeStep" but one real edit from "timestop".
  EXPECT_EQ(BestSuggestion("timestep", {"timestop", "TimeStep"}), "TimeStep");
  EXPECT_EQ(BestSuggestion("dormandprince", {"DormandPrince", "CashKarp"}), "DormandPrince");
}

TEST(BestSuggestion, CountsTwoSwappedNeighboursAsOneEdit) {
  // Two substitutions away from both, but one swap from "--stop".
  EXPECT_EQ(BestSuggestion("--stpo", {"--step", "--stop"}), "--stop");
  EXPECT_EQ(BestSuggestion("thteta", {"theta", "thetas"}), "theta");
}

TEST(BestSuggestion, StaysSilentWhenNothingIsClose) {
  EXPECT_EQ(BestSuggestion("velocity", {"theta", "phi"}), "");
  EXPECT_EQ(BestSuggestion("x", {}), "");
  EXPECT_EQ(SuggestionSuffix("velocity", {"theta"}), "");
}

TEST(BestSuggestion, HandlesAHugeIdentifierQuickly) {
  std::string huge(100'000, 'a');
  EXPECT_EQ(BestSuggestion(huge, {"a", "ab", "theta"}), "");
}

TEST(SuggestionSuffix, IsWordedAsTheCliSpecShows) {
  EXPECT_EQ("unknown variable 'thetta'" + SuggestionSuffix("thetta", {"theta"}),
            "unknown variable 'thetta'; did you mean 'theta'?");
}

}  // namespace
}  // namespace cdpm::sema
