#include "aerobull/sim/plant.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "apply_model_options.hpp"

namespace aerobull::sim {
namespace {

using controller::kNumRotors;

// The control period must be a whole number of physics steps; this much relative slack
// absorbs the round-off of 1/250 Hz / 0.001 s.
constexpr double kSubstepRelativeTolerance = 1e-9;
// The MJCF rotor gear must carry the same k_b/k_t as the rotor parameters: both are typed-in
// decimals of the paper's 0.0277 m, so they agree to round-off.
constexpr double kGearTolerance_m = 1e-12;
// The MJCF thrust range may exceed k_t Omega_max^2 but must not cut it: it is written with 6
// significant digits (15.3036 N).
constexpr double kThrustRangeRelativeTolerance = 1e-5;

int requireId(const mjModel* m, mjtObj type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw SimulationError(std::string("model has no ") + what + " '" + name + "'");
  return id;
}

void requireJoint(const mjModel* m, int joint, int type, const char* name) {
  if (m->jnt_type[joint] != type) {
    throw SimulationError(std::string("model joint '") + name + "' has the wrong type");
  }
}

/// ctrl = goal + kv/kp * goal rate turns the MJCF's PD (kp (ctrl - q) - kv qdot) into
/// kp (goal - q) + kv (goal rate - qdot): the servo's loop with velocity feed-forward.
double servoFeedForward_s(const mjModel* m, int actuator, const char* name) {
  const double kp = m->actuator_gainprm[actuator * mjNGAIN];
  const double* bias = m->actuator_biasprm + actuator * mjNBIAS;
  const bool pd = m->actuator_gaintype[actuator] == mjGAIN_FIXED &&
                  m->actuator_biastype[actuator] == mjBIAS_AFFINE && kp > 0.0 && bias[0] == 0.0 &&
                  bias[1] == -kp && bias[2] <= 0.0;
  if (!pd) {
    throw SimulationError(std::string("actuator '") + name +
                          "' must be a PD position servo (gain kp, bias 0 -kp -kv)");
  }
  return -bias[2] / kp;
}

void rejectInfinite(double value, const char* what) {
  if (std::isinf(value))
    throw std::invalid_argument(std::string("Plant::step: ") + what + " is inf");
}

}  // namespace

Plant::Plant(const std::string& scene_path, const PlantConfig& config)
    : Plant(loadModel(scene_path), config) {}

Plant::Plant(ModelPtr model, const PlantConfig& config)
    : config_(config),
      model_(std::move(model)),
      data_(makeData(model_.get())),
      contact_sensor_(model_.get()),
      tilt_drive_(config.tilt_drive) {
  // the scene file's wall pose, then the configuration's changes to the model
  if (contact_sensor_.hasWall()) {
    const int wall = contact_sensor_.wallBody();
    const Eigen::Matrix3d R_WS = controller::rotationFromWxyz(model_->body_quat + 4 * wall);
    wall_pose_.distance_m = model_->body_pos[3 * wall];
    wall_pose_.pivot_height_m = model_->body_pos[3 * wall + 2];
    wall_pose_.inclination_rad = std::atan2(R_WS(0, 2), R_WS(0, 0));
  }
  applyModelOptions(model_.get(), contact_sensor_.hasWall() ? contact_sensor_.wallBody() : -1,
                    config_.model);
  if (config_.model.wall) wall_pose_ = *config_.model.wall;
  checkModel();
  applyGeometryOffsets(model_.get(), data_.get(), config_.geometry);
  if (config_.stick_slip.enabled) {
    if (!contact_sensor_.hasWall()) throw SimulationError("stick-slip needs a scene with a wall");
    stick_slip_.configure(model_.get(), contact_sensor_.eeTipGeom(), contact_sensor_.wallGeom(),
                          config_.stick_slip);
  }
  if (config_.tilt_drive.enabled) {
    // the drive's torque law replaces the MJCF's PD: ctrl becomes the hinge torque
    mjModel* m = model_.get();
    const int a = tilt_actuator_;
    std::fill(m->actuator_gainprm + a * mjNGAIN, m->actuator_gainprm + (a + 1) * mjNGAIN, 0.0);
    std::fill(m->actuator_biasprm + a * mjNBIAS, m->actuator_biasprm + (a + 1) * mjNBIAS, 0.0);
    m->actuator_gainprm[a * mjNGAIN] = 1.0;
    m->actuator_biastype[a] = mjBIAS_NONE;
    m->actuator_forcerange[2 * a] = -config_.tilt_drive.stall_torque_Nm;
    m->actuator_forcerange[2 * a + 1] = config_.tilt_drive.stall_torque_Nm;
    m->actuator_forcelimited[a] = 1;
  }
  const double dt = model_->opt.timestep;
  const double omega_max = config_.vehicle.maxRotorSpeed_rad_s();
  motors_.configure(config_.motor, config_.vehicle.rotor.min_speed_ratio * omega_max, omega_max,
                    dt);
  thrust_losses_.configure(model_.get(), config_.thrust_losses);
  battery_.configure(config_.battery, config_.vehicle.rotor.kt_N_s2,
                     config_.vehicle.rotor.kb_over_kt_m, hover_speed_rad_s_);
  const int tilt_joint = mj_name2id(model_.get(), mjOBJ_JOINT, names::kTiltJoint);
  const int shift_joint = mj_name2id(model_.get(), mjOBJ_JOINT, names::kShiftJoint);
  tilt_servo_.configure(config_.tilt_servo, model_->jnt_range[2 * tilt_joint],
                        model_->jnt_range[2 * tilt_joint + 1]);
  plate_servo_.configure(config_.plate_servo, model_->jnt_range[2 * shift_joint],
                         model_->jnt_range[2 * shift_joint + 1]);
  estimator_.configure(config_.estimator, dt);
  reset();
}

void Plant::checkModel() {
  const mjModel* m = model_.get();
  base_body_ = requireId(m, mjOBJ_BODY, names::kBaseBody, "body");
  const int root = requireId(m, mjOBJ_JOINT, names::kRootJoint, "joint");
  const int tilt = requireId(m, mjOBJ_JOINT, names::kTiltJoint, "joint");
  const int shift = requireId(m, mjOBJ_JOINT, names::kShiftJoint, "joint");
  const int ee = requireId(m, mjOBJ_JOINT, names::kEeJoint, "joint");
  requireJoint(m, root, mjJNT_FREE, names::kRootJoint);
  requireJoint(m, tilt, mjJNT_HINGE, names::kTiltJoint);
  requireJoint(m, shift, mjJNT_SLIDE, names::kShiftJoint);
  requireJoint(m, ee, mjJNT_SLIDE, names::kEeJoint);
  if (m->jnt_bodyid[root] != base_body_) {
    throw SimulationError("the free joint 'root' must belong to body 'base'");
  }
  root_qpos_ = m->jnt_qposadr[root];
  root_dof_ = m->jnt_dofadr[root];
  tilt_qpos_ = m->jnt_qposadr[tilt];
  tilt_dof_ = m->jnt_dofadr[tilt];
  shift_qpos_ = m->jnt_qposadr[shift];
  shift_dof_ = m->jnt_dofadr[shift];
  ee_qpos_ = m->jnt_qposadr[ee];
  ee_dof_ = m->jnt_dofadr[ee];
  ee_tip_geom_ = mj_name2id(m, mjOBJ_GEOM, names::kEeTipGeom);  // optional: eeReach_m() needs it

  // rotor actuators: site transmission, thrust along the site z, drag torque (-1)^i k_b/k_t
  const controller::RotorParams& rotor = config_.vehicle.rotor;
  const double thrust_max_N = rotor.kt_N_s2 * std::pow(config_.vehicle.maxRotorSpeed_rad_s(), 2);
  for (int i = 0; i < kNumRotors; ++i) {
    const char* name = names::kRotors[static_cast<std::size_t>(i)];
    const int a = requireId(m, mjOBJ_ACTUATOR, name, "actuator");
    const int site = requireId(m, mjOBJ_SITE, name, "site");
    rotor_actuator_[i] = a;
    if (m->actuator_trntype[a] != mjTRN_SITE || m->actuator_trnid[2 * a] != site) {
      throw SimulationError(std::string("actuator '") + name + "' must act on site '" + name + "'");
    }
    const double* gear = m->actuator_gear + 6 * a;
    const double drag = controller::dragSign(i + 1) * rotor.kb_over_kt_m;
    const bool gear_ok = gear[0] == 0.0 && gear[1] == 0.0 && gear[2] == 1.0 && gear[3] == 0.0 &&
                         gear[4] == 0.0 && std::abs(gear[5] - drag) <= kGearTolerance_m;
    if (!gear_ok) {
      throw SimulationError(std::string("actuator '") + name + "' gear must be 0 0 1 0 0 " +
                            std::to_string(drag) + " (thrust along z, drag (-1)^i k_b/k_t)");
    }
    const bool range_ok =
        !m->actuator_ctrllimited[a] ||
        (m->actuator_ctrlrange[2 * a] <= 0.0 &&
         m->actuator_ctrlrange[2 * a + 1] >= thrust_max_N * (1.0 - kThrustRangeRelativeTolerance));
    if (!range_ok) {
      throw SimulationError(std::string("actuator '") + name +
                            "' ctrlrange cuts the thrust range [0, k_t Omega_max^2] = [0, " +
                            std::to_string(thrust_max_N) + "] N");
    }
  }
  tilt_actuator_ = requireId(m, mjOBJ_ACTUATOR, names::kTiltServo, "actuator");
  shift_actuator_ = requireId(m, mjOBJ_ACTUATOR, names::kShiftServo, "actuator");
  if (m->actuator_trnid[2 * tilt_actuator_] != tilt ||
      m->actuator_trnid[2 * shift_actuator_] != shift) {
    throw SimulationError(
        "actuators 'tilt_servo' / 'shift_servo' must drive joints 'tilt' / 'shift'");
  }
  tilt_kv_over_kp_s_ = servoFeedForward_s(m, tilt_actuator_, names::kTiltServo);
  shift_kv_over_kp_s_ = servoFeedForward_s(m, shift_actuator_, names::kShiftServo);

  // the control period in whole physics steps
  if (!(config_.control_rate_Hz > 0.0)) throw SimulationError("control rate must be > 0 Hz");
  control_period_s_ = 1.0 / config_.control_rate_Hz;
  const double ratio = control_period_s_ / m->opt.timestep;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > kSubstepRelativeTolerance * ratio) {
    throw SimulationError("control period " + std::to_string(control_period_s_) +
                          " s is not a whole number of physics steps of " +
                          std::to_string(m->opt.timestep) + " s");
  }

  total_mass_kg_ = mj_getTotalmass(m);
  const double gravity_m_s2 = mju_norm3(m->opt.gravity);
  hover_speed_rad_s_ = std::sqrt(total_mass_kg_ * gravity_m_s2 / (kNumRotors * rotor.kt_N_s2));
}

void Plant::reset(const InitialState& initial) { reset(initial, config_.estimator.seed); }

void Plant::reset(const InitialState& initial, std::uint64_t seed) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  clearMujocoWarnings();
  mj_resetData(m, d);

  // pose and twist of O_B: free joint qpos = [p_WB_W, q_WB (w x y z)], qvel = [v_WB_W, w_B]
  double* q = d->qpos + root_qpos_;
  for (int k = 0; k < 3; ++k) q[k] = initial.p_WB_W[k];
  controller::rotationToWxyz(initial.R_WB, q + 3);
  double* v = d->qvel + root_dof_;
  for (int k = 0; k < 3; ++k) {
    v[k] = initial.v_WB_W[k];
    v[3 + k] = initial.w_B[k];
  }
  tilt_servo_.reset(initial.tilt_rad);
  stick_slip_.reset();
  plate_servo_.reset(initial.plate_position_m);
  d->qpos[tilt_qpos_] = tilt_servo_.goal();
  d->qpos[shift_qpos_] = plate_servo_.goal();

  controller::RotorArray omega0 = initial.rotor_speed_rad_s;
  for (double& w : omega0) {
    if (std::isnan(w)) w = hover_speed_rad_s_;
  }
  motors_.setSpeedLimitScale(1.0);
  motors_.reset(omega0);
  held_.tilt_rad = tilt_servo_.goal();
  held_.plate_position_m = plate_servo_.goal();
  held_.rotor_speed_rad_s = motors_.speeds_rad_s();
  if (config_.thrust_losses.enabled()) mj_kinematics(m, d);  // the site frames of the new pose
  updateThrustLosses();
  applyControls();

  mj_forward(m, d);
  throwIfMujocoWarning(d, "Plant::reset");
  estimator_.reset(trueState(), seed);
  estimate_ = estimator_.estimate(d->qpos[shift_qpos_], d->qpos[tilt_qpos_]);
  contact_ = contact_sensor_.measure(m, d);
  crashed_ = contact_sensor_.crashContact(d);
  crashed_since_reset_ = crashed_;
}

void Plant::updateThrustLosses() {
  thrust_losses_.update(model_.get(), data_.get());
  if (battery_.params().enabled()) {
    motors_.setSpeedLimitScale(battery_.speedLimitScale(motors_.speeds_rad_s()));
  }
}

void Plant::applyControls() {
  mjData* d = data_.get();
  const double kt = config_.vehicle.rotor.kt_N_s2;
  const controller::RotorArray& omega = motors_.speeds_rad_s();
  const controller::RotorArray& factor = thrust_losses_.factors();
  for (int i = 0; i < kNumRotors; ++i) {
    d->ctrl[rotor_actuator_[i]] = kt * omega[i] * omega[i] * factor[i];
  }
  if (config_.tilt_drive.enabled) {
    d->ctrl[tilt_actuator_] = tilt_drive_.torque_Nm(
        tilt_drive_.quantizedGoal_rad(tilt_servo_.goal()), d->qpos[tilt_qpos_], d->qvel[tilt_dof_]);
  } else {
    d->ctrl[tilt_actuator_] = tilt_servo_.goal() + tilt_kv_over_kp_s_ * tilt_servo_.goalRate();
  }
  d->ctrl[shift_actuator_] = plate_servo_.goal() + shift_kv_over_kp_s_ * plate_servo_.goalRate();
}

void Plant::step(const controller::ActuatorCommand& command) {
  // resolve "no command": servos hold their goal, a rotor without a setpoint is disarmed
  rejectInfinite(command.tilt_rad, "tilt command");
  rejectInfinite(command.plate_position_m, "plate command");
  if (!std::isnan(command.tilt_rad)) held_.tilt_rad = command.tilt_rad;
  if (!std::isnan(command.plate_position_m)) held_.plate_position_m = command.plate_position_m;
  for (int i = 0; i < kNumRotors; ++i) {
    const double w = command.rotor_speed_rad_s[static_cast<std::size_t>(i)];
    rejectInfinite(w, "rotor speed command");
    held_.rotor_speed_rad_s[static_cast<std::size_t>(i)] = std::isnan(w) ? 0.0 : w;
  }

  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double dt = m->opt.timestep;
  bool crashed = false;
  for (int s = 0; s < substeps_; ++s) {
    updateThrustLosses();  // from the last step's kinematics, one physics step old
    motors_.step(held_.rotor_speed_rad_s);
    tilt_servo_.step(held_.tilt_rad, dt);
    plate_servo_.step(held_.plate_position_m, dt);
    applyControls();
    if (config_.stick_slip.enabled) stick_slip_.update(model_.get(), d);
    mj_step(m, d);
    throwIfMujocoWarning(d, "Plant::step");
    crashed = crashed || contact_sensor_.crashContact(d);
    estimator_.push(trueState());
  }
  crashed_ = crashed;
  crashed_since_reset_ = crashed_since_reset_ || crashed;
  contact_ = contact_sensor_.measure(m, d);
  estimate_ = estimator_.estimate(d->qpos[shift_qpos_], d->qpos[tilt_qpos_]);
}

controller::State Plant::trueState() const {
  const mjData* d = data_.get();
  controller::State s;
  const double* q = d->qpos + root_qpos_;
  const double* v = d->qvel + root_dof_;
  s.p_WB_W = Eigen::Vector3d(q[0], q[1], q[2]);
  s.R_WB = controller::rotationFromWxyz(q + 3);
  // free joint: linear velocity of the body origin in W, angular velocity in the body frame
  s.v_WB_W = Eigen::Vector3d(v[0], v[1], v[2]);
  s.w_B = Eigen::Vector3d(v[3], v[4], v[5]);
  s.plate_position_m = d->qpos[shift_qpos_];
  s.tilt_rad = d->qpos[tilt_qpos_];
  return s;
}

double Plant::rotorThrust_N(int rotor_1based) const {
  if (rotor_1based < 1 || rotor_1based > kNumRotors) {
    throw std::out_of_range("rotor index must be 1..8");
  }
  const auto i = static_cast<std::size_t>(rotor_1based - 1);
  const double w = motors_.speeds_rad_s()[i];
  return config_.vehicle.rotor.kt_N_s2 * w * w * thrust_losses_.factors()[i];
}

double Plant::eeCompression_m() const { return -data_->qpos[ee_qpos_]; }

double Plant::eeReach_m() const {
  if (ee_tip_geom_ < 0) throw SimulationError("model has no geom 'ee_tip'");
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const Eigen::Map<const Eigen::Vector3d> tip_W(d->geom_xpos + 3 * ee_tip_geom_);
  const Eigen::Map<const Eigen::Vector3d> base_W(d->xpos + 3 * base_body_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat +
                                                                            9 * base_body_);
  // the tip is a sphere: its foremost point is one radius ahead of its centre
  return (R_WB.transpose() * (tip_W - base_W)).x() + m->geom_size[3 * ee_tip_geom_];
}

std::vector<unsigned char> Plant::modelBytes() const {
  const mjModel* m = model_.get();
  const int size = mj_sizeModel(m);
  std::vector<unsigned char> buffer(static_cast<std::size_t>(size));
  mj_saveModel(m, nullptr, buffer.data(), size);
  return buffer;
}

void Plant::setWallPose(const WallPose& pose) {
  mjModel* m = model_.get();
  applyWallPose(m, contact_sensor_.hasWall() ? contact_sensor_.wallBody() : -1, pose);
  wall_pose_ = pose;
  mj_forward(m, data_.get());
  throwIfMujocoWarning(data_.get(), "Plant::setWallPose");
  contact_ = contact_sensor_.measure(m, data_.get());
}

}  // namespace aerobull::sim
