// The MPI transport under mpirun (2 or more ranks): every rank runs the same
// checks and exits 1 when one fails, so mpirun fails. Expected values come
// from the formulas each rank uses to make its contribution.
//   mpi_transport_test             the checks
//   mpi_transport_test --bench N   rank 0 prints the seconds of one AllGather
//                                  of 4 doubles per rank, over N batches of 1000

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/system/mpi_transport.h"

namespace {

using cdpm::runtime::Transport;

int failures = 0;

// Call the transport before Expect, never inside its arguments: their order
// is unspecified, so `what` could read error() from before the call.
void Expect(bool condition, int rank, const std::string& what) {
  if (condition) return;
  std::fprintf(stderr, "rank %d: FAIL: %s\n", rank, what.c_str());
  ++failures;
}

double ValueOf(int rank, int index, int round) { return 1000.0 * rank + index + 0.25 + round * 1e6; }

// Rank r gives r + 2 values, except rank 1, which gives none.
int CountOf(int rank) { return rank == 1 ? 0 : rank + 2; }

void CheckAllGatherWithDifferentCounts(Transport& transport) {
  const int rank = transport.rank();
  std::vector<int> counts;
  for (int r = 0; r < transport.size(); ++r) counts.push_back(CountOf(r));
  for (int round = 0; round < 3; ++round) {
    std::vector<double> mine;
    for (int i = 0; i < CountOf(rank); ++i) mine.push_back(ValueOf(rank, i, round));
    std::vector<double> expected;
    for (int r = 0; r < transport.size(); ++r)
      for (int i = 0; i < CountOf(r); ++i) expected.push_back(ValueOf(r, i, round));
    std::vector<double> all(expected.size(), -1.0);
    bool gathered = transport.AllGather(mine, counts, all);
    Expect(gathered, rank, "AllGather with different counts: " + transport.error());
    Expect(all == expected, rank, "AllGather with different counts: values out of rank order in round " +
                                      std::to_string(round));
  }
  std::vector<int> zeros(transport.size(), 0);
  std::vector<double> none;
  bool gathered = transport.AllGather(none, zeros, none);
  Expect(gathered, rank, "AllGather of nothing: " + transport.error());
}

std::string BytesOf(int rank) {
  if (rank == 0) return {};
  if (rank == 1) {
    std::string megabyte(1 << 20, '\0');
    for (std::size_t i = 0; i < megabyte.size(); ++i) megabyte[i] = static_cast<char>((i * 7 + 3) % 251);
    return megabyte;
  }
  return std::string("rank\0", 5) + std::to_string(rank);
}

void CheckGatherBytes(Transport& transport, bool everyone_empty) {
  const int rank = transport.rank();
  const std::string label = everyone_empty ? "GatherBytes of nothing" : "GatherBytes";
  std::vector<std::string> per_rank{"left over"};
  bool gathered = transport.GatherBytes(everyone_empty ? std::string() : BytesOf(rank), per_rank);
  Expect(gathered, rank, label + ": " + transport.error());
  if (rank != 0) {
    Expect(per_rank.empty(), rank, label + ": a rank other than 0 received something");
    return;
  }
  Expect(per_rank.size() == static_cast<std::size_t>(transport.size()), rank, label + ": one string per rank");
  for (int r = 0; r < transport.size() && r < static_cast<int>(per_rank.size()); ++r)
    Expect(per_rank[r] == (everyone_empty ? std::string() : BytesOf(r)), rank,
           label + ": the bytes of rank " + std::to_string(r) + " (" + std::to_string(per_rank[r].size()) + " bytes)");
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The error path: calls every rank makes alike that the transport refuses
// before MPI sees them (MPI would read or write past the spans, or hang);
// afterwards the transport still works.
void CheckRefusals(Transport& transport) {
  const int rank = transport.rank();
  std::vector<int> counts(transport.size(), 1);
  std::vector<double> mine{1.0};
  std::vector<double> all(transport.size());
  std::vector<int> too_few(transport.size() - 1, 1);
  Expect(!transport.AllGather(mine, too_few, all), rank, "AllGather accepted too few counts");
  Expect(Contains(transport.error(), "counts for " + std::to_string(transport.size()) + " ranks"), rank,
         "too few counts: " + transport.error());
  std::vector<double> two{1.0, 2.0};
  Expect(!transport.AllGather(two, counts, all), rank, "AllGather accepted more values than its count");
  Expect(Contains(transport.error(), "gives 2 values, its count is 1"), rank, "more values: " + transport.error());
  std::vector<double> small(transport.size() - 1);
  Expect(!transport.AllGather(mine, counts, small), rank, "AllGather accepted too little room");
  Expect(Contains(transport.error(), "the counts add up to " + std::to_string(transport.size())), rank,
         "too little room: " + transport.error());
  std::vector<int> negative(transport.size(), -1);
  negative[rank] = 1;
  Expect(!transport.AllGather(mine, negative, all), rank, "AllGather accepted a negative count");
  Expect(Contains(transport.error(), "negative count -1"), rank, "negative count: " + transport.error());

  mine[0] = rank + 0.5;
  bool gathered = transport.AllGather(mine, counts, all);
  Expect(gathered, rank, "AllGather after refusals: " + transport.error());
  for (int r = 0; r < transport.size(); ++r) Expect(all[r] == r + 0.5, rank, "AllGather after refusals: values");
}

// Batches of 1000 calls: the mean, and the fastest batch, which a loaded
// machine (other processes on the cores) disturbs least.
void Bench(Transport& transport, int batches) {
  std::vector<int> counts(transport.size(), 4);
  std::vector<double> mine(4, transport.rank());
  std::vector<double> all(4 * transport.size());
  const int calls = 1000;
  for (int i = 0; i < calls; ++i) transport.AllGather(mine, counts, all);  // warm up
  double total = 0;
  double fastest = 1e300;
  for (int batch = 0; batch < batches; ++batch) {
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      if (!transport.AllGather(mine, counts, all)) Expect(false, transport.rank(), transport.error());
    std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    total += seconds.count();
    fastest = std::min(fastest, seconds.count());
  }
  if (transport.rank() == 0)
    std::printf("AllGather of 4 doubles per rank, %d ranks: %.3g s per call (mean of %d), %.3g s in the fastest "
                "batch of %d\n", transport.size(), total / (batches * calls), batches * calls, fastest / calls, calls);
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  auto session = cdpm::runtime::MpiSession::Start(error);
  if (!session) {
    std::fprintf(stderr, "cannot start MPI: %s\n", error.c_str());
    return 1;
  }
  auto transport = session->MakeTransport(error);
  if (!transport) {
    std::fprintf(stderr, "rank %d: no transport: %s\n", session->rank(), error.c_str());
    return 1;
  }
  const int rank = transport->rank();
  Expect(cdpm::runtime::LaunchedByMpirun(), rank, "LaunchedByMpirun under mpirun");
  Expect(cdpm::runtime::MpiBuilt(), rank, "MpiBuilt");
  Expect(transport->rank() == session->rank() && transport->size() == session->size(), rank,
         "the transport's rank and size are the session's");
  if (argc == 3 && std::string(argv[1]) == "--bench") {
    Bench(*transport, std::atoi(argv[2]));
  } else {
    Expect(transport->size() >= 2, rank, "run with 2 ranks or more");
    CheckAllGatherWithDifferentCounts(*transport);
    CheckGatherBytes(*transport, false);
    CheckGatherBytes(*transport, true);
    CheckRefusals(*transport);
  }
  transport.reset();
  session.reset();
  if (failures == 0 && rank == 0) std::printf("mpi_transport_test: every check passed\n");
  return failures == 0 ? 0 : 1;
}
