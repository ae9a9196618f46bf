// A pushing scenario as the runner executes it: parsed and validated from YAML by
// scenario_loader, all angles in radians and lengths in metres from here on.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "aerobull/controller/parameters.hpp"
#include "aerobull/sim/model_options.hpp"
#include "aerobull/sim/wall_pose.hpp"

namespace aerobull::scenarios {

/// One phase: a setpoint held for duration_s; its metrics are taken after settle_s.
struct Phase {
  std::string name;
  double duration_s = 0.0;
  double settle_s = 0.0;
  /// Absolute O_B waypoint in the world [m] ...
  std::optional<Eigen::Vector3d> waypoint_W_m;
  /// ... or a push: the setpoint lies delta_p behind the contact point along the wall's inward
  /// normal, the contact point being where O_B is when the EE first touches the wall (see
  /// README, "delta_p"). Before the first touch the setpoint is delta_p behind the point where
  /// O_B would be at touch, as computed from the wall pose and the EE reach.
  std::optional<double> delta_p_m;
  double plate_m = 0.0;    ///< plate target l* [m]
  double pitch_rad = 0.0;  ///< pitch reference theta* [rad]
  double yaw_rad = 0.0;    ///< yaw reference psi* [rad]
  /// Line of the phase in its file, for messages.
  int line = 0;

  bool isPush() const { return delta_p_m.has_value(); }
};

/// Plant options (documented in models/MODEL_CARD.md); unset keeps sim::PlantConfig's default
/// (the paper's ideal plant). A scenario's options are its own `plant:` keys over the shipped
/// plant file models/plant.yaml (the calibrated options), unless it says `plant: {base: ideal}`.
/// plantConfigFor() (scenarios/scenario_plant.hpp) turns them into a sim::PlantConfig.
struct PlantOverrides {
  std::optional<bool> motor_lag;
  std::optional<bool> servo_rate_limits;
  std::optional<bool> estimator_noise;
  std::optional<double> estimator_latency_s;
  /// The options that change the compiled MJCF (EE friction, stiffness, damping), as sim/
  /// applies them; its `wall` stays unset here, Scenario::wall is the one wall pose.
  sim::ModelOptions model;
  // geometry offsets of the force points (sim::GeometryOffsets)
  std::optional<double> ee_tip_height_m;
  std::optional<double> hinge_height_m;
  std::optional<double> back_thrust_offset_m;
  // the AX-12A tilt drive's torque law (sim::TiltDriveParams)
  std::optional<bool> tilt_drive;
  std::optional<double> tilt_backlash_deg;
  std::optional<double> tilt_compliance_margin_deg;
  std::optional<double> tilt_stiffness_Nm_per_rad;
  std::optional<double> tilt_resolution_deg;
  // velocity from differenced motion capture (sim::EstimatorParams)
  std::optional<bool> mocap_velocity;
  std::optional<double> mocap_rate_Hz;
  std::optional<double> velocity_cutoff_Hz;
  // the real rotors' top speed, as a hover speed ratio (plant only; the controller keeps its own)
  std::optional<double> rotor_hover_speed_ratio;
  // static and kinetic friction at the tip (sim::StickSlipParams)
  std::optional<bool> stick_slip;
  std::optional<double> ee_static_friction;
  std::optional<double> ee_kinetic_friction;
  // thrust lost by the lower coaxial rotors and under the plate's shadow
  // (sim::RotorThrustLossParams)
  std::optional<double> coaxial_lower_thrust_ratio;
  std::optional<double> plate_inflow_loss;
  std::optional<double> plate_width_m;
  // the pack's voltage sag with current (sim::BatteryParams)
  std::optional<double> battery_resistance_Ohm;
  std::optional<double> battery_voltage_V;
};

struct InitialState {
  Eigen::Vector3d position_W_m{0.0, 0.0, 1.0};
  double yaw_rad = 0.0;
  double plate_m = 0.0;
};

/// A point the paper measured, drawn next to the simulation in force_vs_delta_p.png.
struct PaperPoint {
  std::string phase;  ///< the phase of this scenario it corresponds to
  double delta_p_m = 0.0;
  double force_N = 0.0;                                               ///< NaN: not reported
  double max_speed_ratio = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not reported
  std::string behaviour;  ///< what the paper says of the phase
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_path;  ///< the YAML file it came from
  std::string scene_path;   ///< MJCF scene, resolved to an existing file
  std::uint64_t seed = 1;
  sim::WallPose wall;  ///< the work surface (the scene's defaults unless the file sets it)
  InitialState initial;
  controller::ControllerParams controller;  ///< paper defaults with the file's overrides
  PlantOverrides plant;
  /// The shipped plant file its options start from (models/plant.yaml); empty: the ideal plant.
  std::string plant_base_path;
  std::vector<Phase> phases;
  std::vector<PaperPoint> paper_points;

  double duration_s() const {
    double t = 0.0;
    for (const Phase& p : phases) t += p.duration_s;
    return t;
  }
};

}  // namespace aerobull::scenarios
