#include "aerobull/hw/tilt_servo_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "aerobull/hw/ax12a.hpp"

namespace aerobull::hw {
namespace {

using controller::kRadToDeg;

double servoRadPerTick() {
  return ax12a::kPositionRange_deg / kRadToDeg /
         (ax12a::kPositionMax_ticks - ax12a::kPositionMin_ticks);
}

double ticksOf(double tilt_rad, const TiltServoMapParams& p) {
  return p.zero_tilt_ticks + p.direction * p.gear_ratio * tilt_rad / servoRadPerTick();
}

std::string degrees(double rad) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", rad * kRadToDeg);
  return text;
}

}  // namespace

void validate(const TiltServoMapParams& p) {
  if (!(p.gear_ratio > 0.0) || !std::isfinite(p.gear_ratio)) {
    throw std::invalid_argument("tilt servo map: gear_ratio " + std::to_string(p.gear_ratio) +
                                " must be finite and > 0");
  }
  if (p.direction != 1 && p.direction != -1) {
    throw std::invalid_argument("tilt servo map: direction " + std::to_string(p.direction) +
                                " must be +1 or -1");
  }
  if (!(p.tilt_min_rad < p.tilt_max_rad)) {
    throw std::invalid_argument("tilt servo map: tilt_min_rad must be below tilt_max_rad");
  }
  const double a = ticksOf(p.tilt_min_rad, p);
  const double b = ticksOf(p.tilt_max_rad, p);
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (std::lround(lo) < ax12a::kPositionMin_ticks || std::lround(hi) > ax12a::kPositionMax_ticks) {
    throw std::invalid_argument("tilt servo map: tilt range [" + degrees(p.tilt_min_rad) + ", " +
                                degrees(p.tilt_max_rad) + "] deg through gear ratio " +
                                std::to_string(p.gear_ratio) + " from zero at " +
                                std::to_string(p.zero_tilt_ticks) + " needs AX-12A ticks [" +
                                std::to_string(std::lround(lo)) + ", " +
                                std::to_string(std::lround(hi)) + "], outside 0..1023");
  }
}

int tiltToAx12aGoal_ticks(double tilt_rad, const TiltServoMapParams& p) {
  if (!std::isfinite(tilt_rad)) {
    throw std::invalid_argument("tilt servo map: tilt command is not finite");
  }
  if (tilt_rad < p.tilt_min_rad || tilt_rad > p.tilt_max_rad) {
    throw std::out_of_range("tilt servo map: tilt " + degrees(tilt_rad) + " deg outside [" +
                            degrees(p.tilt_min_rad) + ", " + degrees(p.tilt_max_rad) + "] deg");
  }
  return static_cast<int>(std::lround(ticksOf(tilt_rad, p)));
}

double ax12aPositionToTilt_rad(int position_ticks, const TiltServoMapParams& p) {
  if (position_ticks < ax12a::kPositionMin_ticks || position_ticks > ax12a::kPositionMax_ticks) {
    throw std::out_of_range("tilt servo map: AX-12A position " + std::to_string(position_ticks) +
                            " outside 0..1023");
  }
  return (position_ticks - p.zero_tilt_ticks) * servoRadPerTick() / (p.direction * p.gear_ratio);
}

double tiltPerTick_rad(const TiltServoMapParams& p) { return servoRadPerTick() / p.gear_ratio; }

}  // namespace aerobull::hw
