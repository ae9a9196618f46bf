// Named tolerances of the analysis tests (scenarios/analysis.cmake), each with its reason.
// Kept apart from test/common/tolerances.hpp until the refactor merges the headers.
#pragma once

#include <limits>

namespace aerobull::test {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Exact arithmetic on a handful of O(100) numbers (percentiles, means of integers): a few
/// roundings of magnitude 100.
inline constexpr double kStatsAbsTol = 1e3 * kEps;

/// A Gaussian estimate is within this many of its standard deviations of the truth (4 std:
/// two-sided probability 6e-5 per assertion; the seeds are fixed, so a pass is repeatable and
/// a failure means the method, not the draw).
inline constexpr double kSigmas = 4.0;

/// Poles from the exact zero-order-hold discretization: the eigenvalues of exp(A_c T) carry
/// round-off ~ eps |A_d| = 2e-16, divided by T = 4 ms through log(z) / T, i.e. ~1e-13 against
/// |s| ~ 2 /s; the issue asks 1e-6 relative, which this leaves seven orders of margin for an
/// error in the mapping itself (a wrong branch, T, or 2 pi is at least 1e-3).
inline constexpr double kPoleRelTol = 1e-6;

/// Shares of the scaled eigenvectors of a 2x2 map whose eigenvalues are 0.04 apart: an
/// eigenvector's round-off is ~ eps |A| / gap = 6e-15; 1e-10 leaves a factor 1e4 for the
/// matrix exponential and the scaling.
inline constexpr double kShareTol = 1e-10;

}  // namespace aerobull::test
