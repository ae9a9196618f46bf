// Linearization of the closed loop over one control period, x_{k+1} = f(x_k), around the point
// a ClosedLoop stands at, by central differences on its snapshot (closed_loop.hpp), and the
// modes of the result (analysis/modal.hpp).
//
// State x (names as a person reads them; see stateNames in the result):
//  - MuJoCo positions in the tangent space, nv entries (mj_integratePos / mj_differentiatePos,
//    so the free joint's quaternion is perturbed by a body-frame rotation vector): x, y, z,
//    roll, pitch, yaw, tilt, plate, EE compression (the ee_compliance slide; + = extended);
//  - MuJoCo velocities, nv: vx, vy, vz (world), roll/pitch/yaw rate (body), tilt rate, ...;
//  - MuJoCo actuator activations (na; none in the shipped model);
//  - rotor speeds (the motor lag's state), rotor 1..8;
//  - servo goals (the rate limiters' state): tilt goal, plate goal;
//  - the attitude integral e_I of each axis whose K_I is not zero (with K_I = 0 the integral
//    feeds nothing back and would be a neutral mode of no consequence);
//  - the estimator's delayed samples that a future estimate reads: with pose latency P and
//    angular-rate latency Q physics steps and S physics steps per control period, the pose
//    (x, y, z, attitude as a rotation vector, vx, vy, vz) recorded P, P-S, P-2S, ... > 0 steps
//    ago and the angular rate recorded Q, Q-S, ... > 0 steps ago. The newest entry is the
//    true state, already in x. The other entries of the buffer are overwritten before anything
//    reads them. So the delay is in the linear model exactly, not as an approximation.
// Not in x, as they do not enter the next period: ctrl (recomputed from the motor and servo
// states before each physics step), the servo goal rates, the held command (replaced by the
// controller's), qacc_warmstart (the solver's starting guess; kept at the snapshot's value).
//
// f(x): restore the snapshot with x written into it (estimator noise off, its delays kept; the
// mocap velocity path is refused), step one control period, read x. Input and output are read
// in the same chart (the snapshot's qpos and delayed attitudes), so A's eigenvalues are those
// of the map near its fixed point.
//
// Steps (central differences, analysis/jacobian.hpp, times LinearizationOptions::step_scale):
// positions 1e-6 m or rad, velocities 1e-5 m/s or rad/s, rotor speeds max(1e-3 rad/s,
// 6e-6 Omega), servo goals 1e-6 rad or m, e_I 1e-6 rad. Truncation error ~h^2, round-off
// ~1e-16 |f| / h: both far below the entries of A for these scales (a position of O(1) m with
// h = 1e-6 m gives ~1e-10 error per entry); in contact the constraint solver's own tolerance
// adds ~tol / h, for which step_scale = 10 is the remedy.
//
// Dominant states use typical magnitudes (analysis::modalAnalysis): 0.01 m, 0.01 rad (tilt,
// attitude), 1 mm (plate, EE), 0.05 m/s, 0.1 rad/s, 0.01 m/s (plate and EE rates), 100 rad/s
// (rotors: a 0.01 rad attitude error asks ~10 rad/s of each of 8 rotors, so a smaller scale
// would name the rotors in every attitude mode), 0.01 rad (e_I); a delayed sample 10x its
// state's (in a mode slower than the delay the copies move with the state, which names it).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aerobull/scenarios/analysis/modal.hpp"
#include "aerobull/scenarios/closed_loop.hpp"

namespace aerobull::scenarios::stability {

struct LinearizationOptions {
  double step_scale = 1.0;  ///< multiplies every finite-difference step above (> 0)
  analysis::ModalOptions modal;
};

struct Linearization {
  double time_s = 0.0;  ///< sim time of the linearization point
  int phase = 0;        ///< phase the next period belongs to
  std::string phase_name;
  double period_s = 0.0;  ///< the control period T
  std::vector<std::string> state_names;
  Eigen::VectorXd steps;              ///< finite-difference step per state
  Eigen::VectorXd typical;            ///< typical magnitude per state (dominant-state shares)
  Eigen::MatrixXd A;                  ///< d x_{k+1} / d x_k
  std::vector<analysis::Mode> modes;  ///< least damped first
  double wall_time_s = 0.0;           ///< time of the linearization (Jacobian and eigenvalues)
};

/// Linearizes `loop` at the point it stands at; the loop is back at that point afterwards
/// (restored from its snapshot). Throws std::invalid_argument when the run has ended, the
/// point is the last step of the scenario, step_scale is not positive, or the mocap velocity
/// path is on; std::runtime_error when a perturbed step ends the run (a failure).
Linearization linearize(ClosedLoop& loop, const LinearizationOptions& options = {});

/// A scenario as the linearization can take it, and what was replaced to get it.
struct LinearizableScenario {
  Scenario scenario;
  std::vector<std::string> replaced;  ///< one line per replaced option, for the user
};

/// Replaces the plant options that are not smooth, or not the same map every control period,
/// by their smooth counterparts: the tilt drive's dead zone (compliance margin and backlash)
/// and goal resolution become 0, its P-law, damping and stall limit stay; the mocap velocity
/// path (sampled at its own rate, held, differenced) becomes the delayed true velocity. Finite
/// differences across a dead zone or a rounding step measure the step, not a slope. The
/// nonlinear runs keep every option; the replaced ones are in `replaced`.
LinearizableScenario linearizable(Scenario scenario);

/// Sim time of the settled point of phase `index`: its start plus settle_s (the start of the
/// window the phase metrics use), or the phase's last step when settle_s is not shorter.
double settledPoint_s(const ClosedLoop& loop, int index);

/// Phase index by name; throws std::invalid_argument listing the names when there is none.
int phaseIndex(const Scenario& scenario, const std::string& name);

}  // namespace aerobull::scenarios::stability
