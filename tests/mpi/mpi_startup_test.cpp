// The start-up calls the driver makes before it knows whether to start MPI,
// in this build (with MPI or without: CDPM_HAVE_MPI).

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/system/mpi_transport.h"

namespace cdpm::runtime {
namespace {

// Clears the launchers' variables for one test and puts them back after.
class MpiStartupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kLauncherVariables) {
      if (const char* value = std::getenv(name)) saved_.emplace_back(name, value);
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (const char* name : kLauncherVariables) unsetenv(name);
    for (const auto& [name, value] : saved_) setenv(name.c_str(), value.c_str(), 1);
  }
  static constexpr const char* kLauncherVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"};
  std::vector<std::pair<std::string, std::string>> saved_;
};

TEST_F(MpiStartupTest, NoLauncherVariableMeansNotLaunchedByMpirun) { EXPECT_FALSE(LaunchedByMpirun()); }

TEST_F(MpiStartupTest, EachLauncherVariableMeansLaunchedByMpirun) {
  for (const char* name : kLauncherVariables) {
    setenv(name, "2", 1);
    EXPECT_TRUE(LaunchedByMpirun()) << name;
    unsetenv(name);
  }
}

TEST_F(MpiStartupTest, MpiBuiltSaysHowThisCdpmWasConfigured) { EXPECT_EQ(MpiBuilt(), CDPM_HAVE_MPI == 1); }

#if !CDPM_HAVE_MPI
TEST_F(MpiStartupTest, WithoutMpiTheSessionRefusesWithHowToGetIt) {
  std::string error;
  EXPECT_EQ(MpiSession::Start(error), nullptr);
  EXPECT_EQ(error,
            "this cdpm was built without MPI: install libopenmpi-dev and openmpi-bin (scripts/bootstrap.sh does) and "
            "rebuild");
}
#endif

}  // namespace
}  // namespace cdpm::runtime
