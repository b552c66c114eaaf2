#pragma once

// How the applications of a system meet at a synchronisation instant: within
// one process (threads), or across processes with MPI. Every call is
// collective: every rank makes it, in the same order, from one thread.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cdpm::runtime {

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank's `mine`, concatenated in rank order into `all`; `counts[r]`
  // values come from rank r (the same `counts` on every rank). False when the
  // transport failed; error() says why.
  virtual bool AllGather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) = 0;
  // Rank 0 receives every rank's bytes, in rank order (its own first); the
  // others receive nothing.
  virtual bool GatherBytes(std::string_view mine, std::vector<std::string>& per_rank) = 0;
  virtual std::string error() const = 0;
};

// The transport of a run in one process: one rank, nothing crosses.
std::unique_ptr<Transport> MakeInProcessTransport();

}  // namespace cdpm::runtime
