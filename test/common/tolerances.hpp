// Named test tolerances, each with its reason, for every module's tests (one section per
// module, in that module's test namespace). Never compare floats with ==. A tool's own
// acceptance thresholds (models/tools/.../check_tolerances.hpp) are not test tolerances and
// stay with the tool.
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

// ---- controller (test/controller) ---------------------------------------------------------
/// Closed-form values of a few operations on O(1 .. 30) numbers (the gravity wrench, a tilt of
/// 0 at hover): round-off is ~1e-14; 1e-12 leaves a factor 100.
inline constexpr double kClosedFormTol = 1e-12;
/// Static balances of forces and torques on m g = 30.6 N and the speed ratios that follow
/// (the hover split through the allocation's pseudo-inverse of condition ~1e2, square roots of
/// thrusts, the gravity wrench under a typed 90 deg roll): round-off ~1e-13; 1e-9 leaves 1e4.
inline constexpr double kBalanceTol = 1e-9;
/// The paper prints the CoM shift d with four decimals (0.0519 m): one unit of the last one.
inline constexpr double kPaperFourDecimalsTol_m = 1e-4;

// ---- scenario analysis (test/scenarios/analysis) -----------------------------------------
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

namespace aerobull::sim::test {

// ---- sim (test/sim: geometry, mass properties, inertia) ------------------------------------
/// Pure geometry in double precision (a few products and sums of O(1) numbers): 1e3 eps.
inline constexpr double kGeometryTolerance = 1e-12;
/// Masses and CoM: the MJCF carries them as typed decimals (the base CoM with 10 digits, so a
/// rounding of 5e-11 m); 1e-9 is above that and far below any modelling error.
inline constexpr double kMassTolerance_kg = 1e-9;
inline constexpr double kComTolerance_m = 1e-9;
/// The base inertia is typed with 7 decimals (rounding 5e-8 kg m^2 of ~0.04): relative 1e-5.
inline constexpr double kInertiaTypedRelativeTolerance = 1e-5;
/// Inertia vs the paper's CAD regression over l in [0, 0.18] m: the budget (10 %). The
/// physics of a 0.9 kg plate on a 3.12 kg vehicle fixes the l^2 coefficient at
/// m_S (1 - m_S/m) = 0.640 kg (paper: 0.49, 0.52), so the residual grows to +7.0 % (I_yy) and
/// +4.0 % (I_zz) at l = 0.18 m; see MODEL_CARD.md.
inline constexpr double kInertiaRegressionRelativeTolerance = 0.10;
/// A latency buffer hands back a stored sample: exact but for the one product n x 1e-3 the
/// tests build their samples with (values of ~1e-2, so a rounding of ~1e-18).
inline constexpr double kReplayedSampleTol = 1e-15;
/// Products of inertia of the composite about the CoM, relative to I_xx: the body axes are the
/// principal axes (paper footnote); every CoM lies on the x_B axis, so only round-off remains.
inline constexpr double kProductOfInertiaRelativeTolerance = 1e-9;

}  // namespace aerobull::sim::test

namespace aerobull::hw::test {

// ---- hw (test/hw: unit maps, float32 links, the real-time loop, servo emulators) -----------
/// Pure arithmetic on doubles (unit maps): a few ulps of the operands' size.
inline constexpr double kArithmeticRelTol = 16 * std::numeric_limits<double>::epsilon();
/// ActuatorMotors carries float32: a round trip through it keeps ~7 significant digits.
inline constexpr double kFloat32RelTol = 4 * std::numeric_limits<float>::epsilon();

/// Timing on a shared, noisy 2-core machine (other builds and tests run beside these), so the
/// bounds are loose: they catch a broken timer (wrong period, relative sleeps drifting, cycles
/// skipped wholesale), not scheduling jitter.
/// At least 90 % of the cycles run (the others are skipped deadlines, counted as such).
inline constexpr double kMinCycleFraction = 0.90;
/// Mean period within 10 % of nominal. On an absolute-deadline grid the mean is the run's span
/// over the periods measured, so only skipped deadlines lengthen it (a skip makes one period
/// 2 T): 10 % is what the 10 % of skipped cycles kMinCycleFraction allows. A relative sleep
/// would add each cycle's work to every period and drift past it.
inline constexpr double kMeanPeriodRelTol = 1.0 - kMinCycleFraction;
/// Slack on the wall-clock length of a run [s]: the start-up of the real-time scope and the
/// last wake-up, and a scheduler stall of a loaded machine.
inline constexpr double kRunLengthSlack_s = 0.25;

/// Emulated servo speed measured over a pty in wall-clock time: the motion itself is exact,
/// the slack covers the time between the goal write landing and the test reading the
/// position (thread wake-ups on a loaded machine, tens of ms at worst).
inline constexpr double kSpeedRelTol = 0.15;

}  // namespace aerobull::hw::test

namespace aerobull::hw::dds::test {

// ---- hw DDS link (test/hw/dds): waits and float32 state ------------------------------------
/// Discovery of two participants over loopback unicast [s]: Fast DDS announces at start-up and
/// then every few hundred ms; 10 s covers a loaded 2-core machine by far.
inline constexpr double kDiscoveryTimeout_s = 10.0;
/// A sample published after matching arrives within this [s] (loopback: well under 1 ms; the
/// slack is for scheduler stalls while other builds run).
inline constexpr double kDeliveryTimeout_s = 2.0;
/// Poll period of the waits [s].
inline constexpr double kPoll_s = 0.005;
/// controller::State fields after float32 on the wire and the NED/FRD rotation: float32's
/// relative precision (6e-8) on values of order 1 to 10, with margin.
inline constexpr double kFloat32StateTol = 1e-5;

}  // namespace aerobull::hw::dds::test

namespace aerobull::test::calibration {

// ---- calibration (test/scenarios/calibration) ----------------------------------------------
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

namespace aerobull::test {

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

/// Sample std of the mocap velocity's noise over 20000 samples vs its closed form
/// (sim::velocityNoiseStd_m_s): the std of a sample std is ~1 / sqrt(2 n) = 0.5 % for independent
/// samples, about twice that for the low-pass's correlated ones; 5 % is > 4 of those.
inline constexpr double kNoiseStdRelTol = 0.05;

}  // namespace aerobull::test
