// Named test tolerances, each with its reason, for every module's tests (one section per
// module, in that module's test namespace). Never compare floats with ==. A tool's own
// acceptance thresholds (models/tools/.../check_tolerances.hpp) are not test tolerances and
// stay with the tool.
#pragma once

#include <limits>

namespace aerobull::test {

/// A value no arithmetic touches, so it is bit-exact: copied through (a state field the code
/// leaves alone, the components of an evaluation point that are not being stepped) or a
/// structural zero (an allocation row that is 0 times a parameter for every rotor).
inline constexpr double kExactTol = 0.0;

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
/// 0 at hover, the tilt and roll as atan2 of forces, roll-pitch-yaw and quaternion round trips):
/// round-off is ~1e-14; 1e-12 leaves a factor 100.
inline constexpr double kClosedFormTol = 1e-12;
/// Static balances of forces and torques on m g = 30.6 N and the speed ratios that follow
/// (the hover split through the allocation's pseudo-inverse of condition ~1e2, square roots of
/// thrusts, the gravity wrench under a typed 90 deg roll): round-off ~1e-13; 1e-9 leaves 1e4.
inline constexpr double kBalanceTol = 1e-9;
/// The paper prints the CoM shift d with four decimals (0.0519 m): one unit of the last one.
inline constexpr double kPaperFourDecimalsTol_m = 1e-4;
/// The world force rebuilt from the attitude and the body thrusts it was decomposed into (an
/// atan2, a square root, a rotation of trigonometric products), relative to |F|: round-off
/// ~1e-15; 16 x kClosedFormTol = 1.6e-11.
inline constexpr double kForceRoundTripRelTol = 16 * kClosedFormTol;
/// The back rotors' vertical thrust, (F3 L + M2) / 2L = F3 / 2 + M2 / 2L: the allocation
/// reproduces force and torque to kWrenchAbsTol_N each, and the torque's error is divided by
/// 2 L = 0.276 m, so (1/2 + 1/0.276) x 1e-7 = 4e-7 N; 1e-6 N.
inline constexpr double kBackThrustSplitTol_N = 1e-6;
/// Thrust kept by the bounded least squares when it gives up an infeasible yaw torque: the
/// test's claim, less than 1 % of the 10 N asked.
inline constexpr double kThrustTradeOffTol_N = 0.1;

// ---- controller closed loop (test/controller: a toy plant, the attitude loop) ---------------
/// The toy point mass settled against a 5000 N/m spring wall after 20 s, vs the series-spring
/// force K k_w / (K + k_w) delta_p: at rest that equilibrium is exact, and the transient (rate
/// (D + d_w) / 2m = 9.6 /s) has decayed by e^-190; what the tolerance must resolve is the series
/// compliance itself, K / (K + k_w) = 0.44 % at K = 22 N/m: 0.1 % tells the two apart.
inline constexpr double kSeriesSpringForceRelTol = 1e-3;
/// The same settled force vs the impedance law K delta_p: the wall's 0.44 % series compliance
/// with a factor 4.5 to spare; a wrong axis's stiffness (80 vs 22 N/m) is off by 260 %.
inline constexpr double kToyWallImpedanceLawRelTol = 0.02;
/// Height of the toy point mass while it pushes: nothing couples x into z, so it holds exactly
/// but for round-off; 1 mm catches a missing gravity feed-forward (m g / K_z = 0.38 m of sag).
inline constexpr double kToyHoverHeightTol_m = 1e-3;
/// "The attitude error's largest value in each second does not grow": once it has decayed to
/// round-off (~1e-15 rad) two seconds compare equal to that, and 1e-9 rad (6e-8 deg) is far
/// below the growth of any limit cycle.
inline constexpr double kEnvelopeGrowthSlack_rad = 1e-9;
/// Rise of the attitude loop's Lyapunov function from one step to the next, relative to its
/// initial value V0: in continuous time dV/dt = -w^T K_w w <= 0; the 4 ms zero-order hold lets
/// V rise by at most |w| |dtau| dt per step, with dtau ~ K_R |w| dt, a relative (K_R / I) dt^2
/// ~ 1e-3 of the energy scale. The rises measured are far below that, so 1e-6 is kept: a
/// damping of the wrong sign makes V grow at once, by far more.
inline constexpr double kLyapunovRiseRelTol = 1e-6;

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

/// The central-difference Jacobian of the identity with steps exact in binary (1 at x = 1e6,
/// +-1e-3 about 0): the quotients are 1 but for a few roundings of O(1) numbers; 1e3 eps.
inline constexpr double kIdentityJacobianTol = 1e3 * kEps;
/// Largest derived tolerance that still makes the affine map's Jacobian check sharp: the map's
/// off-diagonal entries are O(1e-2), so 1e-8 resolves them to 1e-6.
inline constexpr double kSharpAffineJacobianTol = 1e-8;
/// Largest derived truncation-plus-round-off bound of the central difference on a smooth map
/// (h = 1e-4) that still tells it from a forward difference, whose error h / 2 |f''| is ~3e-5:
/// 1e-8 is 3e3 below that.
inline constexpr double kCentralDifferenceBoundMax = 1e-8;
/// The oscillation analysis's line slope vs an independent QR fit of the same 2000 samples
/// [1/s]: two least-squares solutions of a problem of condition ~1e2 on values of O(1) differ by
/// ~1e-13; 1e-9.
inline constexpr double kLineFitAgreementTol_per_s = 1e-9;
/// The slope of a noise-free ramp: the least-squares line reproduces it but for the round-off
/// of sums over 1500 samples, ~1e3 eps.
inline constexpr double kRampSlopeTol_per_s = 1e3 * kEps;
/// Half peak-to-peak of a constant signal, relative to its level: 0 but for the round-off of
/// the detrending line (~1e-15 of the level); 1e-9.
inline constexpr double kFlatAmplitudeRelTol = 1e-9;

// ---- scenario metrics and golden files (test/scenarios) -------------------------------------
/// Statistics (mean, sample std, percentile) of a handful of built samples of O(13 N): exact but
/// for round-off (~1e-14); 1e-9.
inline constexpr double kBuiltSampleStatTol = 1e-9;
/// A value picked, not computed (the maximum among samples, a band's floor when the seeds
/// agree): exact; 1e-12 is far below any figure's resolution.
inline constexpr double kPickedValueTol = 1e-12;
/// A golden file holds values rounded to four decimals (rounded4, scenarios/src/golden.cpp):
/// half a unit of the fourth is 5e-5; 1e-4.
inline constexpr double kGoldenDecimalsTol = 1e-4;
/// Force mean and std of a sampled 2 Hz sine over whole periods [N]: exact but for round-off;
/// 0.01 N is a fifth of the ideal plant's force noise (0.05 N std, kForceNoiseStdIdealPlantN),
/// the finest difference a phase's force figure is read at.
inline constexpr double kPhaseForceFigureTol_N = 0.01;
/// Frequency of a sine growing at sigma = 0.3 /s: the growth widens its spectral peak by
/// sigma / 2 pi = 0.048 Hz (the half-width of an exponentially varying sine's line); 0.05 Hz.
inline constexpr double kGrowingSineFreqTol_Hz = 0.05;
/// The settled push force of a closed-loop run vs the impedance law K_x delta_p: the EE spring
/// in series takes K / (K + k_ee) = 0.7 % (3000 N/m), and the contact point moves while the EE
/// compresses; 3 %.
inline constexpr double kImpedanceForceRelTol = 0.03;

}  // namespace aerobull::test

namespace aerobull::sim::test {

/// The Gaussian bound is one rule for every module's noise tests.
using ::aerobull::test::kSigmas;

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
/// The l^2 slope of the composite I_yy and I_zz [kg] vs m_S (1 - m_S / m) with VehicleMass's m:
/// the MJCF's typed masses agree with VehicleMass to kMassTolerance_kg, and that sets it (the
/// round-off, ~1e-17 kg m^2 over l^2 = 0.03 m^2, is smaller).
inline constexpr double kParallelAxisSlopeTol_kg = 1e-9;
/// I_xx with the plate moved along x_B: unchanged, since every CoM stays on the axis; round-off
/// of ~0.04 kg m^2 is ~1e-17; 1e-12 kg m^2.
inline constexpr double kAxialShiftIxxTol_kg_m2 = 1e-12;

// ---- sim actuator models (test/sim: motor lag, servo rate limits, tilt drive) ---------------
/// The motor lag is discretised exactly: after n steps the response is 1 - exp(-n dt / tau) to
/// round-off of n multiplications [rad/s].
inline constexpr double kExactDiscretisationTolerance = 1e-9;
/// The motor lag after a whole number of steps equal to one time constant: n dt / tau is 1 to
/// a rounding, so 500 + 300 (1 - e^-1) rad/s is met to ~1e-13; 1e-9 rad/s.
inline constexpr double kOneTimeConstantTol_rad_s = 1e-9;
/// Servo top speeds from datasheet constants (rpm x 2 pi / 60, x the lead per turn): a few
/// products, round-off ~1e-15 of 6.2 rad/s and ~1e-19 of 1 mm/s; 1e-12 rad/s and 1e-15 m/s.
inline constexpr double kDatasheetRateTol_rad_s = 1e-12;
inline constexpr double kDatasheetRateTol_m_s = 1e-15;
/// A rate-limited goal after 100 steps of max_rate dt: 100 additions of 6e-3 rad, round-off
/// ~1e-14 rad; 1e-12 rad.
inline constexpr double kRateLimitedGoalTol_rad = 1e-12;
/// Its rate, a difference of consecutive goals over dt = 1 ms: the goals' round-off over dt,
/// ~1e-13 rad/s; 1e-9 rad/s.
inline constexpr double kRateLimitedRateTol_rad_s = 1e-9;
/// The tilt drive's P law with back-EMF damping: two products and a sum of O(1) numbers; 1e-12
/// N m.
inline constexpr double kDriveTorqueTol_Nm = 1e-12;
/// A goal under half a resolution step rounds to 0 (q round(0.4) = q x 0): exact; 1e-15 rad.
inline constexpr double kQuantizedZeroTol_rad = 1e-15;
/// Goals rounded to the drive's default resolution vs whole steps of 300 deg / 1024: the default
/// is typed with four significant digits (0.005113 rad, 2.7e-7 rad below the exact step), so n
/// steps differ by n x 2.7e-7 rad; 1e-6 rad per step.
inline constexpr double kTypedResolutionTol_rad_per_step = 1e-6;
/// The rotors' top speed, the hover speed (sqrt(m g / 8 k_t), ~800 rad/s) over the hover ratio:
/// round-off ~1e-13 rad/s; 1e-9 rad/s.
inline constexpr double kRotorTopSpeedTol_rad_s = 1e-9;
/// A disc's area fraction inside a rectangle, closed-form pieces vs the circular-segment
/// formula: a few asin / sqrt roundings of values ~1; 1e-12.
inline constexpr double kDiscAreaFractionTol = 1e-12;
/// Positions in a disc's plane from products of site frames and plate coordinates ~0.3 m:
/// round-off ~1e-16 m, and mj_kinematics' rotations ~1e-15; 1e-12 m.
inline constexpr double kDiscPlaneTol_m = 1e-12;
/// Thrust factors and thrusts of the loss models: products of a few values ~1 (and k_t Omega^2
/// ~5 N); 1e-12 relative.
inline constexpr double kThrustFactorTol = 1e-12;
/// The pack's operating point, the root of R I^2 - V I + P / eta = 0 (~50 A): round-off ~1e-13 A;
/// 1e-9 A.
inline constexpr double kBatteryCurrentTol_A = 1e-9;
/// Rotors commanded above a sagging limit settle where Omega = Omega_max V(I(Omega)) / V_hover:
/// the limit follows the speeds one physics step behind, and after 2 s the 30 ms lag's residue
/// is e^-66; the fixed point's contraction (~0.2 per step) leaves round-off, 1e-6 rad/s.
inline constexpr double kSagFixedPointTol_rad_s = 1e-6;

// ---- sim plant and closed loop (test/sim: plant_test, closed_loop_test) ---------------------
/// The reduced x loop without lags vs the textbook overshoot exp(-pi zeta / sqrt(1 - zeta^2)) of
/// the continuous second-order system: the reduced loop holds its force for the 4 ms control
/// period and integrates at 1 ms; each alone moves the 9.3 % overshoot by ~3e-4 (here they
/// cancel to 3e-5); 0.002 bounds either with a factor 7.
inline constexpr double kSampledOvershootTol = 0.002;
/// The delayed estimate's velocity lag in free fall vs g x latency: exact when the latency is a
/// whole number of physics steps; 5 %, half a 1 ms step of the 10 ms latency, tells 10 ms from
/// 9 or 11.
inline constexpr double kLatencyLagRelTol = 0.05;
/// The tilt joint 164 ms after a 0.5 rad step: the goal arrived at 81 ms and the PD (30 Hz,
/// damping 0.65) settles in ~40 ms, so what remains is its transient (~e^-10 of the step) and
/// its static error under the rotors' torques on the hinge; 0.01 rad (0.6 deg) bounds those
/// loosely, and a joint that did not follow is 0.5 rad off.
inline constexpr double kTiltFollowTol_rad = 0.01;
/// The plate goal after 1 s of rate-limited steps (1000 additions of max_rate x 1 ms = 1e-6 m):
/// round-off ~1e-16 m; 1e-9 m.
inline constexpr double kPlateGoalTol_m = 1e-9;
/// The plate joint following its moving goal: the stiff screw drive, with the goal's rate fed
/// forward, tracks to a few micrometres; 10 um is 1 % of the 1 s travel.
inline constexpr double kPlateTrackingTol_m = 1e-5;
/// Open-loop hover at the exact hover speed: thrust m g, no torque. After 1 s only round-off of
/// the force balance (~1e-15 m/s^2) integrates; 1 um (and 1 urad/s) is ~9 orders above it.
inline constexpr double kHoverDrift_m = 1e-6;

}  // namespace aerobull::sim::test

namespace aerobull::hw::test {

// ---- hw (test/hw: unit maps, float32 links, the real-time loop, servo emulators) -----------
/// A field copied through untouched is exact here too.
using ::aerobull::test::kExactTol;

/// Pure arithmetic on doubles (unit maps): a few ulps of the operands' size.
inline constexpr double kArithmeticRelTol = 16 * std::numeric_limits<double>::epsilon();
/// A unit map's value at a known tick (tilt in rad, plate in m, both at most ~1.6): a product
/// or two and a quotient, a few roundings of values of at most ~1; 1e-15. Also the round-off
/// allowed on top of the half-tick bound of a plate round trip.
inline constexpr double kUnitMapTol = 1e-15;
/// The plate's metres per tick, 1e-3 / 4096 = 2.4e-7 m: one quotient, rounded at ~5e-23 m;
/// 1e-18 m, far below a tick.
inline constexpr double kPlatePerTickTol_m = 1e-18;
/// Round-off allowed on top of the half-tick bound of a tilt round trip (rad -> ticks -> rad
/// through the gear ratio): ~1e-15 rad for tilts up to pi/2; 1e-12 rad is 5e9 times below a
/// tick.
inline constexpr double kTiltRoundTripSlack_rad = 1e-12;
/// PX4's thrust curve f x^2 + (1 - f) x and its inverse 2 t / (b + sqrt(b^2 + 4 f t)) (written
/// so it does not cancel), on values in [0, 2]: round-off ~1e-15; 1e-12. Also how far a signal
/// may round past 1 at full thrust.
inline constexpr double kThrustCurveTol = 1e-12;
/// An emulated servo's speed from its datasheet constants (rpm x register units x ticks per
/// turn, ~4e3 ticks/s): round-off ~1e-12 ticks/s; 1e-9 leaves 1e3, and a wrong unit (0.111 vs
/// 0.114 rpm) is 30 ticks/s off.
inline constexpr double kDatasheetSpeedTol_ticks_s = 1e-9;
/// Times on the loop's cycle grid (n / rate_Hz for a few hundred n) and their differences:
/// round-off ~1e-16 s each; 1e-9 s is a 4e6th of the 4 ms period, so one period counted wrong
/// fails by far.
inline constexpr double kCycleGridTimeTol_s = 1e-9;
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
/// How long a servo test waits for a servo to arrive beyond its travel time [s]: generous,
/// since arriving at all is what is checked (the travel time itself is kSpeedRelTol's test).
inline constexpr double kArrivalSlack_s = 1.0;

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
/// The total cost, a weighted sum of squared residuals of O(50): kArithmeticTol at that
/// magnitude (50 x 1e-12), rounded up to 1e-10.
inline constexpr double kCostTol = 1e-10;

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
/// short_push's settled force at the paper's K_x vs the impedance law K_x delta_p = 13.2 N,
/// checked before calibrating so that K_x is what sets the force: the EE spring in series and
/// the contact point's motion (kImpedanceForceRelTol's 3 %, 0.4 N) with margin; 0.5 N.
inline constexpr double kImpedanceLawTol_N = 0.5;

}  // namespace aerobull::test::calibration

namespace aerobull::test {

// ---- plant fidelity options (test/sim/fidelity_options_test.cpp, plant_test.cpp) -----------
/// Positions, moments and torques that MuJoCo's kinematics computes from the offsets in a few
/// products of O(1) numbers (the offsets, the EE tip's penetration of a wall placed 1 mm into
/// it): round-off, with margin for the model's typed decimals (1e-12 m).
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

/// Closed-loop hover budgets, shared by the pure simulation (test/sim/closed_loop_test.cpp,
/// plate_shift_test.cpp) and the SITL hovers (test/scenarios/sitl/), which must keep them: what
/// SITL adds is small against them (float32 rotor commands, the tilt quantised to one AX-12A
/// tick, 0.29 deg, with alpha* = 0 exactly tick 512 in hover; the plate to 0.24 um; a servo
/// read-back one cycle old; tens of microseconds of loop jitter). Hover 10 s with motor lag on:
/// within 1 cm and 0.5 deg; while the plate moves: within 2 deg.
inline constexpr double kHoverPositionBudget_m = 0.01;
inline constexpr double kHoverAttitudeBudget_deg = 0.5;
inline constexpr double kPlateShiftAttitudeBudget_deg = 2.0;

/// The SITL pushes (test/scenarios/sitl/sitl_push_test.cpp in process, sitl_dds_push_test.cpp
/// over DDS): the contact phase's settled force vs the runner's on the same plant (for the
/// two-process run corrected by K_x times the shift of its contact point, see there) [N]. What
/// SITL adds (float32 motor commands, the tilt in AX-12A ticks, a servo read-back one cycle old,
/// loop jitter) moved the mean by 0.003-0.004 N in release on a quiet host; what a loaded host
/// adds to a wall-clock flight (a servo missing its replies for a few cycles, skipped deadlines
/// caught up in bursts) moved it by up to 0.08 N under ASan beside other tests. 0.15 N: twice
/// that; a contact point 7 mm off moves the force by 0.15 N, and the uncorrected two-process
/// force (0.24 N above the runner's) fails.
inline constexpr double kSitlPushForceTol_N = 0.15;
/// The contact point the companion latches from the odometry (sitl/wall_contact_detector.hpp)
/// vs the true O_B at the plant's first touch, along the push [m]: the detector sees the touch
/// in the first cycle after it, and O_B approaches at ~1.2 m/s (4.8 mm per 4 ms cycle); the
/// estimate's noise (4 x 0.5 mm) and the EE's compression until the plant counts 0.5 N (~1 mm)
/// add to it; 8 mm. Measured: -1.1 to -2.2 mm. A reach wrong by a centimetre fails.
inline constexpr double kSitlContactLatchTol_m = 0.008;

/// The least-squares gradient H^T r of a saturated allocation relative to |H^T w|: zero up to
/// the pseudo-inverse's round-off, which kPinvRelTol bounds at 1e-9; 1e-8.
inline constexpr double kGradRelTol = 1e-8;

/// Metrics of built test signals (metrics_test): the refined FFT peak of a 6 s window finds a
/// sine's frequency within 0.02 Hz; a log fit of ~24 peaks its growth within 0.03 /s; noise
/// adds at most 4 std (the expected extreme of 1500 Gaussian samples is ~3.2 std) to a half
/// peak-to-peak.
inline constexpr double kFreqTol_Hz = 0.02;
inline constexpr double kGrowthTol_per_s = 0.03;
inline constexpr double kNoisePeakExcessSigmas = 4.0;

}  // namespace aerobull::test

namespace aerobull::model_tools::test {

// ---- model tools (test/models: URDF import, the shipped MJCF's visuals) -------------------
/// Where MuJoCo draws or bounds a mesh [m]: it keeps mesh vertices in float32 and the OBJ prints
/// 9 significant digits, both ~1e-8 m on parts of a few cm; 1 um leaves 100, and a misplaced or
/// misscaled part is millimetres off.
inline constexpr double kMeshPlacementTol_m = 1e-6;
/// Mesh vertices in the OBJ files the import writes [m]: assimp holds single precision, 6e-8
/// relative of at most 0.04 m is 2.4e-9 m; the OBJ prints 9 significant digits.
inline constexpr double kMeshVertexTol_m = 1e-8;
/// A colour MuJoCo stores as float32 vs the URDF's double: float32's 6e-8 on values in [0, 1];
/// 1e-6.
inline constexpr double kFloat32ColourTol = 1e-6;
/// A model's total mass, the sum of two typed masses (1 + 0.2 kg): one rounding; 1e-12 kg.
inline constexpr double kTypedMassSumTol_kg = 1e-12;

}  // namespace aerobull::model_tools::test

namespace aerobull::render::test {

// ---- render (test/render: offscreen pictures, cameras, video) -------------------------------
/// Centroid of the pixels a body changes vs the image centre the camera is aimed at, as a share
/// of the width: the box's top face and its shaded edges shift it by a few pixels; 5 % (32 of
/// 640 px) is 0.6 of the slider box's 50 px image, so a camera aimed a box width off fails.
inline constexpr double kCentroidWidthShare = 0.05;
/// The same vertically, as a share of the height (36 of 360 px): the camera looks down on the
/// box, whose top face adds pixels on one side only.
inline constexpr double kCentroidHeightShare = 0.1;
/// A motor actuator's force for a given control (gear 1): one product; 1e-9 N.
inline constexpr double kActuatorForceTol_N = 1e-9;
/// MuJoCo's default free-camera distance, 1.5 x the model's extent: one product; 1e-12 m.
inline constexpr double kFreeCameraDistanceTol_m = 1e-12;
/// A corner's colour in a large frame vs the same corner of a small one [grey levels of 255]:
/// the floor's checker and the lighting vary across the view, so the colours are alike, not
/// equal; 40 levels tells a scene colour from an undrawn (black or garbage) one.
inline constexpr double kCornerColourTol_levels = 40.0;
/// Frames the container reports vs duration x rate [frames]: the emitted count is checked
/// exactly; the encoder's handling of the last frame may add or drop one.
inline constexpr double kVideoFrameCountTol = 1.0;
/// How long a renderer start-up whose stop flag is already raised may keep its caller [s]: one
/// 20 ms poll and the thread's launch, with 25x that for a loaded machine. A start-up that is
/// waited for takes 0.2-0.3 s on the tests' small scene when idle (1-2.5 s for the pushing scene
/// under load), so this bound is not what tells the two apart; the abandoned worker still
/// counted when the call returns is.
inline constexpr double kAbandonedStartupWait_s = 0.5;
/// How long an abandoned start-up's worker may take to finish by itself [s]: a whole start-up
/// and warm-up frame (1-3 s here) with a loaded machine's slack.
inline constexpr double kAbandonedWorkerEnd_s = 30.0;

}  // namespace aerobull::render::test
