// The flight controller of the paper (Fig. "Overall control framework"): selective impedance
// -> desired attitude -> geometric attitude control -> tilt and allocation. The same object
// runs in the simulator (sim/) and on the companion computer (hw/). No clocks, no I/O, no heap
// allocation in update().
#pragma once

#include "aerobull/controller/attitude_controller.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/controller/types.hpp"

namespace aerobull::controller {

class Controller {
 public:
  explicit Controller(const ControllerParams& params = {});

  /// One control step. l for I(l), G(l) is the measured state.plate_position_m (one source for
  /// l, so the caller cannot pass two that disagree). dt_s is the time since the previous
  /// step [s], used by the attitude integral only; a caller clamps it (sim/, hw/ do).
  /// The plate target of the command is reference.plate_position_m limited to
  /// [0, vehicle.plate_limit_m]; a clamp is reported in diagnostics().plate_target_clamped
  /// (callers validate setpoints first; this is the last guard, never a silent one).
  /// Returns alpha* and Omega* = sqrt(lambda*) with lambda* bounded to
  /// [(min_speed_ratio Omega_max)^2, Omega_max^2].
  ActuatorCommand update(const State& state, const Reference& reference, double dt_s);

  /// Forgets the attitude integral (e.g. on arming).
  void reset();

  const Diagnostics& diagnostics() const { return diagnostics_; }
  /// The attitude integral e_I [rad], body frame; the only state update() carries over besides
  /// the diagnostics. The setter is for a linearization of the closed loop.
  const Eigen::Vector3d& attitudeIntegral() const { return attitude_.integralError(); }
  void setAttitudeIntegral(const Eigen::Vector3d& e_I) { attitude_.setIntegralError(e_I); }
  const ControllerParams& params() const { return params_; }
  double maxRotorSpeed_rad_s() const { return omega_max_rad_s_; }

 private:
  ControllerParams params_;
  AttitudeController attitude_;
  double omega_max_rad_s_;
  Diagnostics diagnostics_;
};

}  // namespace aerobull::controller
