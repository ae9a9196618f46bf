// The tilt drive as the vehicle has it: a Dynamixel AX-12A driving the hinge tube through a
// gear pair. The shipped model drives the hinge with a stiff PD (31 Hz) that follows the
// rate-limited goal exactly; the real drive has
//  - a position resolution of 300 deg / 1024 = 0.293 deg at the servo horn (datasheet),
//  - a compliance margin: no torque while |goal - position| is within it (datasheet, register
//    26/27, default 1 unit = 0.293 deg),
//  - a compliance slope: the torque ramps from 0 to the stall torque over the slope (register
//    28/29, default 32 units = 9.4 deg), i.e. a P law of stiffness T_stall / slope,
//  - back-EMF damping: a DC motor's torque falls linearly from stall to zero at the no-load
//    speed, so the damping is T_stall / omega_noload (datasheet figures),
//  - backlash in the gear pair: the hinge moves freely within it (assumed, see the MODEL_CARD).
// Backlash and compliance margin act in series on the position error seen at the hinge, so
// they form one dead zone of half-width margin + backlash / 2 in which the drive exerts no
// torque. Loads on the hinge (thrust lines off the hinge axis) push the tube to one side of it.
#pragma once

namespace aerobull::sim {

/// Parameters at the hinge (the gear pair is 1:1 in the shipped model; a ratio G scales
/// stiffness and damping by G^2 and the torque limit by G, which the caller folds in).
struct TiltDriveParams {
  /// Off: the MJCF's PD servo (the shipped model). On: the torque law of TiltDrive.
  bool enabled = false;
  /// Position resolution of the goal [rad]: 300 deg / 1024 (AX-12A datasheet).
  double resolution_rad = 0.005113;
  /// Compliance margin [rad], half-width of the servo's own dead band: 1 unit (datasheet
  /// default). Bounds [0, 4 units] = [0, 0.0204] rad.
  double compliance_margin_rad = 0.005113;
  /// Gear-pair backlash [rad], full width. Assumed 0.5 deg for a small spur pair; bounds
  /// [0, 2 deg] = [0, 0.0349] rad (ISO 1328 grades of hobby spur gears to loose printed gears).
  double backlash_rad = 0.0087;
  /// Stiffness of the P law [N m / rad] = stall torque / compliance slope: 1.5 N m over
  /// 32 units (9.4 deg) = 9.16 (datasheet default). Bounds: slopes 8..128 units = [2.29, 36.6].
  double stiffness_Nm_per_rad = 9.16;
  /// Back-EMF damping [N m s / rad] = stall torque / no-load speed = 1.5 / 6.178 (datasheet).
  double damping_Nm_s_per_rad = 0.243;
  /// Stall torque [N m] at 12 V (datasheet).
  double stall_torque_Nm = 1.5;
};

/// The drive's torque law. Pure, no state: the rate limit stays in RateLimitedServo.
class TiltDrive {
 public:
  /// Throws std::invalid_argument for a negative or non-finite parameter.
  explicit TiltDrive(const TiltDriveParams& params = {});

  /// The goal as the servo can represent it: rounded to the resolution [rad].
  double quantizedGoal_rad(double goal_rad) const;

  /// Torque on the hinge [N m] for the servo goal (already rate limited and quantized) and the
  /// hinge's angle [rad] and rate [rad/s]: zero inside the dead zone, else stiffness times the
  /// error beyond it minus the back-EMF damping, limited to +-stall torque.
  double torque_Nm(double goal_rad, double hinge_rad, double hinge_rate_rad_s) const;

  /// Half-width of the dead zone [rad]: compliance margin + backlash / 2.
  double deadZone_rad() const { return dead_zone_rad_; }
  const TiltDriveParams& params() const { return params_; }

 private:
  TiltDriveParams params_;
  double dead_zone_rad_ = 0.0;
};

}  // namespace aerobull::sim
