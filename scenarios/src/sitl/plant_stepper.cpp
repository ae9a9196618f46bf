#include "aerobull/scenarios/sitl/plant_stepper.hpp"
#include "aerobull/controller/angles.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "aerobull/controller/frames.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::scenarios::sitl {
using controller::kRadToDeg;

PlantStepper::PlantStepper(sim::Plant& plant, const PlantMotorPublisher& motors,
                           EmulatedServoShafts& shafts, ScenarioReference& reference,
                           const Scenario& scenario, const StepperParams& params,
                           std::function<void()> stop)
    : plant_(plant),
      motors_(motors),
      shafts_(shafts),
      reference_(reference),
      scenario_(scenario),
      params_(params),
      stop_(std::move(stop)),
      monitor_(params.failure),
      plate_target_m_(scenario.initial.plate_m) {}

void PlantStepper::fail(Failure failure, const std::string& detail) {
  if (monitor_.fail(failure, detail) && stop_) stop_();
}

void PlantStepper::stepOnce() {
  // the joints follow the shafts as they are now: the emulators move in wall-clock time
  applied_.tilt_rad = shafts_.tilt_rad();
  applied_.plate_position_m = shafts_.plate_m();
  plant_.step(applied_);
  ++steps_;
}

void PlantStepper::onCycle(const hw::CycleRecord& record,
                           const controller::Diagnostics& diagnostics) {
  if (monitor_.failure() != Failure::kNone) return;
  // catch up with the loop's clock: one step per cycle, more after skipped deadlines
  const double period_s = plant_.controlPeriod_s();
  const long behind = std::lround((record.time_s - plant_.time_s()) / period_s);
  const long steps = std::clamp(behind, 1L, static_cast<long>(params_.max_catch_up_steps));
  // the rotors as PX4 applies the ActuatorMotors the loop published (NaN: stopped)
  applied_.rotor_speed_rad_s = motors_.rotorSpeeds_rad_s();
  try {
    for (long n = 0; n < steps; ++n) {
      stepOnce();
      if (n > 0) ++catch_up_steps_;
    }
  } catch (const sim::SimulationError& error) {
    fail(Failure::kSimulatorWarning, error.what());
    return;
  } catch (const std::exception& error) {
    fail(Failure::kNanState, error.what());
    return;
  }
  measure(record, diagnostics, steps);
}

void PlantStepper::measure(const hw::CycleRecord& record,
                           const controller::Diagnostics& diagnostics, long steps) {
  const controller::State truth = plant_.trueState();
  // no contact-loss check: a wall-clock flight has no phase window to judge it in
  const double stepped_s = static_cast<double>(steps) * plant_.controlPeriod_s();
  if (monitor_.check(plant_, truth, record.time_s, stepped_s, false) != Failure::kNone) {
    if (stop_) stop_();
    return;
  }
  // the push setpoints hang on the first touch, as in the runner
  if (monitor_.touches(plant_.eeContact())) {
    reference_.onContact(plant_.state().p_WB_W);
    if (!first_contact_s_) first_contact_s_ = record.time_s;
  }
  if (record.controller_ran) {
    contact_force_.push_back(ContactForceSample{record.time_s, plant_.eeContact().normal_force_N});
  }

  // the flight: tracking in hover, or in waypoint phases once settled (a waypoint is a step,
  // its first seconds are the approach); attitude whenever the controller flew
  if (record.controller_ran) {
    const int k = reference_.phaseAt(record.time_s);
    const Phase& phase = scenario_.phases[static_cast<std::size_t>(k)];
    const bool settled = record.time_s >= reference_.phaseStart_s(k) + phase.settle_s;
    if (reference_.hover() || (!phase.isPush() && settled)) {
      max_position_error_m_ =
          std::max(max_position_error_m_, (truth.p_WB_W - record.reference.p_W).norm());
    }
    max_attitude_error_rad_ =
        std::max(max_attitude_error_rad_,
                 Eigen::AngleAxisd(diagnostics.R_WB_desired.transpose() * truth.R_WB).angle());
  }
  // the plate: arrival at the (limited) target the servo was sent
  const double target_m = record.command.plate_position_m;
  if (std::isfinite(target_m) && std::fabs(target_m - plate_target_m_) > 0.0) {
    plate_target_m_ = target_m;
    plate_arrival_s_.reset();
  }
  if (!plate_arrival_s_ &&
      std::fabs(truth.plate_position_m - plate_target_m_) < params_.plate_arrival_tolerance_m) {
    plate_arrival_s_ = record.time_s;
  }
}

void PlantStepper::report(SitlResult& result) const {
  result.failure = monitor_.failure();
  result.failure_detail = monitor_.detail();
  result.max_position_error_m = max_position_error_m_;
  result.max_attitude_error_deg = max_attitude_error_rad_ * kRadToDeg;
  result.plate_target_m = plate_target_m_;
  result.final_plate_m = plant_.trueState().plate_position_m;
  result.plate_arrival_s = plate_arrival_s_;
  result.first_contact_s = first_contact_s_;
  result.contact_force = contact_force_;
  result.plant_steps = steps_;
  result.catch_up_steps = catch_up_steps_;
  result.sim_time_s = plant_.time_s();
}

}  // namespace aerobull::scenarios::sitl
