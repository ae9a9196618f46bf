// Plant::snapshot / restore (plant_snapshot.hpp): the whole mjData through mj_copyData (qpos,
// qvel, act, ctrl, qacc_warmstart, time and the warning counters all matter for a
// byte-identical continuation), the actuator and estimator models by value.
#include "aerobull/sim/plant_snapshot.hpp"

#include <stdexcept>

#include "aerobull/sim/mujoco_error.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::sim {

PlantSnapshot::PlantSnapshot(const PlantSnapshot& other)
    : model(other.model),
      motors(other.motors),
      tilt_servo(other.tilt_servo),
      plate_servo(other.plate_servo),
      stick_slip(other.stick_slip),
      thrust_losses(other.thrust_losses),
      estimator(other.estimator),
      held(other.held),
      estimate(other.estimate),
      contact(other.contact),
      crashed(other.crashed),
      crashed_since_reset(other.crashed_since_reset) {
  if (other.data) {
    data = makeData(model);
    mj_copyData(data.get(), model, other.data.get());
  }
}

PlantSnapshot& PlantSnapshot::operator=(const PlantSnapshot& other) {
  if (this != &other) *this = PlantSnapshot(other);
  return *this;
}

PlantSnapshot Plant::snapshot() const {
  PlantSnapshot s;
  s.model = model_.get();
  s.data = makeData(model_.get());
  mj_copyData(s.data.get(), model_.get(), data_.get());
  s.motors = motors_;
  s.tilt_servo = tilt_servo_;
  s.plate_servo = plate_servo_;
  s.stick_slip = stick_slip_;
  s.thrust_losses = thrust_losses_;
  s.estimator = estimator_;
  s.held = held_;
  s.estimate = estimate_;
  s.contact = contact_;
  s.crashed = crashed_;
  s.crashed_since_reset = crashed_since_reset_;
  return s;
}

void Plant::restore(const PlantSnapshot& s) {
  if (s.model != model_.get() || !s.data) {
    throw std::invalid_argument("Plant::restore: the snapshot was taken from another plant");
  }
  clearMujocoWarnings();
  mj_copyData(data_.get(), model_.get(), s.data.get());
  motors_ = s.motors;
  tilt_servo_ = s.tilt_servo;
  plate_servo_ = s.plate_servo;
  stick_slip_ = s.stick_slip;
  thrust_losses_ = s.thrust_losses;
  estimator_ = s.estimator;
  held_ = s.held;
  estimate_ = s.estimate;
  contact_ = s.contact;
  crashed_ = s.crashed;
  crashed_since_reset_ = s.crashed_since_reset;
}

void Plant::restoreEdited(const PlantSnapshot& s) {
  restore(s);
  mjData* d = data_.get();
  updateThrustLosses();
  applyControls();
  mj_forward(model_.get(), d);
  throwIfMujocoWarning(d, "Plant::restoreEdited");
  estimator_.history(0) = trueState();
  estimate_ = estimator_.estimate(d->qpos[shift_qpos_], d->qpos[tilt_qpos_]);
  contact_ = contact_sensor_.measure(model_.get(), d);
}

}  // namespace aerobull::sim
