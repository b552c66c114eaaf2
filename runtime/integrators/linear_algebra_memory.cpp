#include "runtime/integrators/linear_algebra_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <limits>

namespace cdpm::runtime {

namespace {

constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

std::uint64_t SaturatingProduct(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > kNoLimit / a) return kNoLimit;
  return a * b;
}

std::uint64_t SoftLimit(int resource) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return kNoLimit;
  return limit.rlim_cur;
}

}  // namespace

bool UsesSparseLinearSolver(const CompiledModel& model) {
  const bool has_sparse_jacobian = model.dae ? model.dae_sparse_jacobian != nullptr
                                             : model.ode_sparse_jacobian != nullptr;
  const std::size_t n = model.unknown_count;
  if (!has_sparse_jacobian || n < kSparseMinUnknowns) return false;
  if (model.jacobian_pattern.column_starts.size() != n + 1) return false;
  const double density = static_cast<double>(model.jacobian_pattern.nonzeros()) / (static_cast<double>(n) * n);
  return density <= kSparseMaxDensity;
}

std::uint64_t DenseMatrixBytes(const AlgorithmInfo& info, std::size_t unknowns, bool sparse_solver) {
  if (sparse_solver || info.dense_matrices == 0) return 0;
  const std::uint64_t entries = SaturatingProduct(unknowns, unknowns);
  return SaturatingProduct(SaturatingProduct(entries, sizeof(double)), static_cast<std::uint64_t>(info.dense_matrices));
}

std::uint64_t AvailableMemoryBytes() {
  const std::uint64_t limit = std::min(SoftLimit(RLIMIT_AS), SoftLimit(RLIMIT_DATA));
  if (limit != kNoLimit) return limit;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return kNoLimit;
  return SaturatingProduct(static_cast<std::uint64_t>(pages), static_cast<std::uint64_t>(page_size));
}

std::optional<std::string> CheckDenseMatrixMemory(const AlgorithmInfo& info, const std::string& who,
                                                  std::size_t unknowns, bool sparse_solver, std::uint64_t available) {
  const std::uint64_t bytes = DenseMatrixBytes(info, unknowns, sparse_solver);
  if (bytes <= available) return std::nullopt;
  const std::string n = std::to_string(unknowns);
  const std::string needed = bytes == kNoLimit ? "more than " + std::to_string(kNoLimit) : std::to_string(bytes);
  return who + " has " + n + " unknowns, and " + info.name + " keeps " + std::to_string(info.dense_matrices) +
         " dense " + n + " x " + n + " matrices of them: " + needed + " bytes, more than the " +
         std::to_string(available) + " bytes of memory available; use CvodeBDF (--solver CvodeBDF), whose sparse " +
         "linear solver stores only the Jacobian's nonzeros";
}

}  // namespace cdpm::runtime
