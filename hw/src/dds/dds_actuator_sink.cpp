#include "aerobull/hw/dds/dds_actuator_sink.hpp"

#include <cmath>

#include "aerobull/hw/dds/px4_dds_convert.hpp"

namespace aerobull::hw::dds {

namespace msg = px4_msgs::msg::dds_;

DdsActuatorSink::DdsActuatorSink(DdsParticipant& participant, const DdsActuatorSinkParams& params,
                                 LinkClock clock)
    : params_(params),
      clock_(std::move(clock)),
      handshake_(params.handshake),
      motor_publisher_(*this),
      motors_(motor_publisher_, params.motor_map),
      motor_writer_(participant, kActuatorMotors, kCompanionQos),
      heartbeat_writer_(participant, kOffboardControlMode, kCompanionQos),
      command_writer_(participant, kVehicleCommand, kCompanionQos),
      status_reader_(participant, kVehicleStatus, kCompanionQos,
                     [this](const msg::VehicleStatus_& m) {
                       VehicleStatusView view;
                       view.received = true;
                       view.arming_state = m.arming_state();
                       view.nav_state = m.nav_state();
                       status_in_.write(view);
                     }) {}

void DdsActuatorSink::MotorPublisher::publish(const Px4ActuatorMotors& message) {
  Px4ActuatorMotors stamped = message;
  stamped.timestamp = sink_.now_us_;
  stamped.timestamp_sample = sink_.now_us_;
  msg::ActuatorMotors_ wire = toDds(stamped);
  if (sink_.motor_writer_.write(wire)) ++sink_.sent_motors_;
}

void DdsActuatorSink::publishCommand(const HandshakeCommand& command, std::uint64_t now_us) {
  msg::VehicleCommand_ wire;
  wire.timestamp(now_us);
  wire.command(command.command);
  wire.param1(command.param1);
  wire.param2(command.param2);
  wire.target_system(params_.handshake.target_system);
  wire.target_component(params_.handshake.target_component);
  wire.source_system(params_.handshake.source_system);
  wire.source_component(params_.handshake.source_component);
  wire.from_external(true);
  if (command_writer_.write(wire)) ++sent_commands_;
}

void DdsActuatorSink::write(const controller::ActuatorCommand& command) {
  now_us_ = clock_();
  const double now_s = 1e-6 * static_cast<double>(now_us_);
  // motors first: PX4 takes the setpoint of the cycle the heartbeat announces
  motors_.write(command);

  if (!heartbeat_sent_ || now_s - last_heartbeat_s_ >= params_.handshake.heartbeat_period_s) {
    msg::OffboardControlMode_ heartbeat;
    heartbeat.timestamp(now_us_);
    heartbeat.direct_actuator(true);
    if (heartbeat_writer_.write(heartbeat)) ++sent_heartbeats_;
    heartbeat_sent_ = true;
    last_heartbeat_s_ = now_s;
  }

  bool all_finite = true;
  for (const double speed : command.rotor_speed_rad_s)
    all_finite = all_finite && std::isfinite(speed);
  status_in_.read(status_);
  if (const auto due = handshake_.update(now_s, all_finite, status_)) publishCommand(*due, now_us_);
}

}  // namespace aerobull::hw::dds
