#include "aerobull/scenarios/sample_recorder.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/frames.hpp"

namespace aerobull::scenarios {
namespace {

using controller::kRadToDeg;

std::array<double, 3> degrees(const Eigen::Vector3d& v_rad) {
  return {v_rad.x() * kRadToDeg, v_rad.y() * kRadToDeg, v_rad.z() * kRadToDeg};
}

}  // namespace

Sample recordSample(const sim::Plant& plant, const controller::State& truth,
                    const ControlStep& step, int phase, std::optional<double> delta_p_m) {
  const sim::EeContact& contact = plant.eeContact();
  const controller::Diagnostics& diag = step.diagnostics;
  Sample s;
  s.time_s = plant.time_s();
  s.phase = phase;
  s.position_m = {truth.p_WB_W.x(), truth.p_WB_W.y(), truth.p_WB_W.z()};
  s.attitude_deg = degrees(controller::rollPitchYawFromRotation(truth.R_WB));
  s.attitude_ref_deg = degrees(controller::rollPitchYawFromRotation(diag.R_WB_desired));
  s.attitude_error_deg =
      Eigen::AngleAxisd(diag.R_WB_desired.transpose() * truth.R_WB).angle() * kRadToDeg;
  s.plate_m = truth.plate_position_m;
  s.plate_ref_m = step.reference.plate_position_m;
  s.tilt_deg = truth.tilt_rad * kRadToDeg;
  s.tilt_ref_deg = step.command.tilt_rad * kRadToDeg;
  s.delta_p_m = delta_p_m.value_or(std::nan(""));
  s.force_N = contact.normal_force_N;
  s.friction_N = contact.friction_force_N;
  s.contact = contact.in_contact;
  const double omega_max = plant.maxRotorSpeed_rad_s();
  for (int i = 0; i < controller::kNumRotors; ++i) {
    s.rotor_ratio[static_cast<std::size_t>(i)] =
        plant.rotorSpeeds_rad_s()[static_cast<std::size_t>(i)] / omega_max;
  }
  s.saturated = diag.allocation.saturated_count;
  return s;
}

}  // namespace aerobull::scenarios
