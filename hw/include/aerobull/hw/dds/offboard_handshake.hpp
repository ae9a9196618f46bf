// PX4's offboard handshake for direct actuator control, as the companion computer runs it.
// Pure logic on times and VehicleStatus fields (no DDS), so it is tested on its own:
//
//   kStreaming          heartbeat and motor setpoints flowing; after stream_before_switch_s of
//                       armed-worthy (finite) commands: VEHICLE_CMD_DO_SET_MODE(custom, OFFBOARD)
//   kRequestingOffboard re-sent every retry_s until VehicleStatus.nav_state == OFFBOARD, then
//                       VEHICLE_CMD_COMPONENT_ARM_DISARM(1)
//   kRequestingArm      re-sent every retry_s until VehicleStatus.arming_state == ARMED
//   kEngaged            flying
//   kDisarming          the loop's guard disarmed (all rotors NaN) after the mode request:
//                       forced ARM_DISARM(0) every retry_s until VehicleStatus says disarmed
//   kDisarmed           latched, like the guard (command_guard.hpp), until rearm()
//
// PX4 itself requires the OffboardControlMode heartbeat above 2 Hz before and during offboard
// (COM_OF_LOSS_T); DdsActuatorSink sends it at heartbeat_period_s whatever the phase.
#pragma once

#include <cstdint>
#include <optional>

namespace aerobull::hw::dds {

enum class OffboardPhase : std::uint8_t {
  kStreaming,
  kRequestingOffboard,
  kRequestingArm,
  kEngaged,
  kDisarming,
  kDisarmed,
};

const char* toString(OffboardPhase phase);

struct OffboardHandshakeParams {
  /// Setpoints streamed before asking for offboard [s]: PX4 refuses the switch without a prior
  /// stream; 1 s is the px4_ros_com offboard example's 10 heartbeats at 10 Hz.
  double stream_before_switch_s = 1.0;
  /// Period of re-sending an unanswered command [s]. 0.2 s: VehicleStatus comes at >= 5 Hz.
  double retry_s = 0.2;
  /// Period of the OffboardControlMode heartbeat [s]: 0.02 s = 50 Hz, far above PX4's 2 Hz.
  double heartbeat_period_s = 0.02;
  /// VehicleCommand addressing (MAVLink ids of PX4 and of this node).
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;
  std::uint8_t source_system = 1;
  std::uint16_t source_component = 1;
};

/// What VehicleStatus says, as far as the handshake cares.
struct VehicleStatusView {
  bool received = false;  ///< a VehicleStatus arrived at least once
  std::uint8_t arming_state = 0;
  std::uint8_t nav_state = 0;
};

/// A VehicleCommand to send (the fields the handshake sets; the rest stay 0).
struct HandshakeCommand {
  std::uint32_t command = 0;
  float param1 = 0.0f;
  float param2 = 0.0f;
};

class OffboardHandshake {
 public:
  /// Throws std::invalid_argument for non-positive periods or a negative stream time.
  explicit OffboardHandshake(const OffboardHandshakeParams& params = {});

  /// Once per cycle at time now_s [s] (non-decreasing). motors_commanded: this cycle's motor
  /// setpoints are finite (the guard is active or holding); false while the guard waits or has
  /// disarmed. Returns the command to send this cycle, if any.
  std::optional<HandshakeCommand> update(double now_s, bool motors_commanded,
                                         const VehicleStatusView& status);
  /// Leaves kDisarmed for kStreaming.
  void rearm();

  OffboardPhase phase() const { return phase_; }
  const OffboardHandshakeParams& params() const { return params_; }

 private:
  std::optional<HandshakeCommand> sendEvery(double now_s, const HandshakeCommand& command);

  OffboardHandshakeParams params_;
  OffboardPhase phase_ = OffboardPhase::kStreaming;
  bool streaming_ = false;
  double stream_start_s_ = 0.0;
  bool sent_once_ = false;
  double last_sent_s_ = 0.0;
};

}  // namespace aerobull::hw::dds
