#include "aerobull/controller/controller.hpp"

#include <algorithm>
#include <cmath>

#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/desired_attitude.hpp"
#include "aerobull/controller/finite.hpp"
#include "aerobull/controller/impedance_controller.hpp"
#include "aerobull/controller/vehicle_model.hpp"

namespace aerobull::controller {
Controller::Controller(const ControllerParams& params)
    : params_(params),
      attitude_(params.gains),
      omega_max_rad_s_(params.vehicle.maxRotorSpeed_rad_s()) {}

void Controller::reset() {
  attitude_.reset();
  diagnostics_ = Diagnostics{};
}

ActuatorCommand Controller::update(const State& state, const Reference& reference, double dt_s) {
  const VehicleParams& vehicle = params_.vehicle;
  Diagnostics& diag = diagnostics_;

  // a NaN in is "no command" out: the adapters hold or disarm on it, nothing is computed from it
  diag.input_invalid = !isFinite(state) || !isFinite(reference) || !std::isfinite(dt_s);
  if (diag.input_invalid) return ActuatorCommand{};

  // selective impedance on O_B, world frame
  diag.e_p_W = state.p_WB_W - reference.p_W;
  diag.e_v_W = state.v_WB_W - reference.v_W;
  const Eigen::Vector3d w_W = state.R_WB * state.w_B;
  diag.F_W_desired = impedanceForce_W(params_.gains, vehicle.mass.m_kg, diag.e_p_W, diag.e_v_W,
                                      reference.a_W, w_W, state.v_WB_W);

  // roll absorbs what y_B cannot push; pitch and yaw come from the reference
  const DesiredAttitude desired =
      desiredAttitude(diag.F_W_desired, reference.pitch_rad, reference.yaw_rad);
  diag.roll_desired_rad = desired.roll_rad;
  diag.R_WB_desired = desired.R_WB;
  diag.F_B_desired = Eigen::Vector3d(desired.F1_N, 0.0, desired.F3_N);

  // attitude with the model at the measured plate position
  const double l = state.plate_position_m;
  const Eigen::Matrix3d I_l = inertia_kgm2(vehicle.inertia, l);
  const Eigen::Matrix<double, 6, 1> G = gravityWrench_B(vehicle.mass, state.R_WB, l);
  const AttitudeController::Output att = attitude_.update(
      state.R_WB, state.w_B, desired.R_WB, reference.w_B, reference.dw_B, I_l, G.tail<3>(), dt_s);
  diag.e_R = att.e_R;
  diag.e_w = att.e_w;
  diag.e_I = att.e_I;
  diag.torque_B_desired = att.torque_B;

  // tilt, then squared speeds within [Omega_min^2, Omega_max^2]
  diag.tilt_desired_rad = desiredTilt_rad(vehicle.geometry, desired.F1_N, desired.F3_N,
                                          att.torque_B.y(), &diag.tilt_clamped);
  Wrench wrench;
  wrench << diag.F_B_desired, att.torque_B;
  const double omega_min = vehicle.rotor.min_speed_ratio * omega_max_rad_s_;
  diag.allocation =
      allocate(allocationMatrix(vehicle.geometry, vehicle.rotor, diag.tilt_desired_rad), wrench,
               omega_min * omega_min, omega_max_rad_s_ * omega_max_rad_s_);

  ActuatorCommand command;
  command.tilt_rad = diag.tilt_desired_rad;
  for (int i = 0; i < kNumRotors; ++i) {
    command.rotor_speed_rad_s[i] = std::sqrt(diag.allocation.lambda_rad2_s2[i]);
  }
  command.plate_position_m = std::clamp(reference.plate_position_m, 0.0, vehicle.plate_limit_m);
  diag.plate_target_clamped = command.plate_position_m != reference.plate_position_m;
  return command;
}

}  // namespace aerobull::controller
