#include "aerobull/scenarios/scenario_plant.hpp"

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/frames.hpp"

namespace aerobull::scenarios {

sim::InitialState initialStateOf(const Scenario& scenario) {
  sim::InitialState initial;
  initial.p_WB_W = scenario.initial.position_W_m;
  initial.R_WB = controller::rotationFromRollPitchYaw(0.0, 0.0, scenario.initial.yaw_rad);
  initial.plate_position_m = scenario.initial.plate_m;
  return initial;
}

sim::PlantConfig plantConfigFor(const Scenario& scenario, std::uint64_t seed) {
  sim::PlantConfig config;
  config.vehicle = scenario.controller.vehicle;  // plant and controller share one vehicle
  config.estimator.seed = seed;
  const PlantOverrides& o = scenario.plant;
  if (o.motor_lag) config.motor.lag_enabled = *o.motor_lag;
  if (o.servo_rate_limits) {
    config.tilt_servo.rate_limit_enabled = *o.servo_rate_limits;
    config.plate_servo.rate_limit_enabled = *o.servo_rate_limits;
  }
  if (o.estimator_noise) config.estimator.noise_enabled = *o.estimator_noise;
  if (o.estimator_latency_s) {
    config.estimator.latency_enabled = *o.estimator_latency_s > 0.0;
    config.estimator.pose_latency_s = *o.estimator_latency_s;
  }
  if (o.ee_tip_height_m) config.geometry.ee_tip_height_m = *o.ee_tip_height_m;
  if (o.hinge_height_m) config.geometry.hinge_height_m = *o.hinge_height_m;
  if (o.back_thrust_offset_m) config.geometry.back_thrust_offset_m = *o.back_thrust_offset_m;
  if (o.tilt_drive) config.tilt_drive.enabled = *o.tilt_drive;
  if (o.tilt_backlash_deg)
    config.tilt_drive.backlash_rad = *o.tilt_backlash_deg * controller::kDegToRad;
  if (o.tilt_compliance_margin_deg) {
    config.tilt_drive.compliance_margin_rad = *o.tilt_compliance_margin_deg * controller::kDegToRad;
  }
  if (o.tilt_stiffness_Nm_per_rad) {
    config.tilt_drive.stiffness_Nm_per_rad = *o.tilt_stiffness_Nm_per_rad;
  }
  if (o.tilt_resolution_deg) {
    config.tilt_drive.resolution_rad = *o.tilt_resolution_deg * controller::kDegToRad;
  }
  if (o.mocap_velocity) config.estimator.mocap_velocity = *o.mocap_velocity;
  if (o.mocap_rate_Hz) config.estimator.mocap_rate_Hz = *o.mocap_rate_Hz;
  if (o.velocity_cutoff_Hz) config.estimator.velocity_filter_cutoff_Hz = *o.velocity_cutoff_Hz;
  // the real motors' top speed: the plant's own, the controller keeps the paper's
  if (o.rotor_hover_speed_ratio) {
    config.vehicle.rotor.hover_speed_ratio = *o.rotor_hover_speed_ratio;
  }
  if (o.stick_slip) config.stick_slip.enabled = *o.stick_slip;
  if (o.ee_static_friction) config.stick_slip.static_coefficient = *o.ee_static_friction;
  if (o.ee_kinetic_friction) config.stick_slip.kinetic_coefficient = *o.ee_kinetic_friction;
  if (o.coaxial_lower_thrust_ratio) {
    config.thrust_losses.coaxial_lower_thrust_ratio = *o.coaxial_lower_thrust_ratio;
  }
  if (o.plate_inflow_loss) config.thrust_losses.plate_inflow_loss = *o.plate_inflow_loss;
  if (o.plate_width_m) config.thrust_losses.plate_width_m = *o.plate_width_m;
  if (o.battery_resistance_Ohm) {
    config.battery.internal_resistance_Ohm = *o.battery_resistance_Ohm;
  }
  if (o.battery_voltage_V) config.battery.open_circuit_voltage_V = *o.battery_voltage_V;
  config.model = o.model;
  config.model.wall = scenario.wall;
  return config;
}

sim::Plant makePlant(const Scenario& scenario, std::uint64_t seed) {
  return makePlant(scenario, plantConfigFor(scenario, seed));
}

sim::Plant makePlant(const Scenario& scenario, const sim::PlantConfig& config) {
  return sim::Plant(scenario.scene_path, config);
}

}  // namespace aerobull::scenarios
