#include "runtime/manager/time_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "compiler/link/refusal_diagnostic.h"

namespace cdpm::runtime {
namespace {

TimeGrid MakeGrid(TimingSettings settings) {
  TimeGrid grid;
  const MaybeRefusal refusal = TimeGrid::Make(settings, grid);
  EXPECT_FALSE(refusal) << link::WordRefusal(*refusal).message;
  return grid;
}

// The refusal as the user reads it.
std::string GridError(TimingSettings settings) {
  TimeGrid grid;
  const MaybeRefusal refusal = TimeGrid::Make(settings, grid);
  return refusal ? link::WordRefusal(*refusal).message : "";
}

TEST(TimeGrid, RefusesBySettingWithTheValueRefused) {
  TimeGrid grid;
  const MaybeRefusal step = TimeGrid::Make({-0.5, 100, 1, 0}, grid);
  ASSERT_TRUE(step);
  EXPECT_EQ(step->kind, RefusalKind::TimeStepNotPositive);
  EXPECT_EQ(step->value, -0.5);
  const MaybeRefusal cycle = TimeGrid::Make({0.003, 100, 1, 0}, grid);
  ASSERT_TRUE(cycle);
  EXPECT_EQ(cycle->kind, RefusalKind::CycleNotWholeSteps);
  EXPECT_EQ(cycle->value, 0.01);
  EXPECT_EQ(cycle->bound, 0.003);
  const MaybeRefusal output = TimeGrid::Make({0.001, 100, 1, 0.0015}, grid);
  ASSERT_TRUE(output);
  EXPECT_EQ(output->kind, RefusalKind::OutputStepNotWholeSteps);
  EXPECT_EQ(link::WordRefusal(*output).id, DiagnosticId::GridOutputStepNotWholeSteps);
}

TEST(TimeGrid, WholeNumberOfStepsEndsExactlyAtStopTime) {
  const TimeGrid grid = MakeGrid({0.001, 100, 10, 0});
  EXPECT_EQ(grid.step_count(), 10000);
  EXPECT_EQ(grid.Time(10000), 10.0);
  EXPECT_EQ(grid.Time(5000), 5.0);
  EXPECT_EQ(grid.steps_per_cycle(), 10);
  EXPECT_EQ(grid.steps_per_output(), 10);  // the default output step is one cycle
}

TEST(TimeGrid, LastStepIsShortenedToStopTime) {
  const TimeGrid grid = MakeGrid({0.001, 100, 0.0255, 0});
  EXPECT_EQ(grid.step_count(), 26);
  EXPECT_DOUBLE_EQ(grid.Time(25), 0.025);
  EXPECT_EQ(grid.Time(26), 0.0255);
}

TEST(TimeGrid, CycleMustHoldWholeTimeSteps) {
  EXPECT_EQ(MakeGrid({0.001, 1000, 1, 0}).steps_per_cycle(), 1);
  EXPECT_EQ(MakeGrid({0.0001, 100, 1, 0}).steps_per_cycle(), 100);
  EXPECT_NE(GridError({0.003, 100, 1, 0}).find("whole number of TimeSteps"), std::string::npos);
  EXPECT_NE(GridError({0.01, 1000, 1, 0}).find("whole number of TimeSteps"), std::string::npos);
}

TEST(TimeGrid, OutputStepMustBeAMultipleOfTimeStep) {
  EXPECT_EQ(MakeGrid({0.001, 100, 1, 0.003}).steps_per_output(), 3);
  EXPECT_EQ(MakeGrid({0.001, 100, 1, 0.1}).steps_per_output(), 100);  // 0.1/0.001 is 100 within rounding
  EXPECT_EQ(GridError({0.001, 100, 1, 0.0015}), "the output step 0.0015 s is not a multiple of TimeStep (0.001 s)");
  EXPECT_NE(GridError({0.001, 100, 1, 0.0005}).find("not a multiple"), std::string::npos);
  EXPECT_NE(GridError({0.001, 100, 1, -1}).find("positive"), std::string::npos);
}

TEST(TimeGrid, RejectsMeaninglessSettings) {
  EXPECT_NE(GridError({0, 100, 1, 0}).find("TimeStep"), std::string::npos);
  EXPECT_NE(GridError({-0.001, 100, 1, 0}).find("TimeStep"), std::string::npos);
  EXPECT_NE(GridError({0.001, 0, 1, 0}).find("fs"), std::string::npos);
  EXPECT_NE(GridError({0.001, 100, std::nan(""), 0}).find("StopTime"), std::string::npos);
  EXPECT_NE(GridError({0.001, 100, -1, 0}).find("StopTime"), std::string::npos);
  EXPECT_NE(GridError({1e-9, 1e9, 1e10, 0}).find("too many"), std::string::npos);
}

// The expected doubles are the decimal literals: the nearest double to k times TimeStep's decimal.
TEST(TimeGrid, StepTimesAreTheNearestDoublesToTheDecimalProducts) {
  const TimeGrid grid = MakeGrid({0.0005, 100, 100, 0});
  EXPECT_EQ(grid.Time(21), 0.0105);
  EXPECT_EQ(MakeGrid({0.001, 100, 10, 0}).Time(350), 0.35);  // 350 * 0.001 is 0.35000000000000003 in floating point
  EXPECT_EQ(MakeGrid({0.1, 10, 10, 0}).Time(3), 0.3);
  EXPECT_EQ(MakeGrid({0.0001, 100, 10, 0}).Time(7), 0.0007);
  // A step with no short decimal (1/3) is multiplied in floating point.
  const TimeGrid thirds = MakeGrid({1.0 / 3.0, 1, 10, 0});
  EXPECT_EQ(thirds.Time(4), 4 * (1.0 / 3.0));
  EXPECT_EQ(thirds.cycle_period(), 1.0);
}

TEST(TimeGrid, ZeroStopTimeHasNoSteps) { EXPECT_EQ(MakeGrid({0.001, 100, 0, 0}).step_count(), 0); }

}  // namespace
}  // namespace cdpm::runtime
