// The servo emulators over a pseudo-terminal, driven through the real codecs, buses and serial
// transport: ping / read / write / sync write answered from the control table, motion at the
// datasheet speed, and the injected faults visible on the wire.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../common/tolerances.hpp"
#include "aerobull/hw/ax12a_emulator.hpp"
#include "aerobull/hw/dynamixel_bus.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/serial_transport.hpp"
#include "aerobull/hw/xl430_emulator.hpp"

namespace aerobull::hw {
namespace {

namespace ax = ax12a::address;
namespace xl = xl430::address;

/// Generous reply timeout for the tests that expect answers: the emulator thread shares two
/// loaded cores with other jobs [s].
constexpr double kPatientTimeout_s = 0.1;
/// Short timeout for the tests that expect silence [s].
constexpr double kFaultTimeout_s = 0.02;

Ax12aEmulatorParams ax12aAt(int position_ticks) {
  Ax12aEmulatorParams params;
  params.initial_position_ticks = position_ticks;
  return params;
}

Xl430EmulatorParams xl430With(std::uint8_t id, std::int32_t position_ticks) {
  Xl430EmulatorParams params;
  params.id = id;
  params.initial_position_ticks = position_ticks;
  return params;
}

EmulatorFaults noAnswer() {
  EmulatorFaults faults;
  faults.no_answer = true;
  return faults;
}

EmulatorFaults corruptChecksum() {
  EmulatorFaults faults;
  faults.corrupt_checksum = true;
  return faults;
}

EmulatorFaults errorBits(std::uint8_t bits) {
  EmulatorFaults faults;
  faults.error_bits = bits;
  return faults;
}

SerialParams portOf(const ServoEmulator& emulator) {
  SerialParams params;
  params.device_path = emulator.devicePath();
  return params;
}

DynamixelBusParams busParams(double timeout_s) {
  DynamixelBusParams params;
  params.reply_timeout_s = timeout_s;
  return params;
}

std::uint32_t value(const protocol1::StatusPacket& s) {
  return loadLittleEndian(s.params.data(), s.params.size());
}
std::uint32_t value(const protocol2::StatusPacket& s) {
  return loadLittleEndian(s.params.data(), s.params.size());
}

template <class Bus>
void write16(Bus& bus, std::uint8_t id, typename Bus::Address address, std::uint32_t v,
             std::size_t size) {
  std::uint8_t data[4];
  storeLittleEndian(v, data, size);
  const auto status = bus.write(id, address, data, size, true, 0);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(status->error, 0) << "write at " << address;
}

// time from now until read(id, moving) reports 0, polling every 2 ms [s]
template <class Bus, class Address>
double secondsUntilStopped(Bus& bus, std::uint8_t id, Address moving_address, double limit_s) {
  const double start = monotonicNow_s();
  while (monotonicNow_s() - start < limit_s) {
    const auto status = bus.read(id, moving_address, 1, 2);
    if (status.params[0] == 0) return monotonicNow_s() - start;
    sleepFor(0.002);
  }
  return limit_s;
}

TEST(Ax12aEmulator, AnswersPingReadWrite) {
  Ax12aEmulator servo(ax12aAt(300));
  SerialTransport port(portOf(servo));
  Protocol1Bus bus(port, busParams(kPatientTimeout_s));
  EXPECT_EQ(bus.ping(1, 0).error, 0);
  EXPECT_EQ(value(bus.read(1, ax::kModelNumber, 2, 0)), ax12a::kModelNumber);
  EXPECT_EQ(value(bus.read(1, ax::kPresentPosition, 2, 0)), 300u);
  EXPECT_EQ(value(bus.read(1, ax::kCcwAngleLimit, 2, 0)), 1023u);
  write16(bus, 1, ax::kLed, 1, 1);
  EXPECT_EQ(value(bus.read(1, ax::kLed, 1, 0)), 1u);
  // another ID is silent
  EXPECT_THROW(bus.ping(2, 0), NoReplyError);
  EXPECT_GE(servo.packetsReceived(), 5u);
}

TEST(Ax12aEmulator, RefusesWhatTheServoRefuses) {
  Ax12aEmulator servo;
  SerialTransport port(portOf(servo));
  Protocol1Bus bus(port, busParams(kPatientTimeout_s));
  const std::uint8_t position[] = {0x00, 0x02};
  // present position is read-only
  EXPECT_EQ(bus.write(1, ax::kPresentPosition, position, 2, true, 0)->error,
            protocol1::error_bit::kRange);
  // a goal beyond the CCW angle limit sets the angle limit bit and is not taken
  write16(bus, 1, ax::kCcwAngleLimit, 600, 2);
  const std::uint8_t far[] = {0xBC, 0x02};  // 700
  EXPECT_EQ(bus.write(1, ax::kGoalPosition, far, 2, true, 0)->error,
            protocol1::error_bit::kAngleLimit);
  EXPECT_EQ(servo.goalPosition_ticks(), 512);
  const std::uint8_t beyond[] = {0x00, 0x04};  // 1024
  EXPECT_EQ(bus.write(1, ax::kGoalPosition, beyond, 2, true, 0)->error,
            protocol1::error_bit::kRange);
  EXPECT_EQ(bus.read(1, 49, 2, 0).error, protocol1::error_bit::kRange);  // past the table
  // an unknown instruction
  const auto reboot = protocol1::encodeInstruction(1, 0x08, nullptr, 0);
  port.write(reboot.data(), reboot.size());
  std::uint8_t reply[16];
  std::size_t n = 0;
  const double deadline = monotonicNow_s() + kPatientTimeout_s;
  while (n < 6 && monotonicNow_s() < deadline) n += port.read(reply + n, sizeof(reply) - n, 0.01);
  ASSERT_EQ(n, 6u);
  EXPECT_EQ(protocol1::decodeStatus(reply, n).error, protocol1::error_bit::kInstruction);
}

TEST(Ax12aEmulator, StatusReturnLevelAndBroadcast) {
  Ax12aEmulator servo;
  SerialTransport port(portOf(servo));
  Protocol1Bus bus(port, busParams(kFaultTimeout_s));
  const std::uint8_t read_only[] = {ax12a::status_return::kReadOnly};
  bus.write(1, ax::kStatusReturnLevel, read_only, 1, false, 0);
  sleepFor(0.02);
  // writes are no longer answered, reads and pings still are
  const std::uint8_t on[] = {1};
  EXPECT_THROW(bus.write(1, ax::kTorqueEnable, on, 1, true, 0), NoReplyError);
  EXPECT_TRUE(servo.torqueEnabled());
  EXPECT_EQ(bus.ping(1, 2).error, 0);
  EXPECT_EQ(value(bus.read(1, ax::kStatusReturnLevel, 1, 2)), 1u);
  // sync write reaches the listed ID without an answer
  const protocol1::SyncWriteItem items[] = {{1, 520}, {7, 100}};
  bus.syncWrite(ax::kGoalPosition, 2, items, 2);
  sleepFor(0.05);
  EXPECT_EQ(servo.goalPosition_ticks(), 520);
}

TEST(Ax12aEmulator, MovesAtDatasheetSpeed) {
  Ax12aEmulator servo(ax12aAt(100));
  // 59 rpm = 354 deg/s = 1207 ticks/s at 1023 ticks per 300 deg
  const double expected_ticks_s = 59.0 * 6.0 * 1023.0 / 300.0;
  EXPECT_NEAR(servo.speed_ticks_s(), expected_ticks_s, test::kDatasheetSpeedTol_ticks_s);
  SerialTransport port(portOf(servo));
  Protocol1Bus bus(port, busParams(kPatientTimeout_s));
  write16(bus, 1, ax::kTorqueEnable, 1, 1);
  write16(bus, 1, ax::kGoalPosition, 700, 2);
  const double travel_s = secondsUntilStopped(bus, 1, ax::kMoving, 3.0);
  EXPECT_NEAR(travel_s, 600.0 / expected_ticks_s, test::kSpeedRelTol * 600.0 / expected_ticks_s);
  EXPECT_EQ(value(bus.read(1, ax::kPresentPosition, 2, 0)), 700u);
  // Moving Speed 300 x 0.111 rpm = 33.3 rpm: slower
  write16(bus, 1, ax::kMovingSpeed, 300, 2);
  EXPECT_NEAR(servo.speed_ticks_s(), 300 * 0.111 * 6.0 * 1023.0 / 300.0,
              test::kDatasheetSpeedTol_ticks_s);
  write16(bus, 1, ax::kGoalPosition, 500, 2);
  const double slow_s = secondsUntilStopped(bus, 1, ax::kMoving, 3.0);
  EXPECT_NEAR(slow_s, 200.0 / servo.speed_ticks_s(),
              test::kSpeedRelTol * 200.0 / servo.speed_ticks_s());
}

TEST(Ax12aEmulator, InjectedFaultsShowOnTheWire) {
  Ax12aEmulator servo;
  SerialTransport port(portOf(servo));
  Protocol1Bus bus(port, busParams(kFaultTimeout_s));
  servo.setFaults(noAnswer());
  EXPECT_THROW(bus.ping(1, 1), NoReplyError);
  servo.setFaults(corruptChecksum());
  try {
    bus.read(1, ax::kPresentPosition, 2, 0);
    FAIL() << "corrupt checksum accepted";
  } catch (const PacketError& error) {
    EXPECT_EQ(error.fault(), PacketFault::kBadChecksum);
    EXPECT_NE(std::string(error.what()).find("checksum"), std::string::npos);
  }
  servo.setFaults(errorBits(protocol1::error_bit::kOverheating));
  const auto status = bus.read(1, ax::kPresentPosition, 2, 2);
  EXPECT_EQ(status.error, protocol1::error_bit::kOverheating);
  EXPECT_EQ(value(status), 512u);  // data still valid
  servo.setFaults({});
  EXPECT_EQ(bus.ping(1, 2).error, 0);
}

TEST(Xl430Emulator, AnswersPingReadWrite) {
  Xl430Emulator servo(xl430With(2, 1000));
  SerialTransport port(portOf(servo));
  Protocol2Bus bus(port, busParams(kPatientTimeout_s));
  const auto ping = bus.ping(2, 0);
  ASSERT_EQ(ping.params.size(), 3u);
  EXPECT_EQ(loadLittleEndian(ping.params.data(), 2), xl430::kModelNumber);
  EXPECT_EQ(value(bus.read(2, xl::kPresentPosition, 4, 0)), 1000u);
  EXPECT_EQ(value(bus.read(2, xl::kOperatingMode, 1, 0)), xl430::operating_mode::kPosition);
  write16(bus, 2, xl::kOperatingMode, xl430::operating_mode::kExtendedPosition, 1);
  EXPECT_EQ(servo.operatingMode(), xl430::operating_mode::kExtendedPosition);
  // homing offset shifts the reported position
  write16(bus, 2, xl::kHomingOffset, static_cast<std::uint32_t>(-500), 4);
  EXPECT_EQ(static_cast<std::int32_t>(value(bus.read(2, xl::kPresentPosition, 4, 0))), 500);
  // sync read answers for a listed ID
  const std::uint8_t ids[] = {2};
  const auto request = protocol2::encodeSyncRead(xl::kPresentPosition, 4, ids, 1);
  port.write(request.data(), request.size());
  std::uint8_t reply[32];
  std::size_t n = 0;
  const double deadline = monotonicNow_s() + kPatientTimeout_s;
  while (n < 15 && monotonicNow_s() < deadline) n += port.read(reply + n, sizeof(reply) - n, 0.01);
  ASSERT_EQ(n, 15u);
  EXPECT_EQ(static_cast<std::int32_t>(value(protocol2::decodeStatus(reply, n))), 500);
}

TEST(Xl430Emulator, RefusesWhatTheServoRefuses) {
  Xl430Emulator servo(xl430With(1, 0));
  SerialTransport port(portOf(servo));
  Protocol2Bus bus(port, busParams(kPatientTimeout_s));
  const std::uint8_t two[] = {0x02, 0x00};
  EXPECT_EQ(bus.write(1, xl::kPresentPosition, two, 2, true, 0)->error,
            protocol2::error_number::kAccess);
  EXPECT_EQ(bus.write(1, 14, two, 1, true, 0)->error,
            protocol2::error_number::kAccess);  // undefined
  EXPECT_EQ(bus.write(1, xl::kGoalPosition, two, 2, true, 0)->error,
            protocol2::error_number::kDataLength);  // half of a 4-byte item
  // in position mode the goal must lie within the position limits 0..4095
  const std::uint8_t far[] = {0x00, 0x20, 0x00, 0x00};  // 8192
  EXPECT_EQ(bus.write(1, xl::kGoalPosition, far, 4, true, 0)->error,
            protocol2::error_number::kDataLimit);
  // EEPROM is locked while torque is on
  write16(bus, 1, xl::kTorqueEnable, 1, 1);
  const std::uint8_t mode[] = {xl430::operating_mode::kExtendedPosition};
  EXPECT_EQ(bus.write(1, xl::kOperatingMode, mode, 1, true, 0)->error,
            protocol2::error_number::kAccess);
  EXPECT_EQ(bus.read(1, 146, 2, 0).error, protocol2::error_number::kAccess);  // past the table
}

TEST(Xl430Emulator, MovesAtDatasheetSpeedInExtendedMode) {
  Xl430Emulator servo(xl430With(1, 0));
  // the factory Velocity Limit caps the 61 rpm no-load speed: 265 x 0.229 = 60.685 rpm,
  // x 4096 ticks / 60 s = 4142.8 ticks/s (1.01 mm/s of plate on the M6 screw)
  const double expected_ticks_s = 265 * 0.229 * 4096.0 / 60.0;
  EXPECT_NEAR(servo.speed_ticks_s(), expected_ticks_s, test::kDatasheetSpeedTol_ticks_s);
  SerialTransport port(portOf(servo));
  Protocol2Bus bus(port, busParams(kPatientTimeout_s));
  write16(bus, 1, xl::kOperatingMode, xl430::operating_mode::kExtendedPosition, 1);
  write16(bus, 1, xl::kTorqueEnable, 1, 1);
  const std::int32_t goal = -2048;  // half a turn backwards: multi-turn mode allows negatives
  write16(bus, 1, xl::kGoalPosition, static_cast<std::uint32_t>(goal), 4);
  const double travel_s = secondsUntilStopped(bus, 1, xl::kMoving, 3.0);
  EXPECT_NEAR(travel_s, 2048.0 / expected_ticks_s, test::kSpeedRelTol * 2048.0 / expected_ticks_s);
  EXPECT_EQ(static_cast<std::int32_t>(value(bus.read(1, xl::kPresentPosition, 4, 0))), goal);
  // Profile Velocity 100 x 0.229 rpm bounds the speed
  write16(bus, 1, xl::kProfileVelocity, 100, 4);
  EXPECT_NEAR(servo.speed_ticks_s(), 100 * 0.229 * 4096.0 / 60.0, test::kDatasheetSpeedTol_ticks_s);
}

TEST(Xl430Emulator, InjectedFaultsShowOnTheWire) {
  Xl430Emulator servo(xl430With(1, 0));
  SerialTransport port(portOf(servo));
  Protocol2Bus bus(port, busParams(kFaultTimeout_s));
  servo.setFaults(noAnswer());
  EXPECT_THROW(bus.ping(1, 1), NoReplyError);
  servo.setFaults(corruptChecksum());
  try {
    bus.ping(1, 0);
    FAIL() << "corrupt CRC accepted";
  } catch (const PacketError& error) {
    EXPECT_EQ(error.fault(), PacketFault::kBadChecksum);
    EXPECT_NE(std::string(error.what()).find("CRC"), std::string::npos);
  }
  servo.setFaults({});
  servo.setHardwareError(xl430::hardware_error::kOverload);
  EXPECT_EQ(bus.read(1, xl::kPresentPosition, 4, 2).error, protocol2::kAlertBit);
  EXPECT_EQ(value(bus.read(1, xl::kHardwareErrorStatus, 1, 2)), xl430::hardware_error::kOverload);
  servo.setHardwareError(0);
  servo.setFaults(errorBits(protocol2::error_number::kResultFail));
  EXPECT_EQ(bus.ping(1, 2).error, protocol2::error_number::kResultFail);
}

TEST(Xl430Emulator, AnswersCorruptedRequestWithCrcError) {
  Xl430Emulator servo(xl430With(1, 0));
  SerialTransport port(portOf(servo));
  auto request = protocol2::encodePing(1);
  request[request.size() - 1] ^= 0x5A;
  port.write(request.data(), request.size());
  std::uint8_t reply[16];
  std::size_t n = 0;
  const double deadline = monotonicNow_s() + kPatientTimeout_s;
  while (n < 11 && monotonicNow_s() < deadline) n += port.read(reply + n, sizeof(reply) - n, 0.01);
  ASSERT_EQ(n, 11u);
  EXPECT_EQ(protocol2::decodeStatus(reply, n).error, protocol2::error_number::kCrc);
}

}  // namespace
}  // namespace aerobull::hw
