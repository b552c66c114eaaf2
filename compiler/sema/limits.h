#pragma once

// Resource limits of the front end. Input beyond them is reported as an
// error rather than exhausting memory or time.

#include <cstddef>
#include <cstdint>

namespace cdpm::sema {

// Bytes of one source file, the main file or an import: source offsets are 32-bit.
inline constexpr std::uintmax_t kMaxSourceFileBytes = 64u * 1024 * 1024;
// Scalars one model may declare after array expansion.
inline constexpr std::int64_t kMaxScalarsPerModel = 2'000'000;
// Scalar equations one model may produce after unrolling `for` loops.
inline constexpr std::int64_t kMaxEquationsPerModel = 2'000'000;
// Expression nodes lowered per model, counting every inlined function body
// and every reduction term; bounds the cost of inlining and unrolling.
inline constexpr std::int64_t kMaxLoweredNodesPerModel = 40'000'000;
// Expression nodes one function body may expand to when checked, counting
// the bodies it inlines; keeps exponential call trees from running long.
inline constexpr std::int64_t kMaxLoweredNodesPerFunction = 100'000;
// `when` blocks one model may have after unrolling `for` loops; bounds the
// pairwise check of blocks that change one variable.
inline constexpr std::int64_t kMaxWhenClausesPerModel = 10'000;
// Bytes of the reason of one `terminate`: it is printed and written to the results.
inline constexpr std::size_t kMaxTerminateReasonBytes = 4096;
// Operations of a `when` threshold the exclusivity check evaluates; deeper
// ones count as not constant, so the blocks are taken as able to fire together.
inline constexpr int kMaxThresholdDepth = 64;
// Nesting depth of one expression (calls, operators, inlined bodies, loops).
inline constexpr int kMaxNestingDepth = 4'000;

}  // namespace cdpm::sema
