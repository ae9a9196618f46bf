// Named tolerances of the calibration tests, each with its reason (the project-wide ones are
// in test/common/tolerances.hpp).
#pragma once

namespace aerobull::test::calibration {

/// rel_tol the optimizer tests run with (normalized coordinates).
inline constexpr double kOptimizerRelTol = 1e-6;

/// Distance to a well-conditioned optimum (curvature within 10x of each other), normalized:
/// the optimizer stops once a step is below rel_tol; a trust-region method's last steps shrink
/// geometrically toward the optimum, so it sits within a few final steps: 10 x rel_tol.
inline constexpr double kQuadraticOptimumTol = 10 * kOptimizerRelTol;

/// Rosenbrock in normalized coordinates (x = -2 + 4u): its valley has a curvature ratio of
/// ~2500, so a cost change below rel_tol still allows a distance along the valley of about
/// sqrt(rel_tol x 2500) / 4 in u; 1e-3 bounds that with a factor of ~10 margin at rel_tol 1e-6.
inline constexpr double kRosenbrockOptimumTol = 1e-3;

/// Hand-computed residuals and slopes of a few O(1) numbers: round-off only.
inline constexpr double kArithmeticTol = 1e-12;

/// short_push's contact force noise: the estimator noise gives a phase force std of ~0.05 N
/// (README, "Results"), and a change of the mean of one std is the smallest force difference
/// a target can claim to resolve.
inline constexpr double kForceNoise_N = 0.05;
/// dF/dK_x at short_push's delta_p: F = K_x delta_p, so 0.6 N per N/m.
inline constexpr double kForceSensitivity_m = 0.6;
/// Bounds range of K_x in the end-to-end test [N/m] (10 .. 40).
inline constexpr double kKxRange_N_m = 30.0;
/// rel_tol of the end-to-end calibration (normalized).
inline constexpr double kEndToEndRelTol = 1e-3;
/// K_x recovered from its own force: the noise resolution through the sensitivity, plus the
/// optimizer's stopping step in physical units.
inline constexpr double kKxRecoveryTol_N_m =
    kForceNoise_N / kForceSensitivity_m + 10 * kEndToEndRelTol * kKxRange_N_m;

}  // namespace aerobull::test::calibration
