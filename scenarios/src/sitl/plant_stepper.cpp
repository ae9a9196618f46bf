#include "aerobull/scenarios/sitl/plant_stepper.hpp"
#include "aerobull/controller/angles.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "aerobull/controller/frames.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::scenarios::sitl {
namespace {

using controller::kRadToDeg;

bool finite(const controller::State& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.R_WB.allFinite() && s.w_B.allFinite() &&
         std::isfinite(s.plate_position_m) && std::isfinite(s.tilt_rad);
}

}  // namespace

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
      plate_target_m_(scenario.initial.plate_m) {}

void PlantStepper::fail(Failure failure, const std::string& detail) {
  if (failure_ != Failure::kNone) return;
  failure_ = failure;
  failure_detail_ = detail;
  if (stop_) stop_();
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
  if (failure_ != Failure::kNone) return;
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
  measure(record, diagnostics);
}

void PlantStepper::measure(const hw::CycleRecord& record,
                           const controller::Diagnostics& diagnostics) {
  const controller::State truth = plant_.trueState();
  if (!finite(truth)) {
    fail(Failure::kNanState, "non-finite state at t = " + std::to_string(record.time_s) + " s");
    return;
  }
  const Eigen::Vector3d rpy = controller::rollPitchYawFromRotation(truth.R_WB);
  if (std::max(std::abs(rpy.x()), std::abs(rpy.y())) * kRadToDeg > params_.failure.flip_deg) {
    fail(Failure::kFlip, "roll " + std::to_string(rpy.x() * kRadToDeg) + " deg, pitch " +
                             std::to_string(rpy.y() * kRadToDeg) +
                             " deg at t = " + std::to_string(record.time_s) + " s");
    return;
  }
  if (plant_.crashed()) {
    fail(Failure::kCrash, "a vehicle part other than the EE touched the wall at t = " +
                              std::to_string(record.time_s) + " s");
    return;
  }
  // the push setpoints hang on the first touch, as in the runner
  if (plant_.eeContact().normal_force_N > params_.failure.contact_latch_N) {
    reference_.onContact(plant_.state().p_WB_W);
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
  result.failure = failure_;
  result.failure_detail = failure_detail_;
  result.max_position_error_m = max_position_error_m_;
  result.max_attitude_error_deg = max_attitude_error_rad_ * kRadToDeg;
  result.plate_target_m = plate_target_m_;
  result.final_plate_m = plant_.trueState().plate_position_m;
  result.plate_arrival_s = plate_arrival_s_;
  result.plant_steps = steps_;
  result.catch_up_steps = catch_up_steps_;
  result.sim_time_s = plant_.time_s();
}

}  // namespace aerobull::scenarios::sitl
