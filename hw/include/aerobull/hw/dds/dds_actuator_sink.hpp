// The loop's motor commands over DDS, with PX4's offboard handshake: every write() publishes
// ActuatorMotors (rotor speeds mapped as Px4MotorSink does, px4_motor_map.hpp) on
// rt/fmu/in/actuator_motors, the OffboardControlMode heartbeat (direct_actuator) on
// rt/fmu/in/offboard_control_mode, and the handshake's VehicleCommands (mode switch, arm,
// disarm on loss; offboard_handshake.hpp) on rt/fmu/in/vehicle_command, reading
// rt/fmu/out/vehicle_status for the answers.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>

#include "aerobull/hw/dds/dds_participant.hpp"
#include "aerobull/hw/dds/offboard_handshake.hpp"
#include "aerobull/hw/latest_value.hpp"
#include "aerobull/hw/px4_motor_sink.hpp"
#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/OffboardControlModePubSubTypes.h"
#include "px4_msgs/msg/VehicleCommandPubSubTypes.h"
#include "px4_msgs/msg/VehicleStatusPubSubTypes.h"

namespace aerobull::hw::dds {

struct DdsActuatorSinkParams {
  Px4MotorMapParams motor_map;
  OffboardHandshakeParams handshake;
};

class DdsActuatorSink final : public ActuatorSink {
 public:
  /// Creates the writers and the VehicleStatus reader. Throws std::invalid_argument for invalid
  /// params, std::runtime_error from DDS.
  DdsActuatorSink(DdsParticipant& participant, const DdsActuatorSinkParams& params,
                  LinkClock clock = linkTime_us);

  /// Publishes this cycle's ActuatorMotors (NaN rotor speed -> NaN control: PX4 stops the
  /// motor), the heartbeat when due, and the handshake's command when one is due. Throws
  /// std::out_of_range (from the motor map) for a speed outside [0, Omega_max]; nothing is
  /// published for that cycle then.
  void write(const controller::ActuatorCommand& command) override;
  const char* name() const override { return "DDS actuator_motors"; }

  OffboardPhase phase() const { return handshake_.phase(); }
  /// Leaves the handshake's latched kDisarmed (call with ControlLoop::rearm()).
  void rearm() { handshake_.rearm(); }
  const Px4ActuatorMotors& lastMotors() const { return motors_.lastMessage(); }
  std::uint64_t sentMotors() const { return sent_motors_; }
  std::uint64_t sentHeartbeats() const { return sent_heartbeats_; }
  std::uint64_t sentCommands() const { return sent_commands_; }
  int matchedMotorReaders() const { return motor_writer_.matchedReaders(); }

 private:
  class MotorPublisher final : public Px4MotorPublisher {
   public:
    explicit MotorPublisher(DdsActuatorSink& sink) : sink_(sink) {}
    void publish(const Px4ActuatorMotors& message) override;

   private:
    DdsActuatorSink& sink_;
  };

  void publishCommand(const HandshakeCommand& command, std::uint64_t now_us);

  DdsActuatorSinkParams params_;
  LinkClock clock_;
  OffboardHandshake handshake_;
  MotorPublisher motor_publisher_;
  Px4MotorSink motors_;
  std::uint64_t now_us_ = 0;  // of the write() in progress
  bool heartbeat_sent_ = false;
  double last_heartbeat_s_ = 0.0;
  std::uint64_t sent_motors_ = 0;
  std::uint64_t sent_heartbeats_ = 0;
  std::uint64_t sent_commands_ = 0;
  LatestValue<VehicleStatusView> status_in_;
  VehicleStatusView status_;
  DdsWriter<px4_msgs::msg::dds_::ActuatorMotors_PubSubType> motor_writer_;
  DdsWriter<px4_msgs::msg::dds_::OffboardControlMode_PubSubType> heartbeat_writer_;
  DdsWriter<px4_msgs::msg::dds_::VehicleCommand_PubSubType> command_writer_;
  // last: it starts delivering as soon as it exists
  DdsReader<px4_msgs::msg::dds_::VehicleStatus_PubSubType> status_reader_;
};

}  // namespace aerobull::hw::dds
