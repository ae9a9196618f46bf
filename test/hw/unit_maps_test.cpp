// Unit maps: tilt <-> AX-12A ticks, plate <-> XL430 ticks, rotor speed <-> PX4 ActuatorMotors.
// Round trips within one tick, limits enforced with clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/hw/plate_servo_map.hpp"
#include "aerobull/hw/px4_motor_map.hpp"
#include "aerobull/hw/tilt_servo_map.hpp"

namespace aerobull::hw {
namespace {

using controller::kPi;
constexpr double kDeg = controller::kDegToRad;

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

PlateServoMapParams plateMap() {
  PlateServoMapParams p;
  p.plate_max_m = 0.18;  // the paper's l_max
  p.homing_offset_ticks = -12345;
  return p;
}

TEST(TiltServoMap, KnownPoints) {
  const TiltServoMapParams p;
  validate(p);
  EXPECT_EQ(tiltToAx12aGoal_ticks(0.0, p), 512);
  // 1023 ticks over 300 deg: 90 deg is 306.9 ticks
  EXPECT_EQ(tiltToAx12aGoal_ticks(90 * kDeg, p), 512 + 307);
  EXPECT_EQ(tiltToAx12aGoal_ticks(-90 * kDeg, p), 512 - 307);
  EXPECT_NEAR(ax12aPositionToTilt_rad(512, p), 0.0, test::kUnitMapTol);
  EXPECT_NEAR(tiltPerTick_rad(p), 300.0 / 1023.0 * kDeg, test::kUnitMapTol);
}

TEST(TiltServoMap, GearRatioAndDirection) {
  TiltServoMapParams p;
  p.gear_ratio = 1.5;
  p.direction = -1;
  validate(p);
  // 30 deg of tilt is 45 deg of servo, the other way round
  EXPECT_EQ(tiltToAx12aGoal_ticks(30 * kDeg, p),
            512 - static_cast<int>(std::lround(45 * 1023 / 300.0)));
  EXPECT_NEAR(tiltPerTick_rad(p), 300.0 / 1023.0 * kDeg / 1.5, test::kUnitMapTol);
}

TEST(TiltServoMap, RoundTripWithinOneTick) {
  for (const double ratio : {1.0, 0.5, 1.6}) {
    TiltServoMapParams p;
    p.gear_ratio = ratio;
    validate(p);
    for (double tilt = p.tilt_min_rad; tilt <= p.tilt_max_rad; tilt += 0.37 * kDeg) {
      const int ticks = tiltToAx12aGoal_ticks(tilt, p);
      // rounding to the nearest tick loses at most half a tick
      EXPECT_LE(std::fabs(ax12aPositionToTilt_rad(ticks, p) - tilt),
                0.5 * tiltPerTick_rad(p) + test::kTiltRoundTripSlack_rad);
    }
    for (int ticks = tiltToAx12aGoal_ticks(p.tilt_min_rad, p);
         ticks <= tiltToAx12aGoal_ticks(p.tilt_max_rad, p); ++ticks) {
      const double tilt = ax12aPositionToTilt_rad(ticks, p);
      if (tilt < p.tilt_min_rad || tilt > p.tilt_max_rad) continue;
      EXPECT_EQ(tiltToAx12aGoal_ticks(tilt, p), ticks);
    }
  }
}

TEST(TiltServoMap, LimitsAreEnforcedWithClearErrors) {
  const TiltServoMapParams p;
  EXPECT_THROW(tiltToAx12aGoal_ticks(91 * kDeg, p), std::out_of_range);
  EXPECT_EQ(messageOf([&] { tiltToAx12aGoal_ticks(100 * kDeg, p); }),
            "tilt servo map: tilt 100.00 deg outside [-90.00, 90.00] deg");
  EXPECT_THROW(tiltToAx12aGoal_ticks(std::nan(""), p), std::invalid_argument);
  EXPECT_THROW(ax12aPositionToTilt_rad(1024, p), std::out_of_range);
  EXPECT_THROW(ax12aPositionToTilt_rad(-1, p), std::out_of_range);
  TiltServoMapParams too_geared;
  too_geared.gear_ratio = 2.0;  // +-180 deg of servo travel: more than 300 deg in all
  const std::string message = messageOf([&] { validate(too_geared); });
  EXPECT_NE(message.find("outside 0..1023"), std::string::npos) << message;
  TiltServoMapParams bad;
  bad.direction = 0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = TiltServoMapParams{};
  bad.gear_ratio = -1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(PlateServoMap, KnownPoints) {
  const PlateServoMapParams p = plateMap();
  validate(p);
  // 1 mm per turn, 4096 ticks per turn: 0.1 m is 100 turns
  EXPECT_EQ(plateToXl430Goal_ticks(0.0, p), -12345);
  EXPECT_EQ(plateToXl430Goal_ticks(0.1, p), -12345 + 409600);
  EXPECT_NEAR(xl430PositionToPlate_m(-12345 + 4096, p), 0.001, test::kUnitMapTol);
  EXPECT_NEAR(platePerTick_m(p), 0.001 / 4096, test::kPlatePerTickTol_m);
}

TEST(PlateServoMap, RoundTripWithinOneTick) {
  const PlateServoMapParams p = plateMap();
  for (double l = 0.0; l <= p.plate_max_m; l += 0.000731) {
    const std::int32_t ticks = plateToXl430Goal_ticks(l, p);
    EXPECT_LE(std::fabs(xl430PositionToPlate_m(ticks, p) - l),
              0.5 * platePerTick_m(p) + test::kUnitMapTol);
    EXPECT_EQ(plateToXl430Goal_ticks(xl430PositionToPlate_m(ticks, p), p), ticks);
  }
  PlateServoMapParams reversed = p;
  reversed.direction = -1;
  EXPECT_EQ(plateToXl430Goal_ticks(0.05, reversed), -12345 - 204800);
  EXPECT_NEAR(xl430PositionToPlate_m(-12345 - 204800, reversed), 0.05, test::kUnitMapTol);
}

TEST(PlateServoMap, LimitsAreEnforcedWithClearErrors) {
  const PlateServoMapParams p = plateMap();
  EXPECT_EQ(messageOf([&] { plateToXl430Goal_ticks(0.2, p); }),
            "plate servo map: plate position 200.000 mm outside [0.000, 180.000] mm");
  EXPECT_THROW(plateToXl430Goal_ticks(-0.001, p), std::out_of_range);
  EXPECT_THROW(plateToXl430Goal_ticks(std::nan(""), p), std::invalid_argument);
  EXPECT_THROW(xl430PositionToPlate_m(1048576, p), std::out_of_range);
  // a measurement just beyond the range is reported as it is
  EXPECT_LT(xl430PositionToPlate_m(-12345 - 10, p), 0.0);
  PlateServoMapParams unset;
  const std::string message = messageOf([&] { validate(unset); });
  EXPECT_NE(message.find("plate_limit_m"), std::string::npos) << message;
  PlateServoMapParams far = p;
  far.homing_offset_ticks = 400000;  // 0.18 m later is 1 137 280 ticks, beyond +-1 048 575
  EXPECT_NE(messageOf([&] { validate(far); }).find("extended-position"), std::string::npos);
}

TEST(Px4MotorMap, ThrustFractionOfRotorSpeed) {
  Px4MotorMapParams p;
  p.max_rotor_speed_rad_s = 1151.0;
  validate(p);
  EXPECT_DOUBLE_EQ(rotorSpeedToPx4MotorControl(0.0, p), 0.0);
  EXPECT_DOUBLE_EQ(rotorSpeedToPx4MotorControl(1151.0, p), 1.0);
  // hover at half speed needs a quarter of the maximum thrust
  EXPECT_NEAR(rotorSpeedToPx4MotorControl(575.5, p), 0.25, test::kArithmeticRelTol);
  EXPECT_TRUE(std::isnan(rotorSpeedToPx4MotorControl(std::nan(""), p)));
  EXPECT_TRUE(std::isnan(px4MotorControlToRotorSpeed_rad_s(std::nan(""), p)));
}

TEST(Px4MotorMap, RoundTripThroughFloat32) {
  Px4MotorMapParams p;
  p.max_rotor_speed_rad_s = 1151.0;
  for (double omega = 0.0; omega <= 1151.0; omega += 7.3) {
    const auto control = static_cast<float>(rotorSpeedToPx4MotorControl(omega, p));
    const double back = px4MotorControlToRotorSpeed_rad_s(control, p);
    EXPECT_NEAR(back, omega, p.max_rotor_speed_rad_s * test::kFloat32RelTol);
  }
}

TEST(Px4MotorMap, LimitsAreEnforcedWithClearErrors) {
  Px4MotorMapParams p;
  p.max_rotor_speed_rad_s = 1151.0;
  EXPECT_EQ(messageOf([&] { rotorSpeedToPx4MotorControl(1200.0, p); }),
            "PX4 motor map: rotor speed 1200 rad/s outside [0, 1151] rad/s");
  EXPECT_THROW(rotorSpeedToPx4MotorControl(-1.0, p), std::out_of_range);
  EXPECT_THROW(rotorSpeedToPx4MotorControl(INFINITY, p), std::invalid_argument);
  // sqrt of a bounded lambda may overshoot by an ulp: clamped, not rejected
  EXPECT_DOUBLE_EQ(rotorSpeedToPx4MotorControl(1151.0 * (1 + 1e-12), p), 1.0);
  EXPECT_THROW(px4MotorControlToRotorSpeed_rad_s(-0.1, p), std::out_of_range);
  EXPECT_THROW(px4MotorControlToRotorSpeed_rad_s(1.1, p), std::out_of_range);
  Px4MotorMapParams unset;
  EXPECT_NE(messageOf([&] { validate(unset); }).find("maxRotorSpeed_rad_s"), std::string::npos);
  Px4MotorMapParams twice = p;
  twice.motor_index_of_rotor[7] = 0;
  EXPECT_NE(messageOf([&] { validate(twice); }).find("used twice"), std::string::npos);
}

TEST(Px4MotorMap, ThrustModelFactorMatchesPx4) {
  // PX4 FunctionMotors: rel_thrust = f x^2 + (1 - f) x, inverted for the output signal
  for (const double f : {0.0, 0.3, 0.7, 1.0}) {
    for (double thrust = 0.0; thrust <= 1.0; thrust += 0.05) {
      const double signal = px4ThrustToSignal(thrust, f);
      EXPECT_GE(signal, 0.0);
      EXPECT_LE(signal, 1.0 + test::kThrustCurveTol);
      EXPECT_NEAR(px4SignalToThrust(std::min(signal, 1.0), f), thrust, test::kThrustCurveTol);
    }
  }
  // f = 1: thrust quadratic in the signal, so the signal is linear in rotor speed
  EXPECT_NEAR(px4ThrustToSignal(0.25, 1.0), 0.5, test::kThrustCurveTol);
  EXPECT_THROW(px4ThrustToSignal(0.5, 1.5), std::invalid_argument);
  EXPECT_THROW(px4SignalToThrust(1.5, 0.5), std::out_of_range);
}

}  // namespace
}  // namespace aerobull::hw
