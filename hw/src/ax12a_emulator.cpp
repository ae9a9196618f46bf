#include "aerobull/hw/ax12a_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aerobull/hw/dynamixel_packet_stream.hpp"
#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw {
namespace {

namespace addr = ax12a::address;
using protocol1::error_bit::kAngleLimit;
using protocol1::error_bit::kChecksum;
using protocol1::error_bit::kInstruction;
using protocol1::error_bit::kRange;

// factory defaults the emulator reports (e-manual control table)
constexpr std::uint8_t kFirmwareVersion = 24;      // assumed, any recent firmware
constexpr std::uint8_t kDefaultReturnDelay = 250;  // 500 us
constexpr std::uint8_t kDefaultTemperatureLimit_C = 70;
constexpr std::uint8_t kDefaultMinVoltage_dV = 60;
constexpr std::uint8_t kDefaultMaxVoltage_dV = 140;
constexpr std::uint16_t kDefaultMaxTorque = 0x3FF;
constexpr std::uint8_t kDefaultAlarm = 0x24;  // overheating | overload
constexpr std::uint8_t kDefaultComplianceMargin = 1;
constexpr std::uint8_t kDefaultComplianceSlope = 32;
constexpr std::uint16_t kDefaultPunch = 32;
constexpr std::uint8_t kPresentVoltage_dV = 120;  // a 12 V supply
constexpr std::uint8_t kPresentTemperature_C = 32;

double ticksPerSecond(double rpm) {
  const double deg_per_s = rpm * 360.0 / 60.0;
  return deg_per_s * ax12a::kPositionMax_ticks / ax12a::kPositionRange_deg;
}

bool readOnly(std::uint8_t address) {
  return address <= addr::kFirmwareVersion ||
         (address >= addr::kPresentPosition && address <= addr::kMoving);
}

}  // namespace

Ax12aEmulator::Ax12aEmulator(const Ax12aEmulatorParams& params) : params_(params) {
  if (params.initial_position_ticks < ax12a::kPositionMin_ticks ||
      params.initial_position_ticks > ax12a::kPositionMax_ticks) {
    throw std::invalid_argument("AX-12A emulator: initial position " +
                                std::to_string(params.initial_position_ticks) + " outside 0..1023");
  }
  if (params.id > protocol1::kMaxId) {
    throw std::invalid_argument("AX-12A emulator: ID " + std::to_string(params.id) +
                                " outside 0..253");
  }
  setWord(addr::kModelNumber, ax12a::kModelNumber);
  table_[addr::kFirmwareVersion] = kFirmwareVersion;
  table_[addr::kId] = params.id;
  table_[addr::kBaudRate] = 1;  // 1 Mbps
  table_[addr::kReturnDelayTime] = kDefaultReturnDelay;
  setWord(addr::kCwAngleLimit, ax12a::kPositionMin_ticks);
  setWord(addr::kCcwAngleLimit, ax12a::kPositionMax_ticks);
  table_[addr::kTemperatureLimit] = kDefaultTemperatureLimit_C;
  table_[addr::kMinVoltageLimit] = kDefaultMinVoltage_dV;
  table_[addr::kMaxVoltageLimit] = kDefaultMaxVoltage_dV;
  setWord(addr::kMaxTorque, kDefaultMaxTorque);
  table_[addr::kStatusReturnLevel] = ax12a::status_return::kAll;
  table_[addr::kAlarmLed] = kDefaultAlarm;
  table_[addr::kShutdown] = kDefaultAlarm;
  table_[addr::kCwComplianceMargin] = kDefaultComplianceMargin;
  table_[addr::kCcwComplianceMargin] = kDefaultComplianceMargin;
  table_[addr::kCwComplianceSlope] = kDefaultComplianceSlope;
  table_[addr::kCcwComplianceSlope] = kDefaultComplianceSlope;
  setWord(addr::kGoalPosition, static_cast<std::uint16_t>(params.initial_position_ticks));
  setWord(addr::kTorqueLimit, kDefaultMaxTorque);
  setWord(addr::kPunch, kDefaultPunch);
  table_[addr::kPresentVoltage] = kPresentVoltage_dV;
  table_[addr::kPresentTemperature] = kPresentTemperature_C;
  motion_.position_ticks = params.initial_position_ticks;
  motion_.goal_ticks = params.initial_position_ticks;
  last_advance_s_ = monotonicNow_s();
  refreshPresent();
  start();
}

Ax12aEmulator::~Ax12aEmulator() { stop(); }

int Ax12aEmulator::presentPosition_ticks() {
  std::lock_guard<std::mutex> lock(mutex_);
  advance(monotonicNow_s());
  return word(addr::kPresentPosition);
}

int Ax12aEmulator::goalPosition_ticks() {
  std::lock_guard<std::mutex> lock(mutex_);
  return word(addr::kGoalPosition);
}

bool Ax12aEmulator::torqueEnabled() {
  std::lock_guard<std::mutex> lock(mutex_);
  return table_[addr::kTorqueEnable] != 0;
}

std::uint8_t Ax12aEmulator::registerByte(std::uint8_t address) {
  std::lock_guard<std::mutex> lock(mutex_);
  advance(monotonicNow_s());
  return address < table_.size() ? table_[address] : 0;
}

double Ax12aEmulator::speed_ticks_s() {
  std::lock_guard<std::mutex> lock(mutex_);
  return speedLocked();
}

double Ax12aEmulator::speedLocked() const {
  // Moving Speed 0 means "maximum, no speed control" (e-manual)
  const std::uint16_t moving_speed = word(addr::kMovingSpeed);
  double rpm = params_.max_speed_rpm;
  if (moving_speed != 0) rpm = std::min(rpm, moving_speed * ax12a::kSpeedUnit_rpm);
  return ticksPerSecond(rpm);
}

void Ax12aEmulator::advance(double now_s) {
  const double dt_s = now_s - last_advance_s_;
  last_advance_s_ = now_s;
  const double before = motion_.position_ticks;
  if (table_[addr::kTorqueEnable] != 0) motion_.advance(dt_s, speedLocked());
  velocity_ticks_s_ = dt_s > 0.0 ? (motion_.position_ticks - before) / dt_s : 0.0;
  refreshPresent();
}

void Ax12aEmulator::refreshPresent() {
  setWord(addr::kPresentPosition, static_cast<std::uint16_t>(std::lround(motion_.position_ticks)));
  // present speed: magnitude in 0.111 rpm units, bit 10 set for clockwise (decreasing ticks)
  const double rpm = std::fabs(velocity_ticks_s_) / ticksPerSecond(1.0);
  auto magnitude = static_cast<std::uint16_t>(std::lround(rpm / ax12a::kSpeedUnit_rpm));
  if (magnitude > ax12a::kSpeedMax) magnitude = ax12a::kSpeedMax;
  setWord(
      addr::kPresentSpeed,
      static_cast<std::uint16_t>(magnitude | (velocity_ticks_s_ < 0.0 ? ax12a::kDirectionBit : 0)));
  table_[addr::kMoving] = motion_.atGoal() ? 0 : 1;
}

std::uint16_t Ax12aEmulator::word(std::uint8_t address) const {
  return static_cast<std::uint16_t>(table_[address] | (table_[address + 1] << 8));
}

void Ax12aEmulator::setWord(std::uint8_t address, std::uint16_t value) {
  table_[address] = static_cast<std::uint8_t>(value & 0xFFu);
  table_[address + 1] = static_cast<std::uint8_t>(value >> 8);
}

void Ax12aEmulator::serve(ByteBuffer<2048>& rx) {
  takePackets<Protocol1>(rx, [this](const std::uint8_t* data, std::size_t size) {
    try {
      const auto packet = protocol1::decodeInstruction(data, size);
      countPacket();
      handle(packet);
    } catch (const PacketError& error) {
      // a device answers a corrupted packet addressed to it with the checksum bit
      constexpr std::size_t kIdIndex = 2;
      if (error.fault() == PacketFault::kBadChecksum && data[kIdIndex] == table_[addr::kId]) {
        const auto status =
            protocol1::encodeStatus(data[kIdIndex], kChecksum | faults_.error_bits, nullptr, 0);
        reply(status.data(), status.size());
      }
    }
  });
}

std::uint8_t Ax12aEmulator::applyWrite(std::uint8_t address, const std::uint8_t* data,
                                       std::size_t size) {
  if (size == 0 || address + size > table_.size()) return kRange;
  for (std::size_t i = 0; i < size; ++i) {
    if (readOnly(static_cast<std::uint8_t>(address + i))) return kRange;
  }
  // goal position is checked against the range and the angle limits before it is applied
  const bool writes_goal =
      address <= addr::kGoalPosition + 1 && address + size > addr::kGoalPosition;
  if (writes_goal) {
    std::array<std::uint8_t, ax12a::address::kTableSize> next = table_;
    for (std::size_t i = 0; i < size; ++i) next[address + i] = data[i];
    const int goal = next[addr::kGoalPosition] | (next[addr::kGoalPosition + 1] << 8);
    if (goal > ax12a::kPositionMax_ticks) return kRange;
    const int cw = word(addr::kCwAngleLimit), ccw = word(addr::kCcwAngleLimit);
    if (goal < cw || goal > ccw) return kAngleLimit;
  }
  for (std::size_t i = 0; i < size; ++i) table_[address + i] = data[i];
  if (writes_goal) motion_.goal_ticks = word(addr::kGoalPosition);
  return 0;
}

void Ax12aEmulator::handle(const protocol1::InstructionPacket& packet) {
  const std::uint8_t my_id = table_[addr::kId];
  const bool broadcast = packet.id == protocol1::kBroadcastId;
  if (packet.id != my_id && !broadcast &&
      packet.instruction != protocol1::instruction::kSyncWrite) {
    return;
  }
  const std::uint8_t level = table_[addr::kStatusReturnLevel];
  std::uint8_t error = 0;
  protocol1::Params data;
  bool answers = false;
  switch (packet.instruction) {
    case protocol1::instruction::kPing:
      answers = true;
      break;
    case protocol1::instruction::kRead: {
      answers = level >= ax12a::status_return::kReadOnly;
      if (packet.params.size() != 2) {
        error = kInstruction;
        break;
      }
      const std::uint8_t address = packet.params[0], length = packet.params[1];
      if (length == 0 || address + length > table_.size()) {
        error = kRange;
        break;
      }
      data.append(table_.data() + address, length);
      break;
    }
    case protocol1::instruction::kWrite:
      answers = level >= ax12a::status_return::kAll;
      error = packet.params.size() < 2 ? kInstruction
                                       : applyWrite(packet.params[0], packet.params.data() + 1,
                                                    packet.params.size() - 1);
      break;
    case protocol1::instruction::kSyncWrite: {
      if (!broadcast || packet.params.size() < 2) return;
      const std::uint8_t address = packet.params[0], length = packet.params[1];
      for (std::size_t i = 2; i + 1 + length <= packet.params.size(); i += 1u + length) {
        if (packet.params[i] == my_id) applyWrite(address, packet.params.data() + i + 1, length);
      }
      return;  // never answered
    }
    default:
      answers = true;
      error = kInstruction;
      break;
  }
  if (!answers || broadcast) return;
  const auto status = protocol1::encodeStatus(
      my_id, static_cast<std::uint8_t>(error | faults_.error_bits), data.data(), data.size());
  reply(status.data(), status.size());
}

}  // namespace aerobull::hw
