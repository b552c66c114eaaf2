#pragma once

// Which candidates of a state set (CompiledModel::StateSet) are its states:
// from the m x n Jacobian G of its constraint rows, m dummy columns whose
// block is nonsingular, and the other k = n - m candidates as the states.
//
// The choice is Gaussian elimination with complete pivoting on G with its
// rows scaled to unit length: at each of the m steps, among the remaining
// entries whose magnitude is at least kComparablePivot times the largest, the
// one in the column of highest dummy_preference, then the largest, then the
// lowest column (so ties are decided the same way on every run).
//
// The quality of a choice of dummy columns D is |det((RG)_D)|, R scaling each
// row of G to unit 2-norm. By Hadamard's inequality it lies in [0, 1]: 1 when
// the dummies' columns are orthonormal, 0 when they are singular. It does not
// change when a constraint row is scaled; a candidate is compared with the
// others of its set in its own units.

#include <cstddef>
#include <span>
#include <vector>

namespace cdpm::runtime {

// A pivot at least this fraction of the largest is comparable: a preferred dummy wins it.
inline constexpr double kComparablePivot = 0.5;

// Below this quality no choice is valid: the dummies' block has a condition
// number of about 1e8 or more, and solving for them loses half the digits.
inline constexpr double kSingularQuality = 1e-8;

struct StateChoice {
  std::vector<std::size_t> dummies;  // m columns, ascending
  std::vector<std::size_t> states;   // the other k columns, ascending
  double quality = 0;                // ChoiceQuality of `dummies`
  bool valid() const { return quality >= kSingularQuality; }
};

// `g` is row-major m x n (rows, columns), m <= n, `dummy_preference` n long.
// With a G that has a zero row or a rank below m, every pivot is zero from
// some step on; the remaining dummies are then the lowest free columns and the
// quality is 0. A non-finite entry gives quality 0 too.
StateChoice ChooseStates(std::span<const double> g, std::size_t rows, std::size_t columns,
                         std::span<const int> dummy_preference);

// The quality of `dummies` (m distinct columns) as a choice for `g`.
double ChoiceQuality(std::span<const double> g, std::size_t rows, std::size_t columns,
                     std::span<const std::size_t> dummies);

}  // namespace cdpm::runtime
