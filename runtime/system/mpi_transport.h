#pragma once

// Systems across processes: the start-up of MPI and the Transport over it.
// The same declarations with and without MPI built (CDPM_WITH_MPI), so the
// driver needs no #ifdef: without MPI, MpiSession::Start refuses with
// kMpiNotBuilt. Only the runner's main thread calls MPI (MPI_THREAD_FUNNELED).

#include <memory>
#include <string>
#include <string_view>

#include "runtime/system/transport.h"

namespace cdpm::runtime {

inline constexpr std::string_view kMpiNotBuilt =
    "this cdpm was built without MPI: install libopenmpi-dev and openmpi-bin (scripts/bootstrap.sh does) and rebuild";

// True when mpirun (or another PMI launcher) started this process: the
// environment holds OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE.
bool LaunchedByMpirun();

// True when this cdpm was built with MPI.
bool MpiBuilt();

// MPI from MPI_Init_thread to MPI_Finalize: one per process, made once and
// destroyed last (every transport it made is destroyed before it).
class MpiSession {
 public:
  // Initialises MPI with MPI_THREAD_FUNNELED. Null, with `error` set, when MPI
  // is not built (kMpiNotBuilt), fails to initialise, or provides a lower
  // thread level (MPI is then finalised again).
  static std::unique_ptr<MpiSession> Start(std::string& error);
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // A transport over its own duplicate of MPI_COMM_WORLD, with MPI_ERRORS_RETURN
  // set on it so that every failure comes back as error() text. Collective:
  // every rank calls it. Null, with `error` set, when the duplicate fails.
  std::unique_ptr<Transport> MakeTransport(std::string& error);

  // Ends every rank at once (MPI_Abort on MPI_COMM_WORLD) with `exit_code`:
  // for a fatal error on one rank that the others cannot learn of through a
  // collective.
  [[noreturn]] void AbortAllRanks(int exit_code);

 private:
  MpiSession(int rank, int size) : rank_(rank), size_(size) {}
  int rank_;
  int size_;
};

}  // namespace cdpm::runtime
