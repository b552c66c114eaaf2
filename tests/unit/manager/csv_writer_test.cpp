#include "runtime/output/csv_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "compiler/link/refusal_diagnostic.h"
#include "runtime/output/output_sink.h"

namespace cdpm::runtime {
namespace {

// The refusal as the user reads it.
std::string Worded(const MaybeRefusal& refusal) { return refusal ? link::WordRefusal(*refusal).message : ""; }

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class CsvWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/cdpm-csv-test-XXXXXX";
    const int fd = mkstemp(name);
    ASSERT_GE(fd, 0);
    close(fd);
    path_ = name;
  }
  void TearDown() override { unlink(path_.c_str()); }

  // Writes rows of (time, a, b) and ends the run with `outcome`.
  std::string Write(const std::vector<std::array<double, 3>>& rows, const RunOutcome& outcome) {
    OutputSink sink;
    EXPECT_FALSE(sink.Open(path_));
    CsvWriter writer(sink);
    double a = 0, b = 0;
    const ResultLayout layout{{"pend.theta", "T[0]"}, {&a, &b}};
    writer.OnStart(layout, 1);
    for (const std::array<double, 3>& row : rows) {
      a = row[1];
      b = row[2];
      EXPECT_TRUE(writer.OnRow(row[0]));
    }
    EXPECT_TRUE(writer.OnEnd(outcome));
    return ReadFile(path_);
  }

  std::string path_;
};

// The expected texts are Python's repr of the same doubles (the shortest decimal
// that reads back), less the ".0" repr adds to whole numbers.
TEST_F(CsvWriterTest, HeaderThenRowsWithTheShortestRoundTripDecimals) {
  const double third = 1.0 / 3.0;
  const std::string text =
      Write({{0, 0.1, -0.0}, {0.01, third, 1e-300}, {1, 123456789012345678.0, -2.5e17}, {0.0105, 1e-5, 0.0001}}, {});
  const std::string expected = "time,pend.theta,T[0]\n"
                               "0,0.1,-0\n"
                               "0.01,0.3333333333333333,1e-300\n"
                               "1,1.2345678901234568e+17,-2.5e+17\n"
                               "0.0105,1e-05,0.0001\n";
  EXPECT_EQ(text, expected);
}

TEST_F(CsvWriterTest, FailedRunEndsWithACommentNamingTheFailure) {
  RunOutcome failed;
  failed.end = RunEnd::SolverFailed;
  failed.failure = {"CvodeBDF", 3.25, "convergence test failures", ""};
  const std::string text = Write({{0, 1, 2}}, failed);
  EXPECT_EQ(text, "time,pend.theta,T[0]\n0,1,2\n# run failed: CvodeBDF failed at t = 3.25: convergence test failures\n");
}

TEST_F(CsvWriterTest, InterruptedRunSaysSo) {
  RunOutcome interrupted;
  interrupted.end = RunEnd::Interrupted;
  interrupted.time_reached = 0.5;
  EXPECT_EQ(Write({}, interrupted), "time,pend.theta,T[0]\n# run interrupted at t = 0.5\n");
  interrupted.signal = SIGTERM;
  EXPECT_EQ(Write({}, interrupted), "time,pend.theta,T[0]\n# run interrupted at t = 0.5 by SIGTERM\n");
}

TEST(OutputSink, ReportsAFullDevice) {
  OutputSink sink;
  ASSERT_FALSE(sink.Open("/dev/full"));
  EXPECT_FALSE(sink.Write("time\n"));
  EXPECT_EQ(sink.error(), "cannot write results to '/dev/full': No space left on device");
}

TEST(OutputSink, ChecksWritabilityWithoutCreatingTheFile) {
  EXPECT_EQ(Worded(OutputSink::CheckWritable("/tmp")), "cannot write results to '/tmp': it is a directory");
  EXPECT_EQ(Worded(OutputSink::CheckWritable("/no/such/dir/out.csv")),
            "cannot write results to '/no/such/dir/out.csv': the folder '/no/such/dir' does not exist");
  const MaybeRefusal plot = OutputSink::CheckWritable("/no/p.svg", "the plot");
  ASSERT_TRUE(plot);
  EXPECT_EQ(plot->kind, RefusalKind::OutputFolderMissing);
  EXPECT_EQ(plot->folder, "/no");
  EXPECT_EQ(Worded(plot),
            "cannot write the plot to '/no/p.svg': the folder '/no' does not exist");
  const std::string fresh = "/tmp/cdpm-never-created-" + std::to_string(getpid()) + ".csv";
  EXPECT_FALSE(OutputSink::CheckWritable(fresh));
  EXPECT_NE(access(fresh.c_str(), F_OK), 0);
}

TEST(OutputSink, WriteErrorStopsTheCsvWriter) {
  OutputSink sink;
  ASSERT_FALSE(sink.Open("/dev/full"));
  CsvWriter writer(sink);
  double value = 1;
  const ResultLayout layout{{"x"}, {&value}};
  writer.OnStart(layout, 1);
  EXPECT_FALSE(writer.OnRow(0));
  EXPECT_NE(writer.error().find("No space left on device"), std::string::npos);
}

}  // namespace
}  // namespace cdpm::runtime
