#include "aerobull/scenarios/failure_monitor.hpp"

#include <cmath>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/finite.hpp"
#include "aerobull/controller/frames.hpp"

namespace aerobull::scenarios {

using controller::kRadToDeg;

Failure FailureMonitor::check(const sim::Plant& plant, const controller::State& truth,
                              double time_s, double dt_s, bool contact_loss_applies) {
  off_wall_s_ = plant.eeContact().in_contact ? 0.0 : off_wall_s_ + dt_s;
  const std::string at = " at t = " + std::to_string(time_s) + " s";
  if (!controller::isFinite(truth)) {
    fail(Failure::kNanState, "non-finite state" + at);
    return Failure::kNanState;
  }
  const Eigen::Vector3d rpy_deg = controller::rollPitchYawFromRotation(truth.R_WB) * kRadToDeg;
  if (std::abs(rpy_deg.x()) > rule_.flip_deg || std::abs(rpy_deg.y()) > rule_.flip_deg) {
    fail(Failure::kFlip, "roll " + std::to_string(rpy_deg.x()) + " deg, pitch " +
                             std::to_string(rpy_deg.y()) + " deg" + at);
    return Failure::kFlip;
  }
  if (plant.crashed()) {
    fail(Failure::kCrash, "a vehicle part other than the EE touched the wall" + at);
    return Failure::kCrash;
  }
  if (contact_loss_applies && off_wall_s_ > rule_.contact_lost_after_s) {
    fail(Failure::kContactLost,
         "EE off the wall for " + std::to_string(rule_.contact_lost_after_s) + " s" + at);
    return Failure::kContactLost;
  }
  return Failure::kNone;
}

bool FailureMonitor::fail(Failure failure, const std::string& detail) {
  if (failure_ != Failure::kNone) return false;
  failure_ = failure;
  detail_ = detail;
  return true;
}

}  // namespace aerobull::scenarios
