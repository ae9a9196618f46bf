// Named test tolerances, each with its reason. Never compare floats with ==.
#pragma once

#include <limits>

namespace aerobull::test {

/// Pure double-precision algebra of a few dozen operations on O(1) numbers (rotations, sums
/// of products): round-off is a small multiple of machine epsilon.
inline constexpr double kAlgebraTol = 64 * std::numeric_limits<double>::epsilon();

/// Results of an SVD-based pseudo-inverse of H (6x8, condition number ~1e2 between its
/// non-zero singular values), compared in relative terms: epsilon x condition x a safety
/// factor of 1e3 for the Jacobi sweeps.
inline constexpr double kPinvRelTol = 1e-9;

/// Newtons and newton-metres of a wrench reproduced through H lambda, absolute, for wrenches of
/// O(10 N): kPinvRelTol x 1e2 magnitude.
inline constexpr double kWrenchAbsTol_N = 1e-7;

// ---- plant fidelity options (test/sim/fidelity_options_test.cpp) ---------------------------
/// Positions, moments and torques that MuJoCo's kinematics computes from the offsets in a few
/// products of O(1) numbers: round-off, with margin for the model's typed decimals (1e-12 m).
inline constexpr double kKinematicsTol = 1e-9;
/// A hinge settled against a constant load under the tilt drive: the slow closed-loop pole
/// (stiffness / damping = 38 /s) has decayed by e^-70 after 2 s, and the 1 ms explicit step of
/// the drive torque leaves no steady error; what remains is round-off of the equilibrium.
inline constexpr double kSettledAngleTol_rad = 1e-7;
/// A mocap-differenced velocity compared with its discrete transfer function in steady state:
/// the filter's pole (0.37 at 125 Hz, 20 Hz cut-off) has decayed to 1e-100 after 250 samples;
/// round-off of the differences of 1 m positions over 8 ms is ~1e-13 m/s.
inline constexpr double kDiscreteResponseTol_m_s = 1e-9;
/// Breakaway pull of a ball pressed on a wall vs mu_s N: MuJoCo's soft contact (solimp 0.95)
/// lets the stuck ball creep, and the switch waits for 5 mm/s, so the pull ramps a little past
/// the Coulomb limit before the state flips; 5 % of mu_s N covers both.
inline constexpr double kBreakawayRelTol = 0.05;

// ---- closed-loop linearization (test/scenarios/stability/linearize_test.cpp) --------------
/// Poles of the linearized hover loop vs the closed-form poles of the paper's gains with the
/// model's mass and inertia, sampled at 250 Hz with a zero-order hold (exact discretization):
/// the 5 %. What separates them is what the closed form leaves out: the 31 Hz
/// tilt-servo PD between the commanded and the actual tilt, the tilt tube's reaction on pitch,
/// the CoM height; 0.6 % at most in the shipped model. (The continuous-time poles differ by up
/// to 8 % at 17-19 rad/s: the hold's half-period delay against K_w / I.)
inline constexpr double kClosedFormPoleRelTol = 0.05;
/// Growth rate of the least-damped linear mode of a loop made unstable on purpose vs the
/// envelope growth of the nonlinear run (analysis::analyzeOscillation): the 20 %. The
/// envelope fit of a few peaks on top of the estimator noise and the amplitude-dependent
/// nonlinearity of the grown oscillation account for it.
inline constexpr double kEnvelopeGrowthRelTol = 0.20;

/// Poles of one linearization vs the same with 10x the finite-difference steps: the central
/// difference's truncation (h^2) and the contact solver's tolerance (tol / h) would show as a
/// difference; 1 % is far above the 1e-4 seen in contact.
inline constexpr double kStepSizeAgreementRelTol = 0.01;

}  // namespace aerobull::test
