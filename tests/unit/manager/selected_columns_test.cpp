// --vars: the column patterns, and the layout another observer is handed.
#include "runtime/output/selected_columns.h"

#include <gtest/gtest.h>

namespace cdpm::runtime {
namespace {

TEST(ColumnPattern, StarStandsForAnyTextAndEverythingElseForItself) {
  EXPECT_TRUE(MatchesColumnPattern("T[*]", "T[0]"));
  EXPECT_TRUE(MatchesColumnPattern("T[*]", "T[12]"));
  EXPECT_FALSE(MatchesColumnPattern("T[*]", "T2[0]"));
  EXPECT_FALSE(MatchesColumnPattern("T[*]", "T[0].x"));
  EXPECT_TRUE(MatchesColumnPattern("pend.*", "pend.theta"));
  EXPECT_FALSE(MatchesColumnPattern("pend.*", "pendulum.theta"));
  EXPECT_TRUE(MatchesColumnPattern("*", ""));
  EXPECT_TRUE(MatchesColumnPattern("**x", "x"));
  EXPECT_TRUE(MatchesColumnPattern("theta", "theta"));
  EXPECT_FALSE(MatchesColumnPattern("theta", "theta2"));
  EXPECT_FALSE(MatchesColumnPattern("", "x"));
}

TEST(ColumnPattern, BacktracksToTheLastStar) {
  EXPECT_TRUE(MatchesColumnPattern("a*ab", "aaab"));
  EXPECT_TRUE(MatchesColumnPattern("*.*.x", "plant.motor.x"));
  EXPECT_FALSE(MatchesColumnPattern("*.*.x", "plant.x"));
  EXPECT_TRUE(MatchesColumnPattern("a*b*c", "axxbyybzzc"));
  EXPECT_FALSE(MatchesColumnPattern("a*b*c", "axxbyyb"));
}

class RecordingObserver final : public SimulationObserver {
 public:
  void OnStart(const ResultLayout& layout, double) override { layout_ = &layout; }
  bool OnRow(double) override {
    for (const double* value : layout_->values) row.push_back(*value);
    return true;
  }
  bool OnEnd(const RunOutcome&) override { return true; }
  const ResultLayout* layout_ = nullptr;
  std::vector<double> row;
};

TEST(SelectedColumns, HandsOnTheChosenColumnsInTheOrderChosen) {
  const double a = 1, b = 2, c = 3;
  const ResultLayout layout{{"a", "b", "c"}, {&a, &b, &c}};
  RecordingObserver inner;
  SelectedColumns selected(inner, {2, 0});
  selected.OnStart(layout, 1);
  ASSERT_NE(inner.layout_, nullptr);
  EXPECT_EQ(inner.layout_->names, (std::vector<std::string>{"c", "a"}));
  EXPECT_TRUE(selected.OnRow(0));
  EXPECT_EQ(inner.row, (std::vector<double>{3, 1}));
}

}  // namespace
}  // namespace cdpm::runtime
