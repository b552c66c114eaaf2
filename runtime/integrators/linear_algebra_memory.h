#pragma once

// The dense n x n matrices an algorithm allocates for a model, and whether
// they fit in the memory this process may use: checked before a run, so that
// a large model is refused with its size instead of failing to allocate.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "runtime/catalogue/algorithm_info.h"
#include "runtime/model/compiled_model.h"

namespace cdpm::runtime {

// The SUNDIALS algorithms use KLU instead of a dense matrix when the model is
// large and sparse: it has a sparse Jacobian and pattern, n >= 100 unknowns,
// and at most 10% of the Jacobian's entries are structurally nonzero.
constexpr std::size_t kSparseMinUnknowns = 100;
constexpr double kSparseMaxDensity = 0.10;
bool UsesSparseLinearSolver(const CompiledModel& model);

// Bytes of the `info.dense_matrices` matrices of doubles for `unknowns`
// (saturating), or 0 with `sparse_solver` (KLU replaces them).
std::uint64_t DenseMatrixBytes(const AlgorithmInfo& info, std::size_t unknowns, bool sparse_solver);

// The address-space or data limit (RLIMIT_AS, RLIMIT_DATA: the smaller one
// set), else the physical memory.
std::uint64_t AvailableMemoryBytes();

// The error when the dense matrices of `info` for `unknowns` exceed
// `available` bytes; `who` is "model 'M'" or "component 'c'".
std::optional<std::string> CheckDenseMatrixMemory(const AlgorithmInfo& info, const std::string& who,
                                                  std::size_t unknowns, bool sparse_solver, std::uint64_t available);

}  // namespace cdpm::runtime
