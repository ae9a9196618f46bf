// The servo channels through the real drivers, codecs and serial transport to the emulators:
// configure, command in SI units, read back, and NaN as "no new goal" (the servo holds).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../common/tolerances.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/hw/ax12a_emulator.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/serial_transport.hpp"
#include "aerobull/hw/servo_channels.hpp"
#include "aerobull/hw/xl430_emulator.hpp"

namespace aerobull::hw {
namespace {

/// Reply timeout for these tests: the emulator thread shares two loaded cores [s] (the
/// vehicle's 2 ms is for a real servo).
constexpr double kPatientTimeout_s = 0.1;
/// A tilt step small enough to finish quickly at the AX-12A's 354 deg/s [rad].
constexpr double kTiltStep_rad = 0.2;
/// A plate step of a few turns [m].
constexpr double kPlateStep_m = 0.002;
/// Homing offset of the plate test [ticks]: any value, to show the map applies it.
constexpr std::int32_t kHomingOffset_ticks = 10000;
using test::kArrivalSlack_s;

SerialParams portOf(const ServoEmulator& emulator) {
  SerialParams params;
  params.device_path = emulator.devicePath();
  return params;
}

/// Polls until done() or timeout_s [s]; true when done. The goal writes get no reply (Status
/// Return Level 1), so a test waits for the emulator to have taken them.
bool waitFor(const std::function<bool()>& done, double timeout_s) {
  constexpr double kPoll_s = 0.005;
  const double end_s = monotonicNow_s() + timeout_s;
  while (monotonicNow_s() < end_s) {
    if (done()) return true;
    sleepFor(kPoll_s);
  }
  return done();
}

TEST(TiltServoChannel, CommandsReadsBackAndHoldsOnNan) {
  const HardwareParams hardware = hardwareParamsFor(controller::VehicleParams{});
  Ax12aEmulator emulator;
  SerialTransport port(portOf(emulator));
  Ax12aDriverParams driver_params = hardware.tilt_servo;
  driver_params.bus.reply_timeout_s = kPatientTimeout_s;
  Ax12aDriver driver(port, driver_params);
  driver.configure();
  EXPECT_TRUE(emulator.torqueEnabled());
  TiltServoChannel channel(driver, hardware.tilt_map);

  controller::ActuatorCommand command;
  command.tilt_rad = kTiltStep_rad;
  channel.write(command);
  const int goal_ticks = tiltToAx12aGoal_ticks(kTiltStep_rad, hardware.tilt_map);
  EXPECT_TRUE(
      waitFor([&] { return emulator.goalPosition_ticks() == goal_ticks; }, kPatientTimeout_s));
  controller::State state;
  const double tick_rad = tiltPerTick_rad(hardware.tilt_map);
  const double travel_s = kTiltStep_rad / tick_rad / emulator.speed_ticks_s();
  EXPECT_TRUE(waitFor(
      [&] { return channel.read(state) && std::fabs(state.tilt_rad - kTiltStep_rad) < tick_rad; },
      travel_s + kArrivalSlack_s))
      << "tilt read back " << state.tilt_rad << " rad";

  // NaN: nothing is sent, the goal stays
  const int goal = emulator.goalPosition_ticks();
  const std::uint64_t received = emulator.packetsReceived();
  channel.write(controller::ActuatorCommand{});
  EXPECT_EQ(emulator.goalPosition_ticks(), goal);
  EXPECT_EQ(emulator.packetsReceived(), received);
  // beyond the map's limits: limited and counted
  command.tilt_rad = 2.0 * hardware.tilt_map.tilt_max_rad;
  channel.write(command);
  EXPECT_EQ(channel.limitedCommands(), 1u);
  const int limit_ticks = tiltToAx12aGoal_ticks(hardware.tilt_map.tilt_max_rad, hardware.tilt_map);
  EXPECT_TRUE(
      waitFor([&] { return emulator.goalPosition_ticks() == limit_ticks; }, kPatientTimeout_s));
  EXPECT_EQ(driver.health().level, HealthLevel::kOk);
}

TEST(PlateServoChannel, CommandsThroughTheHomingOffsetAndReadsBack) {
  const controller::VehicleParams vehicle;
  HardwareParams hardware = hardwareParamsFor(vehicle);
  hardware.plate_map = plateServoMapFor(vehicle, kHomingOffset_ticks);
  Xl430EmulatorParams emulator_params;
  emulator_params.id = hardware.plate_servo.id;
  emulator_params.initial_position_ticks = kHomingOffset_ticks;  // the plate at l = 0
  Xl430Emulator emulator(emulator_params);
  SerialTransport port(portOf(emulator));
  Xl430DriverParams driver_params = hardware.plate_servo;
  driver_params.bus.reply_timeout_s = kPatientTimeout_s;
  Xl430Driver driver(port, driver_params);
  driver.configure();
  EXPECT_EQ(emulator.operatingMode(), xl430::operating_mode::kExtendedPosition);
  PlateServoChannel channel(driver, hardware.plate_map);

  controller::State state;
  ASSERT_TRUE(channel.read(state));
  EXPECT_NEAR(state.plate_position_m, 0.0, platePerTick_m(hardware.plate_map));

  controller::ActuatorCommand command;
  command.plate_position_m = kPlateStep_m;
  channel.write(command);
  // 2 turns of 4096 ticks past the homing offset
  const std::int32_t goal_ticks =
      kHomingOffset_ticks +
      static_cast<std::int32_t>(std::lround(kPlateStep_m / hardware.plate_map.lead_m_per_turn *
                                            hardware.plate_map.ticks_per_turn));
  EXPECT_TRUE(
      waitFor([&] { return emulator.goalPosition_ticks() == goal_ticks; }, kPatientTimeout_s));
  const double tick_m = platePerTick_m(hardware.plate_map);
  const double travel_s = kPlateStep_m / tick_m / emulator.speed_ticks_s();
  EXPECT_TRUE(waitFor(
      [&] {
        return channel.read(state) && std::fabs(state.plate_position_m - kPlateStep_m) < tick_m;
      },
      travel_s + kArrivalSlack_s))
      << "plate read back " << state.plate_position_m << " m";

  // NaN: nothing is sent
  const std::uint64_t received = emulator.packetsReceived();
  channel.write(controller::ActuatorCommand{});
  EXPECT_EQ(emulator.packetsReceived(), received);
  EXPECT_EQ(driver.health().level, HealthLevel::kOk);
}

}  // namespace
}  // namespace aerobull::hw
