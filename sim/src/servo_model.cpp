#include "aerobull/sim/servo_model.hpp"
#include "aerobull/controller/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerobull::sim {
namespace {

using controller::kPi;
constexpr double kRadPerRev = 2.0 * kPi;
constexpr double kSecondsPerMinute = 60.0;

// ROBOTIS e-manual, AX-12A: no-load speed 59 rev/min at 12 V.
constexpr double kAx12aNoLoadSpeed_rev_min = 59.0;
// Tilt gear pair, servo revolutions per tilt revolution: assumed 1 (see tiltServoDefaults()).
constexpr double kTiltGearRatio = 1.0;
// ROBOTIS e-manual, XL430-W250: no-load speed 61 rev/min at 12 V, capped by the factory
// Velocity Limit 265 x 0.229 rev/min = 60.685 rev/min (hw::xl430::kTopSpeed_rpm; the SITL
// tests check the two agree).
constexpr double kXl430TopSpeed_rev_min = 265 * 0.229;
// M6 coarse thread: 1 mm lead per turn (paper: "M6 lead screw").
constexpr double kLeadScrewLead_m = 0.001;

}  // namespace

ServoParams tiltServoDefaults() {
  ServoParams p;
  p.max_rate = kAx12aNoLoadSpeed_rev_min * kRadPerRev / kSecondsPerMinute / kTiltGearRatio;
  return p;
}

ServoParams plateServoDefaults() {
  ServoParams p;
  p.max_rate = kXl430TopSpeed_rev_min / kSecondsPerMinute * kLeadScrewLead_m;
  return p;
}

void RateLimitedServo::configure(const ServoParams& params, double min_position,
                                 double max_position) {
  if (!(params.max_rate > 0.0) || !(min_position <= max_position)) {
    throw std::invalid_argument("RateLimitedServo: need max_rate > 0 and min <= max");
  }
  params_ = params;
  min_position_ = min_position;
  max_position_ = max_position;
}

void RateLimitedServo::reset(double position) {
  goal_ = std::clamp(position, min_position_, max_position_);
  goal_rate_ = 0.0;
}

void RateLimitedServo::step(double command, double dt_s) {
  const double target = std::clamp(command, min_position_, max_position_);
  double next = target;
  if (params_.rate_limit_enabled) {
    const double max_move = params_.max_rate * dt_s;
    next = goal_ + std::clamp(target - goal_, -max_move, max_move);
  }
  goal_rate_ = dt_s > 0.0 ? (next - goal_) / dt_s : 0.0;
  goal_ = next;
}

}  // namespace aerobull::sim
