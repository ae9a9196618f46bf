#include "aerobull/hw/dds/offboard_handshake.hpp"

#include <stdexcept>

#include "aerobull/hw/dds/dds_topics.hpp"

namespace aerobull::hw::dds {

const char* toString(OffboardPhase phase) {
  switch (phase) {
    case OffboardPhase::kStreaming:
      return "streaming";
    case OffboardPhase::kRequestingOffboard:
      return "requesting offboard";
    case OffboardPhase::kRequestingArm:
      return "requesting arm";
    case OffboardPhase::kEngaged:
      return "engaged";
    case OffboardPhase::kDisarming:
      return "disarming";
    case OffboardPhase::kDisarmed:
      return "disarmed";
  }
  return "?";
}

OffboardHandshake::OffboardHandshake(const OffboardHandshakeParams& params) : params_(params) {
  if (!(params.retry_s > 0.0) || !(params.heartbeat_period_s > 0.0) ||
      !(params.stream_before_switch_s >= 0.0)) {
    throw std::invalid_argument(
        "OffboardHandshakeParams: retry_s and heartbeat_period_s must be > 0, "
        "stream_before_switch_s >= 0");
  }
}

std::optional<HandshakeCommand> OffboardHandshake::sendEvery(double now_s,
                                                             const HandshakeCommand& command) {
  if (sent_once_ && now_s - last_sent_s_ < params_.retry_s) return std::nullopt;
  sent_once_ = true;
  last_sent_s_ = now_s;
  return command;
}

std::optional<HandshakeCommand> OffboardHandshake::update(double now_s, bool motors_commanded,
                                                          const VehicleStatusView& status) {
  const HandshakeCommand set_offboard{kVehicleCmdDoSetMode, kSetModeCustom, kPx4MainModeOffboard};
  const HandshakeCommand arm{kVehicleCmdComponentArmDisarm, kArm, 0.0f};
  const HandshakeCommand disarm{kVehicleCmdComponentArmDisarm, kDisarm, kForceDisarm};
  const bool armed = status.received && status.arming_state == kArmingStateArmed;

  // loss: the guard stopped commanding after the handshake began -> disarm, latched
  const bool past_streaming =
      phase_ != OffboardPhase::kStreaming && phase_ != OffboardPhase::kDisarmed;
  if (!motors_commanded && past_streaming && phase_ != OffboardPhase::kDisarming) {
    phase_ = OffboardPhase::kDisarming;
    sent_once_ = false;
  }

  switch (phase_) {
    case OffboardPhase::kStreaming:
      if (!motors_commanded) {
        streaming_ = false;
        return std::nullopt;
      }
      if (!streaming_) {
        streaming_ = true;
        stream_start_s_ = now_s;
      }
      if (now_s - stream_start_s_ < params_.stream_before_switch_s) return std::nullopt;
      phase_ = OffboardPhase::kRequestingOffboard;
      sent_once_ = false;
      return sendEvery(now_s, set_offboard);
    case OffboardPhase::kRequestingOffboard:
      if (status.received && status.nav_state == kNavigationStateOffboard) {
        phase_ = OffboardPhase::kRequestingArm;
        sent_once_ = false;
        return sendEvery(now_s, arm);
      }
      return sendEvery(now_s, set_offboard);
    case OffboardPhase::kRequestingArm:
      if (armed) {
        phase_ = OffboardPhase::kEngaged;
        return std::nullopt;
      }
      return sendEvery(now_s, arm);
    case OffboardPhase::kEngaged:
      return std::nullopt;
    case OffboardPhase::kDisarming:
      if (status.received && status.arming_state == kArmingStateDisarmed) {
        phase_ = OffboardPhase::kDisarmed;
        return std::nullopt;
      }
      return sendEvery(now_s, disarm);
    case OffboardPhase::kDisarmed:
      return std::nullopt;
  }
  return std::nullopt;
}

void OffboardHandshake::rearm() {
  phase_ = OffboardPhase::kStreaming;
  streaming_ = false;
  sent_once_ = false;
}

}  // namespace aerobull::hw::dds
