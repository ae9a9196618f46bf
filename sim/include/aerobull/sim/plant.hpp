// The simulated AEROBULL: a MuJoCo scene driven by the same ActuatorCommand the hardware takes
// and returning the same State the pose estimate gives (the hardware side is hw/, which takes
// the same controller::ActuatorCommand).
//
// One control period (250 Hz, paper) = N physics steps (the model's timestep, 1 ms) of
// zero-order hold: in each, the motor lag advances, thrust k_t Omega^2 (and drag
// (k_b/k_t) x thrust, in the MJCF gear) is applied, the servo goals move at their rate limits,
// MuJoCo steps, warnings are checked and the estimator records the true state.
//
// Deterministic: fixed step, seeded noise, no clock. One Plant per thread (it owns its mjModel
// and mjData). step() does not allocate.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "aerobull/controller/parameters.hpp"
#include "aerobull/controller/types.hpp"
#include "aerobull/sim/battery_model.hpp"
#include "aerobull/sim/contact_sensor.hpp"
#include "aerobull/sim/estimator_model.hpp"
#include "aerobull/sim/geometry_offsets.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/model_options.hpp"
#include "aerobull/sim/motor_model.hpp"
#include "aerobull/sim/plant_snapshot.hpp"
#include "aerobull/sim/rotor_thrust_losses.hpp"
#include "aerobull/sim/servo_model.hpp"
#include "aerobull/sim/stick_slip_friction.hpp"
#include "aerobull/sim/tilt_drive_model.hpp"
#include "aerobull/sim/wall_pose.hpp"

namespace aerobull::sim {

/// Everything of the plant that is not in the MJCF. Physical defaults with their sources are in
/// the member structs and in models/MODEL_CARD.md.
struct PlantConfig {
  /// The simulated vehicle's rotor coefficients and speed limits (k_t, k_b/k_t, Omega_max from
  /// the hover ratio, Omega_min ratio): by default the paper's, the same the controller uses.
  /// k_b/k_t is also in the MJCF actuator gears; the plant refuses a model that disagrees.
  controller::VehicleParams vehicle;
  /// Control loop rate [Hz] (paper: 250 Hz). 1 / rate must be a whole number of physics steps.
  double control_rate_Hz = 250.0;
  MotorModelParams motor;
  ServoParams tilt_servo = tiltServoDefaults();
  ServoParams plate_servo = plateServoDefaults();
  EstimatorParams estimator;
  /// Heights and offsets of the force points the controller assumes in the CoM plane
  /// (geometry_offsets.hpp); all zero in the shipped model.
  GeometryOffsets geometry;
  /// The AX-12A and gear pair as a torque law with dead zone (tilt_drive_model.hpp); off in the
  /// shipped model, which uses the MJCF's stiff PD.
  TiltDriveParams tilt_drive;
  /// Static and kinetic friction at the EE tip (stick_slip_friction.hpp); off in the shipped
  /// model (one coefficient, the scene's or ModelOptions::ee_friction).
  StickSlipParams stick_slip;
  /// Thrust lost by the lower coaxial rotors and by the back rotors under the plate's shadow
  /// (rotor_thrust_losses.hpp); off in the ideal plant.
  RotorThrustLossParams thrust_losses;
  /// The pack's voltage sag lowering the rotors' top speed with current (battery_model.hpp);
  /// off in the ideal plant.
  BatteryParams battery;
  /// Changes to the compiled MJCF (wall pose, EE friction, stiffness, damping), applied once
  /// when the plant is built (sim/model_options.hpp).
  ModelOptions model;
};

/// Initial condition of a run. Velocities of the joints are zero.
struct InitialState {
  Eigen::Vector3d p_WB_W = Eigen::Vector3d(0.0, 0.0, 1.0);  ///< O_B in W [m]
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  ///< [m/s], world frame
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();     ///< [rad/s], body frame
  double plate_position_m = 0.0;                     ///< l [m]; also the plate servo's goal
  double tilt_rad = 0.0;                             ///< alpha [rad]; also the tilt goal
  /// Rotor speeds at t = 0 [rad/s]. NaN entries start at the hover speed
  /// sqrt(m g / (8 k_t)) (airborne start, model mass); set 0 for a start on the ground.
  controller::RotorArray rotor_speed_rad_s = {controller::kNoCommand, controller::kNoCommand,
                                              controller::kNoCommand, controller::kNoCommand,
                                              controller::kNoCommand, controller::kNoCommand,
                                              controller::kNoCommand, controller::kNoCommand};
};

class Plant {
 public:
  /// Loads `scene_path` (throws ModelLoadError, one line naming the file), applies
  /// config.model (applyModelOptions) and checks the model against `config` (the names of
  /// sim/model_names.hpp, rotor gears = +-k_b/k_t, thrust range
  /// >= k_t Omega_max^2, control period a whole number of steps; throws SimulationError).
  /// Then reset() with the default InitialState.
  explicit Plant(const std::string& scene_path, const PlantConfig& config = {});
  /// Same with a model already compiled (e.g. from inline MJCF in a test).
  explicit Plant(ModelPtr model, const PlantConfig& config = {});

  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;
  Plant(Plant&&) = default;
  Plant& operator=(Plant&&) = default;

  /// Back to t = 0 at `initial`; the noise restarts from config.estimator.seed (or `seed`).
  /// The wall pose is kept. Held commands become: tilt and plate goals at the initial
  /// positions, rotors at their initial speeds.
  void reset(const InitialState& initial = {});
  void reset(const InitialState& initial, std::uint64_t seed);

  /// Advances one control period with `command` held.
  /// NaN fields mean "no command" (controller::kNoCommand):
  ///  - tilt or plate NaN: the servo keeps its last goal (what a Dynamixel does);
  ///  - rotor speed NaN: that rotor is disarmed, commanded 0 rad/s (PX4 maps a NaN motor
  ///    setpoint to disarmed), and spins down with the motor lag.
  /// Finite commands are clamped: Omega to [Omega_min, Omega_max], tilt and plate to the
  /// joints' ranges. Throws std::invalid_argument on +-inf; SimulationError on any MuJoCo
  /// warning (divergence, bad numbers, buffers full), after which only reset() is meaningful.
  void step(const controller::ActuatorCommand& command);

  /// The state as the estimator delivers it after the last step (or reset): delayed, noisy.
  const controller::State& state() const { return estimate_; }
  /// The true state of O_B now (same frames and units as state()).
  controller::State trueState() const;

  double time_s() const { return data_->time; }
  double controlPeriod_s() const { return control_period_s_; }
  double physicsStep_s() const { return model_->opt.timestep; }
  int substepsPerControlPeriod() const { return substeps_; }

  /// EE-wall contact wrench in the wall frame, at the end of the last control period.
  const EeContact& eeContact() const { return contact_; }
  /// A vehicle part other than the EE tip touched the wall in the last control period.
  bool crashed() const { return crashed_; }
  /// ... at any time since reset().
  bool crashedSinceReset() const { return crashed_since_reset_; }

  /// Actual rotor speeds Omega_i [rad/s] (index i-1 for the paper's rotor i).
  const controller::RotorArray& rotorSpeeds_rad_s() const { return motors_.speeds_rad_s(); }
  /// Thrust of rotor i (1-based) now, k_t Omega_i^2 times its loss factor [N].
  double rotorThrust_N(int rotor_1based) const;
  /// The nominal top speed Omega_max [rad/s], the reference of every speed ratio.
  double maxRotorSpeed_rad_s() const { return motors_.omegaMax_rad_s(); }
  /// The top speed in force now (below Omega_max under battery sag) [rad/s].
  double rotorSpeedLimit_rad_s() const { return motors_.speedLimit_rad_s(); }
  /// T_i / (k_t Omega_i^2) now and the back discs' shadowed fractions (rotor_thrust_losses.hpp).
  const RotorThrustLosses& thrustLosses() const { return thrust_losses_; }
  const BatteryModel& battery() const { return battery_; }
  /// The command being held, NaN fields resolved as step() documents (rotors as commanded
  /// before clamping).
  const controller::ActuatorCommand& heldCommand() const { return held_; }
  /// Servo goals now (rate limited): tilt [rad], plate [m].
  double tiltGoal_rad() const { return tilt_servo_.goal(); }
  double plateGoal_m() const { return plate_servo_.goal(); }
  /// The EE tip slides on the wall (stick-slip model on), else false.
  bool eeTipSliding() const { return config_.stick_slip.enabled && stick_slip_.sliding(); }
  /// EE spring compression [m] (>= 0 when pressed in).
  double eeCompression_m() const;
  /// Distance from O_B to the foremost point of the EE tip along x_B, in the current
  /// configuration (at rest after reset(): the EE reach the push setpoints use) [m].
  double eeReach_m() const;

  /// Moves the work surface (mjModel body_pos / body_quat, then mj_forward). Throws
  /// SimulationError if the scene has no wall.
  void setWallPose(const WallPose& pose);
  const WallPose& wallPose() const { return wall_pose_; }
  bool hasWall() const { return contact_sensor_.hasWall(); }

  /// Total model mass [kg] (MJCF).
  double totalMass_kg() const { return total_mass_kg_; }
  const PlantConfig& config() const { return config_; }

  /// Everything that determines the plant's future (plant_snapshot.hpp). Allocates.
  PlantSnapshot snapshot() const;
  /// Back to `snapshot` (taken from this plant): the run continues byte-identically. Throws
  /// std::invalid_argument for a snapshot of another model.
  void restore(const PlantSnapshot& snapshot);
  /// Restores a snapshot whose state was edited (a linearization's perturbation): then
  /// mj_forward, the newest estimator entry becomes the (edited) true state, and the estimate
  /// and the contact reading are recomputed from the edited state.
  void restoreEdited(const PlantSnapshot& snapshot);
  /// Switches the estimator noise on or off from the next estimate on (the linearization
  /// turns it off; the delays stay).
  void setEstimatorNoise(bool enabled) { estimator_.setNoiseEnabled(enabled); }

  /// For renderers and read-only tools; every change to the model goes through PlantConfig.
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  /// The compiled model as MJB bytes (mj_saveModel), e.g. for a hash of what ran.
  std::vector<unsigned char> modelBytes() const;

 private:
  /// Tests only (test/sim/plant_test_access.hpp): write access to mjData, e.g. to inject a NaN.
  friend struct PlantTestAccess;

  void checkModel();
  /// Thrust factors and the battery's speed limit from the current mjData (no-ops when off).
  void updateThrustLosses();
  void applyControls();

  PlantConfig config_;
  ModelPtr model_;
  DataPtr data_;
  ContactSensor contact_sensor_;
  MotorModel motors_;
  RateLimitedServo tilt_servo_;
  RateLimitedServo plate_servo_;
  TiltDrive tilt_drive_;
  StickSlipFriction stick_slip_;
  RotorThrustLosses thrust_losses_;
  BatteryModel battery_;
  EstimatorModel estimator_;

  // model indices, looked up once
  int base_body_ = -1;
  int root_qpos_ = -1, root_dof_ = -1;
  int tilt_qpos_ = -1, tilt_dof_ = -1;
  int shift_qpos_ = -1, shift_dof_ = -1;
  int ee_qpos_ = -1, ee_dof_ = -1;
  int ee_tip_geom_ = -1;
  int rotor_actuator_[controller::kNumRotors] = {};
  int tilt_actuator_ = -1, shift_actuator_ = -1;
  double tilt_kv_over_kp_s_ = 0.0;   ///< servo velocity feed-forward factor [s]
  double shift_kv_over_kp_s_ = 0.0;  ///< [s]

  double control_period_s_ = 0.0;
  int substeps_ = 0;
  double total_mass_kg_ = 0.0;
  double hover_speed_rad_s_ = 0.0;

  controller::ActuatorCommand held_;
  controller::State estimate_;
  EeContact contact_;
  bool crashed_ = false;
  bool crashed_since_reset_ = false;
  WallPose wall_pose_;
};

}  // namespace aerobull::sim
