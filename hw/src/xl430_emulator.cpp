#include "aerobull/hw/xl430_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aerobull/hw/dynamixel_packet_stream.hpp"
#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw {
namespace {

namespace addr = xl430::address;
namespace err = protocol2::error_number;

/// One control-table item (e-manual control table): where, how wide, who may write.
struct Item {
  std::uint16_t address;
  std::uint8_t size;
  bool writable;
};

constexpr Item kItems[] = {
    {addr::kModelNumber, 2, false},
    {addr::kModelInformation, 4, false},
    {addr::kFirmwareVersion, 1, false},
    {addr::kId, 1, true},
    {addr::kBaudRate, 1, true},
    {addr::kReturnDelayTime, 1, true},
    {addr::kDriveMode, 1, true},
    {addr::kOperatingMode, 1, true},
    {addr::kSecondaryId, 1, true},
    {addr::kProtocolType, 1, true},
    {addr::kHomingOffset, 4, true},
    {addr::kMovingThreshold, 4, true},
    {addr::kTemperatureLimit, 1, true},
    {addr::kMaxVoltageLimit, 2, true},
    {addr::kMinVoltageLimit, 2, true},
    {addr::kPwmLimit, 2, true},
    {addr::kVelocityLimit, 4, true},
    {addr::kMaxPositionLimit, 4, true},
    {addr::kMinPositionLimit, 4, true},
    {addr::kShutdown, 1, true},
    {addr::kTorqueEnable, 1, true},
    {addr::kLed, 1, true},
    {addr::kStatusReturnLevel, 1, true},
    {addr::kRegisteredInstruction, 1, false},
    {addr::kHardwareErrorStatus, 1, false},
    {addr::kVelocityIGain, 2, true},
    {addr::kVelocityPGain, 2, true},
    {addr::kPositionDGain, 2, true},
    {addr::kPositionIGain, 2, true},
    {addr::kPositionPGain, 2, true},
    {addr::kFeedforward2ndGain, 2, true},
    {addr::kFeedforward1stGain, 2, true},
    {addr::kBusWatchdog, 1, true},
    {addr::kGoalPwm, 2, true},
    {addr::kGoalVelocity, 4, true},
    {addr::kProfileAcceleration, 4, true},
    {addr::kProfileVelocity, 4, true},
    {addr::kGoalPosition, 4, true},
    {addr::kRealtimeTick, 2, false},
    {addr::kMoving, 1, false},
    {addr::kMovingStatus, 1, false},
    {addr::kPresentPwm, 2, false},
    {addr::kPresentLoad, 2, false},
    {addr::kPresentVelocity, 4, false},
    {addr::kPresentPosition, 4, false},
    {addr::kVelocityTrajectory, 4, false},
    {addr::kPositionTrajectory, 4, false},
    {addr::kPresentInputVoltage, 2, false},
    {addr::kPresentTemperature, 1, false},
};

const Item* itemAt(std::uint16_t address) {
  for (const auto& entry : kItems) {
    if (entry.address == address) return &entry;
  }
  return nullptr;
}

// factory defaults the emulator reports (e-manual control table)
constexpr std::uint8_t kFirmwareVersion = 46;  // assumed, any recent firmware
constexpr std::uint8_t kDefaultBaud = 1;       // 57 600 bps
constexpr std::uint8_t kDefaultReturnDelay = 250;
constexpr std::uint8_t kDefaultSecondaryId = 255;
constexpr std::uint8_t kDefaultProtocol = 2;
constexpr std::uint32_t kDefaultMovingThreshold = 10;
constexpr std::uint8_t kDefaultTemperatureLimit_C = 72;
constexpr std::uint16_t kDefaultMaxVoltage_dV = 140;
constexpr std::uint16_t kDefaultMinVoltage_dV = 60;
constexpr std::uint16_t kDefaultPwmLimit = 885;
constexpr std::uint32_t kDefaultMaxPositionLimit = 4095;
constexpr std::uint8_t kDefaultShutdown = 52;
constexpr std::uint16_t kDefaultVelocityIGain = 1000;
constexpr std::uint16_t kDefaultVelocityPGain = 100;
constexpr std::uint16_t kDefaultPositionDGain = 4000;
constexpr std::uint16_t kDefaultPositionPGain = 640;
constexpr std::uint16_t kPresentInputVoltage_dV = 111;  // an 11.1 V supply
constexpr std::uint8_t kPresentTemperature_C = 32;
constexpr std::uint32_t kProfileVelocityMax = 32767;

double ticksPerSecond(double rpm) { return rpm / 60.0 * xl430::kTicksPerTurn; }

}  // namespace

Xl430Emulator::Xl430Emulator(const Xl430EmulatorParams& params) : params_(params) {
  if (params.id > protocol2::kMaxId) {
    throw std::invalid_argument("XL430 emulator: ID " + std::to_string(params.id) +
                                " outside 0..252");
  }
  if (std::abs(params.initial_position_ticks) > xl430::kExtendedPositionLimit_ticks) {
    throw std::invalid_argument("XL430 emulator: initial position " +
                                std::to_string(params.initial_position_ticks) +
                                " outside +-1048575");
  }
  setItem(addr::kModelNumber, 2, xl430::kModelNumber);
  table_[addr::kFirmwareVersion] = kFirmwareVersion;
  table_[addr::kId] = params.id;
  table_[addr::kBaudRate] = kDefaultBaud;
  table_[addr::kReturnDelayTime] = kDefaultReturnDelay;
  table_[addr::kOperatingMode] = xl430::operating_mode::kPosition;
  table_[addr::kSecondaryId] = kDefaultSecondaryId;
  table_[addr::kProtocolType] = kDefaultProtocol;
  setItem(addr::kMovingThreshold, 4, kDefaultMovingThreshold);
  table_[addr::kTemperatureLimit] = kDefaultTemperatureLimit_C;
  setItem(addr::kMaxVoltageLimit, 2, kDefaultMaxVoltage_dV);
  setItem(addr::kMinVoltageLimit, 2, kDefaultMinVoltage_dV);
  setItem(addr::kPwmLimit, 2, kDefaultPwmLimit);
  setItem(addr::kVelocityLimit, 4, xl430::kFactoryVelocityLimit);
  setItem(addr::kMaxPositionLimit, 4, kDefaultMaxPositionLimit);
  table_[addr::kShutdown] = kDefaultShutdown;
  table_[addr::kStatusReturnLevel] = xl430::status_return::kAll;
  setItem(addr::kVelocityIGain, 2, kDefaultVelocityIGain);
  setItem(addr::kVelocityPGain, 2, kDefaultVelocityPGain);
  setItem(addr::kPositionDGain, 2, kDefaultPositionDGain);
  setItem(addr::kPositionPGain, 2, kDefaultPositionPGain);
  setItem(addr::kPresentInputVoltage, 2, kPresentInputVoltage_dV);
  table_[addr::kPresentTemperature] = kPresentTemperature_C;
  setItem(addr::kGoalPosition, 4, static_cast<std::uint32_t>(params.initial_position_ticks));
  motion_.position_ticks = params.initial_position_ticks;
  motion_.goal_ticks = params.initial_position_ticks;
  last_advance_s_ = monotonicNow_s();
  refreshPresent();
  start();
}

Xl430Emulator::~Xl430Emulator() { stop(); }

std::int32_t Xl430Emulator::presentPosition_ticks() {
  std::lock_guard<std::mutex> lock(mutex_);
  advance(monotonicNow_s());
  return signedItem(addr::kPresentPosition);
}

std::int32_t Xl430Emulator::goalPosition_ticks() {
  std::lock_guard<std::mutex> lock(mutex_);
  return signedItem(addr::kGoalPosition);
}

bool Xl430Emulator::torqueEnabled() {
  std::lock_guard<std::mutex> lock(mutex_);
  return table_[addr::kTorqueEnable] != 0;
}

std::uint8_t Xl430Emulator::operatingMode() {
  std::lock_guard<std::mutex> lock(mutex_);
  return table_[addr::kOperatingMode];
}

void Xl430Emulator::setHardwareError(std::uint8_t bits) {
  std::lock_guard<std::mutex> lock(mutex_);
  table_[addr::kHardwareErrorStatus] = bits;
}

double Xl430Emulator::speed_ticks_s() {
  std::lock_guard<std::mutex> lock(mutex_);
  return speedLocked();
}

double Xl430Emulator::speedLocked() const {
  // Profile Velocity 0 means unlimited: the motor's own top speed, below the Velocity Limit
  double rpm =
      std::min(params_.max_speed_rpm, item(addr::kVelocityLimit, 4) * xl430::kVelocityUnit_rpm);
  const std::uint32_t profile = item(addr::kProfileVelocity, 4);
  if (profile != 0) rpm = std::min(rpm, profile * xl430::kVelocityUnit_rpm);
  return ticksPerSecond(rpm);
}

std::int32_t Xl430Emulator::signedItem(std::uint16_t address) const {
  return static_cast<std::int32_t>(item(address, 4));
}

std::uint32_t Xl430Emulator::item(std::uint16_t address, std::size_t size) const {
  return loadLittleEndian(table_.data() + address, size);
}

void Xl430Emulator::setItem(std::uint16_t address, std::size_t size, std::uint32_t value) {
  storeLittleEndian(value, table_.data() + address, size);
}

void Xl430Emulator::advance(double now_s) {
  const double dt_s = now_s - last_advance_s_;
  last_advance_s_ = now_s;
  const double before = motion_.position_ticks;
  const std::uint8_t mode = table_[addr::kOperatingMode];
  const bool position_control =
      mode == xl430::operating_mode::kPosition || mode == xl430::operating_mode::kExtendedPosition;
  if (table_[addr::kTorqueEnable] != 0 && position_control) motion_.advance(dt_s, speedLocked());
  velocity_ticks_s_ = dt_s > 0.0 ? (motion_.position_ticks - before) / dt_s : 0.0;
  refreshPresent();
}

void Xl430Emulator::refreshPresent() {
  const std::int32_t offset = signedItem(addr::kHomingOffset);
  const auto present = static_cast<std::int32_t>(std::lround(motion_.position_ticks)) + offset;
  setItem(addr::kPresentPosition, 4, static_cast<std::uint32_t>(present));
  const auto velocity = static_cast<std::int32_t>(
      std::lround(velocity_ticks_s_ / ticksPerSecond(1.0) / xl430::kVelocityUnit_rpm));
  setItem(addr::kPresentVelocity, 4, static_cast<std::uint32_t>(velocity));
  table_[addr::kMoving] = motion_.atGoal() ? 0 : 1;
}

std::uint8_t Xl430Emulator::statusError(std::uint8_t error) const {
  std::uint8_t value = static_cast<std::uint8_t>(error | faults_.error_bits);
  if (table_[addr::kHardwareErrorStatus] != 0) value |= protocol2::kAlertBit;
  return value;
}

void Xl430Emulator::serve(ByteBuffer<2048>& rx) {
  takePackets<Protocol2>(rx, [this](const std::uint8_t* data, std::size_t size) {
    try {
      const auto packet = protocol2::decodeInstruction(data, size);
      countPacket();
      handle(packet);
    } catch (const PacketError& error) {
      // a device answers a corrupted packet addressed to it with "CRC error"
      constexpr std::size_t kIdIndex = 4;
      if (error.fault() == PacketFault::kBadChecksum && data[kIdIndex] == table_[addr::kId]) {
        const auto status =
            protocol2::encodeStatus(data[kIdIndex], statusError(err::kCrc), nullptr, 0);
        reply(status.data(), status.size());
      }
    }
  });
}

std::uint8_t Xl430Emulator::applyWrite(std::uint16_t address, const std::uint8_t* data,
                                       std::size_t size) {
  // the write must cover whole, writable items
  std::size_t offset = 0;
  while (offset < size) {
    const Item* entry = itemAt(static_cast<std::uint16_t>(address + offset));
    if (entry == nullptr || !entry->writable) return err::kAccess;
    if (offset + entry->size > size) return err::kDataLength;
    if (entry->address < addr::kFirstRamAddress && table_[addr::kTorqueEnable] != 0) {
      return err::kAccess;  // EEPROM is locked while torque is on
    }
    offset += entry->size;
  }
  // check values on a copy, then commit: a rejected write changes nothing
  auto next = table_;
  for (std::size_t i = 0; i < size; ++i) next[address + i] = data[i];
  const auto value = [&](std::uint16_t a, std::size_t n) {
    return loadLittleEndian(next.data() + a, n);
  };
  const std::uint8_t mode = next[addr::kOperatingMode];
  if (mode != xl430::operating_mode::kVelocity && mode != xl430::operating_mode::kPosition &&
      mode != xl430::operating_mode::kExtendedPosition && mode != xl430::operating_mode::kPwm) {
    return err::kDataRange;
  }
  if (next[addr::kTorqueEnable] > 1 || next[addr::kStatusReturnLevel] > 2) return err::kDataRange;
  const auto homing = static_cast<std::int32_t>(value(addr::kHomingOffset, 4));
  if (std::abs(homing) > xl430::kHomingOffsetLimit_ticks) return err::kDataRange;
  if (value(addr::kProfileVelocity, 4) > kProfileVelocityMax) return err::kDataRange;
  const bool writes_goal = address <= addr::kGoalPosition && address + size > addr::kGoalPosition;
  if (writes_goal) {
    const auto goal = static_cast<std::int32_t>(value(addr::kGoalPosition, 4));
    if (mode == xl430::operating_mode::kExtendedPosition) {
      if (std::abs(goal) > xl430::kExtendedPositionLimit_ticks) return err::kDataLimit;
    } else {
      const auto lo = static_cast<std::int32_t>(value(addr::kMinPositionLimit, 4));
      const auto hi = static_cast<std::int32_t>(value(addr::kMaxPositionLimit, 4));
      if (goal < lo || goal > hi) return err::kDataLimit;
    }
  }
  table_ = next;
  if (writes_goal) {
    motion_.goal_ticks = signedItem(addr::kGoalPosition) - signedItem(addr::kHomingOffset);
  }
  refreshPresent();
  return 0;
}

void Xl430Emulator::handle(const protocol2::InstructionPacket& packet) {
  const std::uint8_t my_id = table_[addr::kId];
  const bool broadcast = packet.id == protocol2::kBroadcastId;
  if (packet.id != my_id && !broadcast) return;
  const std::uint8_t level = table_[addr::kStatusReturnLevel];
  std::uint8_t error = 0;
  protocol2::Params data;
  bool answers = false;
  const auto u16 = [&](std::size_t i) {
    return static_cast<std::uint16_t>(packet.params[i] | (packet.params[i + 1] << 8));
  };
  switch (packet.instruction) {
    case protocol2::instruction::kPing: {
      // ping always answers, broadcast included (e-manual)
      answers = true;
      const std::uint8_t info[] = {table_[addr::kModelNumber], table_[addr::kModelNumber + 1],
                                   table_[addr::kFirmwareVersion]};
      data.append(info, sizeof(info));
      break;
    }
    case protocol2::instruction::kRead: {
      answers = !broadcast && level >= xl430::status_return::kReadOnly;
      if (packet.params.size() != 4) {
        error = err::kDataLength;
        break;
      }
      const std::uint16_t address = u16(0), length = u16(2);
      if (length == 0 || address + length > table_.size()) {
        error = err::kAccess;
        break;
      }
      data.append(table_.data() + address, length);
      break;
    }
    case protocol2::instruction::kWrite:
      answers = !broadcast && level >= xl430::status_return::kAll;
      error = packet.params.size() < 3
                  ? err::kDataLength
                  : applyWrite(u16(0), packet.params.data() + 2, packet.params.size() - 2);
      break;
    case protocol2::instruction::kSyncWrite: {
      if (!broadcast || packet.params.size() < 4) return;
      const std::uint16_t address = u16(0), length = u16(2);
      for (std::size_t i = 4; i + 1 + length <= packet.params.size(); i += 1u + length) {
        if (packet.params[i] == my_id) applyWrite(address, packet.params.data() + i + 1, length);
      }
      return;  // never answered
    }
    case protocol2::instruction::kSyncRead: {
      if (!broadcast || packet.params.size() < 5) return;
      const std::uint16_t address = u16(0), length = u16(2);
      const bool listed =
          std::find(packet.params.begin() + 4, packet.params.end(), my_id) != packet.params.end();
      if (!listed) return;
      answers = true;
      if (length == 0 || address + length > table_.size()) {
        error = err::kAccess;
      } else {
        data.append(table_.data() + address, length);
      }
      break;
    }
    default:
      answers = !broadcast;
      error = err::kInstruction;
      break;
  }
  if (!answers) return;
  const auto status = protocol2::encodeStatus(my_id, statusError(error), data.data(), data.size());
  reply(status.data(), status.size());
}

}  // namespace aerobull::hw
