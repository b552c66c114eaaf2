#include "runtime/system/mpi_transport.h"

#include <cstdlib>
#include <limits>
#include <vector>

#include <fmt/format.h>

#if CDPM_HAVE_MPI
#include <mpi.h>
#endif

namespace cdpm::runtime {

bool LaunchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_SIZE") != nullptr;
}

bool MpiBuilt() { return CDPM_HAVE_MPI != 0; }

#if CDPM_HAVE_MPI

namespace {

std::string Describe(const char* call, int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return fmt::format("{} failed (MPI error {})", call, code);
  return fmt::format("{} failed: {}", call, std::string_view(text, length));
}

// Owns its communicator; MPI_ERRORS_RETURN is set on it by MakeTransport.
// AllGather's refusals are each rank's own: every rank passes the same counts
// (transport.h), so a refusal is every rank's and none waits in MPI.
class MpiTransport final : public Transport {
 public:
  MpiTransport(MPI_Comm communicator, int rank, int size) : communicator_(communicator), rank_(rank), size_(size) {}
  ~MpiTransport() override {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Comm_free(&communicator_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string error() const override { return error_; }

  bool AllGather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) override {
    if (counts.size() != static_cast<std::size_t>(size_))
      return Fail(fmt::format("AllGather: {} counts for {} ranks", counts.size(), size_));
    if (mine.size() != static_cast<std::size_t>(counts[rank_]))
      return Fail(
          fmt::format("AllGather: rank {} gives {} values, its count is {}", rank_, mine.size(), counts[rank_]));
    std::vector<int> displacements;
    if (!Displacements(counts, displacements, "AllGather")) return false;
    if (all.size() != static_cast<std::size_t>(displacements.back() + counts.back()))
      return Fail(fmt::format("AllGather: room for {} values, the counts add up to {}", all.size(),
                              displacements.back() + counts.back()));
    return Check("MPI_Allgatherv",
                 MPI_Allgatherv(mine.data(), counts[rank_], MPI_DOUBLE, all.data(), counts.data(),
                                displacements.data(), MPI_DOUBLE, communicator_));
  }

  bool GatherBytes(std::string_view mine, std::vector<std::string>& per_rank) override {
    per_rank.clear();
    // Every rank learns every size, so every rank refuses alike (a part too
    // large, sent as -1, or a total too large for MPI) and none is left
    // waiting in MPI_Gatherv.
    int my_size = mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())
                      ? -1
                      : static_cast<int>(mine.size());
    std::vector<int> sizes(size_);
    if (!Check("MPI_Allgather", MPI_Allgather(&my_size, 1, MPI_INT, sizes.data(), 1, MPI_INT, communicator_)))
      return false;
    for (int r = 0; r < size_; ++r)
      if (sizes[r] < 0) return Fail(fmt::format("GatherBytes: rank {} gives more bytes than MPI can send at once", r));
    std::vector<int> displacements;
    if (!Displacements(sizes, displacements, "GatherBytes")) return false;
    std::string bytes;
    if (rank_ == 0) bytes.resize(static_cast<std::size_t>(displacements.back() + sizes.back()));
    if (!Check("MPI_Gatherv", MPI_Gatherv(mine.data(), my_size, MPI_CHAR, bytes.data(), sizes.data(),
                                          displacements.data(), MPI_CHAR, 0, communicator_)))
      return false;
    for (int r = 0; r < (rank_ == 0 ? size_ : 0); ++r) per_rank.push_back(bytes.substr(displacements[r], sizes[r]));
    return true;
  }

 private:
  bool Fail(std::string text) {
    error_ = std::move(text);
    return false;
  }
  bool Check(const char* call, int code) { return code == MPI_SUCCESS || Fail(Describe(call, code)); }
  // Where each rank's part starts; false when a count is negative or the
  // total does not fit MPI's int.
  bool Displacements(std::span<const int> counts, std::vector<int>& displacements, const char* what) {
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      if (counts[r] < 0) return Fail(fmt::format("{}: rank {} has the negative count {}", what, r, counts[r]));
      displacements.push_back(static_cast<int>(total));
      total += counts[r];
      if (total > std::numeric_limits<int>::max())
        return Fail(fmt::format("{}: {} elements in all, more than MPI can gather at once", what, total));
    }
    return true;
  }

  MPI_Comm communicator_;
  int rank_;
  int size_;
  std::string error_;
};

}  // namespace

std::unique_ptr<MpiSession> MpiSession::Start(std::string& error) {
  int provided = 0;
  int code = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (code != MPI_SUCCESS) {
    error = Describe("MPI_Init_thread", code);
    return nullptr;
  }
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    error = fmt::format("this MPI provides thread level {}, below MPI_THREAD_FUNNELED ({})", provided,
                        MPI_THREAD_FUNNELED);
    return nullptr;
  }
  int rank = 0;
  int size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiSession>(new MpiSession(rank, size));
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::unique_ptr<Transport> MpiSession::MakeTransport(std::string& error) {
  MPI_Comm communicator = MPI_COMM_NULL;
  int code = MPI_Comm_dup(MPI_COMM_WORLD, &communicator);
  if (code != MPI_SUCCESS) {
    error = Describe("MPI_Comm_dup", code);
    return nullptr;
  }
  code = MPI_Comm_set_errhandler(communicator, MPI_ERRORS_RETURN);
  if (code != MPI_SUCCESS) {
    MPI_Comm_free(&communicator);
    error = Describe("MPI_Comm_set_errhandler", code);
    return nullptr;
  }
  return std::make_unique<MpiTransport>(communicator, rank_, size_);
}

void MpiSession::AbortAllRanks(int exit_code) {
  MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::_Exit(exit_code);  // MPI_Abort does not return; this tells the compiler so
}

#else

std::unique_ptr<MpiSession> MpiSession::Start(std::string& error) {
  error = kMpiNotBuilt;
  return nullptr;
}

// Without MPI no session exists (Start refuses), so these are never reached.
MpiSession::~MpiSession() = default;
std::unique_ptr<Transport> MpiSession::MakeTransport(std::string& error) {
  error = kMpiNotBuilt;
  return nullptr;
}
void MpiSession::AbortAllRanks(int exit_code) { std::_Exit(exit_code); }

#endif

}  // namespace cdpm::runtime
