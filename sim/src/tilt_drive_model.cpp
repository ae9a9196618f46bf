#include "aerobull/sim/tilt_drive_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerobull::sim {

TiltDrive::TiltDrive(const TiltDriveParams& params) : params_(params) {
  const double values[] = {params.resolution_rad,       params.compliance_margin_rad,
                           params.backlash_rad,         params.stiffness_Nm_per_rad,
                           params.damping_Nm_s_per_rad, params.stall_torque_Nm};
  for (double v : values) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument("TiltDrive: every parameter must be finite and >= 0");
    }
  }
  dead_zone_rad_ = params.compliance_margin_rad + 0.5 * params.backlash_rad;
}

double TiltDrive::quantizedGoal_rad(double goal_rad) const {
  const double q = params_.resolution_rad;
  return q > 0.0 ? q * std::round(goal_rad / q) : goal_rad;
}

double TiltDrive::torque_Nm(double goal_rad, double hinge_rad, double hinge_rate_rad_s) const {
  const double error = goal_rad - hinge_rad;
  // inside the dead zone the gear teeth are apart or the servo is idle: the hinge is free
  if (std::abs(error) <= dead_zone_rad_) return 0.0;
  const double beyond = error - std::copysign(dead_zone_rad_, error);
  const double torque =
      params_.stiffness_Nm_per_rad * beyond - params_.damping_Nm_s_per_rad * hinge_rate_rad_s;
  return std::clamp(torque, -params_.stall_torque_Nm, params_.stall_torque_Nm);
}

}  // namespace aerobull::sim
