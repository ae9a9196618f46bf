// The offboard handshake's state machine on simulated time (no DDS): stream, switch, arm,
// engaged; re-sending; disarm on loss, latched until rearm.
#include "aerobull/hw/dds/offboard_handshake.hpp"

#include <gtest/gtest.h>

#include "aerobull/hw/dds/dds_topics.hpp"

namespace aerobull::hw::dds {
namespace {

constexpr double kCycle_s = 0.004;  // the loop's 250 Hz

VehicleStatusView status(std::uint8_t arming, std::uint8_t nav) {
  VehicleStatusView s;
  s.received = true;
  s.arming_state = arming;
  s.nav_state = nav;
  return s;
}

TEST(OffboardHandshake, StreamsThenSwitchesThenArms) {
  OffboardHandshake handshake;
  const auto standby = status(kArmingStateDisarmed, 2);
  double t = 0.0;
  // nothing before stream_before_switch_s of finite commands
  int commands = 0;
  for (; t < 0.99; t += kCycle_s) commands += handshake.update(t, true, standby) ? 1 : 0;
  EXPECT_EQ(commands, 0);
  EXPECT_EQ(handshake.phase(), OffboardPhase::kStreaming);
  // the switch request, then re-sent every retry_s while PX4 does not answer
  std::optional<HandshakeCommand> command;
  for (; !command; t += kCycle_s) command = handshake.update(t, true, standby);
  EXPECT_EQ(command->command, kVehicleCmdDoSetMode);
  EXPECT_FLOAT_EQ(command->param1, kSetModeCustom);
  EXPECT_FLOAT_EQ(command->param2, kPx4MainModeOffboard);
  EXPECT_EQ(handshake.phase(), OffboardPhase::kRequestingOffboard);
  const double first_s = t - kCycle_s;
  command.reset();
  for (; !command; t += kCycle_s) command = handshake.update(t, true, standby);
  EXPECT_NEAR(t - kCycle_s - first_s, handshake.params().retry_s, kCycle_s);
  // PX4 in offboard: the arm command
  command = handshake.update(t, true, status(kArmingStateDisarmed, kNavigationStateOffboard));
  ASSERT_TRUE(command);
  EXPECT_EQ(command->command, kVehicleCmdComponentArmDisarm);
  EXPECT_FLOAT_EQ(command->param1, kArm);
  t += kCycle_s;
  // armed: engaged, silent
  EXPECT_FALSE(handshake.update(t, true, status(kArmingStateArmed, kNavigationStateOffboard)));
  EXPECT_EQ(handshake.phase(), OffboardPhase::kEngaged);
}

TEST(OffboardHandshake, NaNCommandsRestartTheStream) {
  OffboardHandshake handshake;
  const auto standby = status(kArmingStateDisarmed, 2);
  double t = 0.0;
  for (; t < 0.9; t += kCycle_s) handshake.update(t, true, standby);
  handshake.update(t, false, standby);  // the guard waits (no state): stream broken
  t += kCycle_s;
  int commands = 0;
  const double restart_s = t;
  for (; t < restart_s + 0.9; t += kCycle_s) commands += handshake.update(t, true, standby) ? 1 : 0;
  EXPECT_EQ(commands, 0);
  EXPECT_EQ(handshake.phase(), OffboardPhase::kStreaming);
}

TEST(OffboardHandshake, LossDisarmsForcedAndLatches) {
  OffboardHandshake handshake;
  double t = 0.0;
  const auto flying = status(kArmingStateArmed, kNavigationStateOffboard);
  for (; handshake.phase() != OffboardPhase::kEngaged && t < 5.0; t += kCycle_s) {
    handshake.update(t, true,
                     handshake.phase() == OffboardPhase::kRequestingOffboard
                         ? status(kArmingStateDisarmed, kNavigationStateOffboard)
                         : flying);
  }
  ASSERT_EQ(handshake.phase(), OffboardPhase::kEngaged);
  // the guard disarmed: forced disarm at once
  auto command = handshake.update(t, false, flying);
  ASSERT_TRUE(command);
  EXPECT_EQ(command->command, kVehicleCmdComponentArmDisarm);
  EXPECT_FLOAT_EQ(command->param1, kDisarm);
  EXPECT_FLOAT_EQ(command->param2, kForceDisarm);
  EXPECT_EQ(handshake.phase(), OffboardPhase::kDisarming);
  // PX4 disarmed: latched, finite commands do not restart anything
  t += kCycle_s;
  handshake.update(t, false, status(kArmingStateDisarmed, kNavigationStateOffboard));
  EXPECT_EQ(handshake.phase(), OffboardPhase::kDisarmed);
  int commands = 0;
  for (int i = 0; i < 500; ++i, t += kCycle_s) {
    commands += handshake.update(t, true, status(kArmingStateDisarmed, 2)) ? 1 : 0;
  }
  EXPECT_EQ(commands, 0);
  handshake.rearm();
  EXPECT_EQ(handshake.phase(), OffboardPhase::kStreaming);
}

TEST(OffboardHandshake, RejectsBadParams) {
  OffboardHandshakeParams params;
  params.retry_s = 0.0;
  EXPECT_THROW(OffboardHandshake{params}, std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::hw::dds
