// Everything of a sim::Plant that determines its future: MuJoCo's mjData (qpos, qvel, act,
// ctrl, qacc_warmstart, time, warning counters; copied whole with mj_copyData), the motor and
// servo states, the estimator's delay buffer and noise generator, the stick-slip state, the held
// command, the last estimate and contact reading and the crash flags. The model (mjModel) is not
// in it: a snapshot restores only into the plant it was taken from (or one built from the same
// scene and configuration, with no setWallPose() in between).
//
// Plant::restore(snapshot) continues a run byte-identically; the members are public so that a
// linearization can edit a copy (stability/linearize.cpp) and restore it with
// Plant::restoreEdited(), which recomputes what derives from the edited state.
#pragma once

#include <mujoco/mujoco.h>

#include "aerobull/controller/types.hpp"
#include "aerobull/sim/contact_sensor.hpp"
#include "aerobull/sim/estimator_model.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/motor_model.hpp"
#include "aerobull/sim/rotor_thrust_losses.hpp"
#include "aerobull/sim/servo_model.hpp"
#include "aerobull/sim/stick_slip_friction.hpp"

namespace aerobull::sim {

struct PlantSnapshot {
  PlantSnapshot() = default;
  /// Deep copies: a fresh mjData filled by mj_copyData (allocates; not for a step loop).
  PlantSnapshot(const PlantSnapshot& other);
  PlantSnapshot& operator=(const PlantSnapshot& other);
  PlantSnapshot(PlantSnapshot&&) = default;
  PlantSnapshot& operator=(PlantSnapshot&&) = default;

  const mjModel* model = nullptr;  ///< the plant's model the data belongs to (not owned)
  DataPtr data;
  MotorModel motors;
  RateLimitedServo tilt_servo;
  RateLimitedServo plate_servo;
  StickSlipFriction stick_slip;
  RotorThrustLosses thrust_losses;
  EstimatorModel estimator;
  controller::ActuatorCommand held;
  controller::State estimate;
  EeContact contact;
  bool crashed = false;
  bool crashed_since_reset = false;
};

}  // namespace aerobull::sim
