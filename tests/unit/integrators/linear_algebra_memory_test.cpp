// The dense matrices each algorithm would allocate, checked against the
// memory available before a run, and allocation failures as a typed status.

#include "runtime/integrators/linear_algebra_memory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <limits>

#include "runtime/integrators/builtin_algorithms.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/integrators/sundials_support.h"

namespace cdpm::runtime {
namespace {

using ::testing::HasSubstr;

TEST(DenseMatrixMemory, CountsEachAlgorithmsMatrices) {
  // 20,000 unknowns: one matrix is 20000^2 * 8 = 3.2e9 bytes.
  EXPECT_EQ(DenseMatrixBytes(Rosenbrock4Info(), 20000, false), 3ull * 3200000000ull);
  EXPECT_EQ(DenseMatrixBytes(CvodeBdfInfo(), 20000, false), 2ull * 3200000000ull);
  EXPECT_EQ(DenseMatrixBytes(IdaInfo(), 20000, false), 3200000000ull);
  EXPECT_EQ(DenseMatrixBytes(CvodeBdfInfo(), 20000, true), 0u);  // KLU instead
  EXPECT_EQ(DenseMatrixBytes(DormandPrinceInfo(), 20000, false), 0u);
  EXPECT_EQ(DenseMatrixBytes(RungeKutta4Info(), 20000, false), 0u);
  // 2^40 unknowns overflow 64 bits and saturate rather than wrap to a small number.
  EXPECT_EQ(DenseMatrixBytes(IdaInfo(), std::size_t{1} << 40, false), std::numeric_limits<std::uint64_t>::max());
}

TEST(DenseMatrixMemory, RefusesWhatDoesNotFitAndNamesTheBytes) {
  EXPECT_FALSE(CheckDenseMatrixMemory(Rosenbrock4Info(), "model 'M'", 100, false, 240000));
  const std::optional<std::string> error = CheckDenseMatrixMemory(Rosenbrock4Info(), "model 'M'", 100, false, 239999);
  ASSERT_TRUE(error);
  EXPECT_THAT(*error, HasSubstr("model 'M' has 100 unknowns, and Rosenbrock4 keeps 3 dense 100 x 100 matrices"));
  EXPECT_THAT(*error, HasSubstr("240000 bytes, more than the 239999 bytes of memory available"));
  EXPECT_THAT(*error, HasSubstr("--solver CvodeBDF"));
}

TEST(DenseMatrixMemory, AvailableMemoryFollowsTheAddressSpaceLimit) {
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &saved), 0);
  EXPECT_GT(AvailableMemoryBytes(), 0u);
  // Lowering the soft limit (and restoring it) is allowed without privileges.
  rlimit lowered = saved;
  lowered.rlim_cur = saved.rlim_max == RLIM_INFINITY ? (rlim_t{64} << 40) : saved.rlim_max - 1;
  ASSERT_EQ(setrlimit(RLIMIT_AS, &lowered), 0);
  const std::uint64_t available = AvailableMemoryBytes();
  ASSERT_EQ(setrlimit(RLIMIT_AS, &saved), 0);
  EXPECT_LE(available, lowered.rlim_cur);
}

TEST(OutOfMemory, IsATypedFailureWithTheTime) {
  const Status status = OutOfMemory(Rosenbrock4Info(), 1.5, "while stepping");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.failure().kind, FailureKind::OutOfMemory);
  EXPECT_EQ(status.failure().reason, "out of memory (while stepping)");
  EXPECT_EQ(status.failure().time, 1.5);
  EXPECT_THAT(status.failure().remedy, HasSubstr("CvodeBDF"));
  // CvodeBDF itself is not told to use CvodeBDF.
  EXPECT_THAT(OutOfMemory(CvodeBdfInfo(), 0, "x").failure().remedy, ::testing::Not(HasSubstr("CvodeBDF")));
}

TEST(OutOfMemory, SundialsMemoryFailuresAreOutOfMemory) {
  const sundials_support::CallbackRecord record;
  const Status solve = sundials_support::SolveFailureStatus(CvodeBdfInfo(), 2, sundials_support::SolveFailure::kOutOfMemory,
                                                            "CV_MEM_FAIL", record, 500, {"", "", ""});
  EXPECT_EQ(solve.failure().kind, FailureKind::OutOfMemory);
  EXPECT_EQ(solve.failure().time, 2);
  sundials_support::SetupCheck check(CvodeBdfInfo(), 0, [](long) -> char* { return nullptr; });
  check.NotNull(nullptr, "SUNDenseMatrix");
  EXPECT_EQ(check.status().failure().kind, FailureKind::OutOfMemory);
  EXPECT_EQ(check.status().failure().reason, "out of memory (SUNDenseMatrix returned null)");
}

}  // namespace
}  // namespace cdpm::runtime
