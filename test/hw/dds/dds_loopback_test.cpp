// The DDS link in one process over UDP loopback (intra-process delivery off), on a test-private
// domain: the test plays PX4 with its own participant; DdsStateSource and DdsActuatorSink are
// the companion side.
#include <gtest/gtest.h>

#include <algorithm>

#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include "aerobull/hw/dds/dds_actuator_sink.hpp"
#include "aerobull/hw/dds/dds_state_source.hpp"
#include "aerobull/hw/dds/px4_dds_convert.hpp"
#include "dds_test_support.hpp"

namespace aerobull::hw::dds {
namespace {

namespace msg = px4_msgs::msg::dds_;
using test::kDeliveryTimeout_s;
using test::kDiscoveryTimeout_s;
using test::waitFor;

class DdsLoopback : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { disableIntraprocessDelivery(); }

  DdsParticipant px4_{test::privateDomainId(), "test px4"};
  DdsParticipant companion_{test::privateDomainId(), "test companion"};
};

Px4VehicleOdometry hoverOdometry(std::uint64_t sample_us) {
  Px4VehicleOdometry m;
  m.timestamp = sample_us;
  m.timestamp_sample = sample_us;
  m.pose_frame = Px4VehicleOdometry::kPoseFrameNed;
  m.position = {1.0f, 2.0f, -3.0f};
  m.q = {0.9238795f, 0.0f, 0.0f, 0.3826834f};  // 45 deg yaw about NED down
  m.velocity_frame = Px4VehicleOdometry::kVelocityFrameNed;
  m.velocity = {0.5f, -0.25f, 0.125f};
  m.angular_velocity = {0.1f, 0.2f, 0.3f};
  return m;
}

TEST(PrivateDomainId, TwoReservationsFromTheSameStartGetTwoIds) {
  // what two test processes whose PIDs map to the same id get (flock is per open file)
  const int first = ::aerobull::test::reserveDomainId(4242);
  const int second = ::aerobull::test::reserveDomainId(4242);
  EXPECT_NE(first, second);
  EXPECT_GE(std::min(first, second), 1);
  EXPECT_LE(std::max(first, second), kMaxDomainId);
  EXPECT_EQ(test::privateDomainId(), test::privateDomainId()) << "one id per process";
}

TEST(DdsDiscovery, EveryPairOfParticipantsOneProcessMakesFindsEachOther) {
  disableIntraprocessDelivery();
  // each participant takes the next participant id of the process; Fast DDS announced itself
  // to the first 4 ids' ports only, so the third pair (ids 4 and 5) never matched
  // (dds_participant.cpp, kDiscoveredParticipantIds)
  for (int pair = 1; pair <= 5; ++pair) {
    DdsParticipant px4(test::privateDomainId(), "test px4");
    DdsParticipant companion(test::privateDomainId(), "test companion");
    DdsStateSource source(companion);
    DdsWriter<msg::VehicleOdometry_PubSubType> writer(px4, kVehicleOdometry, kPx4WriterQos);
    EXPECT_TRUE(waitFor([&] { return writer.matchedReaders() > 0 && source.matchedWriters() > 0; },
                        kDiscoveryTimeout_s))
        << "pair " << pair;
  }
}

TEST_F(DdsLoopback, OdometryReachesTheLoopConverted) {
  DdsStateSource source(companion_);
  DdsWriter<msg::VehicleOdometry_PubSubType> writer(px4_, kVehicleOdometry, kPx4WriterQos);
  // both ends: a best-effort reader drops data of a writer it has not matched yet
  ASSERT_TRUE(waitFor([&] { return writer.matchedReaders() > 0 && source.matchedWriters() > 0; },
                      kDiscoveryTimeout_s));

  const Px4VehicleOdometry sent = hoverOdometry(linkTime_us());
  auto wire = toDds(sent);
  ASSERT_TRUE(writer.write(wire));
  controller::State state;
  ASSERT_TRUE(waitFor([&] { return source.read(state); }, kDeliveryTimeout_s));

  controller::State expected;
  ASSERT_TRUE(stateFromPx4Odometry(sent, expected));
  EXPECT_TRUE(state.p_WB_W.isApprox(expected.p_WB_W, test::kFloat32StateTol));
  EXPECT_TRUE(state.v_WB_W.isApprox(expected.v_WB_W, test::kFloat32StateTol));
  EXPECT_TRUE(state.R_WB.isApprox(expected.R_WB, test::kFloat32StateTol));
  EXPECT_TRUE(state.w_B.isApprox(expected.w_B, test::kFloat32StateTol));
  // NED (1, 2, -3) is world (2, 1, 3) (frames.hpp)
  EXPECT_NEAR(state.p_WB_W.x(), 2.0, test::kFloat32StateTol);
  EXPECT_NEAR(state.p_WB_W.z(), 3.0, test::kFloat32StateTol);
  EXPECT_FALSE(source.read(state));  // nothing new
}

TEST_F(DdsLoopback, OutOfOrderAndLateSamplesAreDropped) {
  DdsStateSource source(companion_);
  DdsWriter<msg::VehicleOdometry_PubSubType> writer(px4_, kVehicleOdometry, kPx4WriterQos);
  // both ends: a best-effort reader drops data of a writer it has not matched yet
  ASSERT_TRUE(waitFor([&] { return writer.matchedReaders() > 0 && source.matchedWriters() > 0; },
                      kDiscoveryTimeout_s));

  const std::uint64_t now_us = linkTime_us();
  auto newer = toDds(hoverOdometry(now_us));
  auto older = toDds(hoverOdometry(now_us - 1000));  // 1 ms before: out of order
  auto stale = toDds(hoverOdometry(now_us - 1'000'000));
  ASSERT_TRUE(writer.write(newer));
  ASSERT_TRUE(waitFor([&] { return source.receivedSamples() >= 1; }, kDeliveryTimeout_s));
  ASSERT_TRUE(writer.write(older));
  ASSERT_TRUE(waitFor([&] { return source.receivedSamples() >= 2; }, kDeliveryTimeout_s));
  EXPECT_EQ(source.droppedOutOfOrder(), 1u);

  controller::State state;
  EXPECT_TRUE(source.read(state));
  EXPECT_FALSE(source.read(state));  // the older one never reached the loop

  // a fresh source: a sample older than max_age_s is late
  DdsStateSource fresh(companion_, DdsStateSourceParams{}, linkTime_us);
  ASSERT_TRUE(waitFor([&] { return writer.matchedReaders() > 1 && fresh.matchedWriters() > 0; },
                      kDiscoveryTimeout_s));
  ASSERT_TRUE(writer.write(stale));
  ASSERT_TRUE(waitFor([&] { return fresh.receivedSamples() >= 1; }, kDeliveryTimeout_s));
  EXPECT_EQ(fresh.droppedLate(), 1u);
  EXPECT_FALSE(fresh.read(state));
}

TEST_F(DdsLoopback, SinkPublishesMotorsHeartbeatAndHandshake) {
  std::mutex mutex;
  std::vector<Px4ActuatorMotors> motors;
  std::atomic<int> heartbeats{0};
  std::vector<std::uint32_t> commands;
  DdsReader<msg::ActuatorMotors_PubSubType> motor_reader(
      px4_, kActuatorMotors, kActuatorMotors.px4_qos, [&](const msg::ActuatorMotors_& m) {
        std::lock_guard<std::mutex> lock(mutex);
        motors.push_back(fromDds(m));
      });
  DdsReader<msg::OffboardControlMode_PubSubType> heartbeat_reader(
      px4_, kOffboardControlMode, kOffboardControlMode.px4_qos,
      [&](const msg::OffboardControlMode_& m) {
        if (m.direct_actuator() && !m.position()) heartbeats.fetch_add(1);
      });
  DdsReader<msg::VehicleCommand_PubSubType> command_reader(
      px4_, kVehicleCommand, kVehicleCommand.px4_qos, [&](const msg::VehicleCommand_& m) {
        std::lock_guard<std::mutex> lock(mutex);
        commands.push_back(m.command());
      });

  DdsActuatorSinkParams params;
  params.motor_map.max_rotor_speed_rad_s = 1000.0;
  params.handshake.stream_before_switch_s = 0.0;  // ask for offboard with the first command
  DdsActuatorSink sink(companion_, params);
  ASSERT_TRUE(waitFor([&] { return sink.matchedMotorReaders() > 0; }, kDiscoveryTimeout_s));
  ASSERT_TRUE(waitFor([&] { return motor_reader.matchedWriters() > 0; }, kDiscoveryTimeout_s));
  ASSERT_TRUE(waitFor([&] { return command_reader.matchedWriters() > 0; }, kDiscoveryTimeout_s));
  ASSERT_TRUE(waitFor([&] { return heartbeat_reader.matchedWriters() > 0; }, kDiscoveryTimeout_s));

  controller::ActuatorCommand command;
  for (int i = 0; i < controller::kNumRotors; ++i) command.rotor_speed_rad_s[i] = 100.0 * (i + 1);
  // written every poll, as the 250 Hz loop does: PX4's actuator QoS is best effort, so a single
  // sample may be lost on a loaded machine
  ASSERT_TRUE(waitFor(
      [&] {
        sink.write(command);
        std::lock_guard<std::mutex> lock(mutex);
        return !motors.empty() && !commands.empty() && heartbeats.load() > 0;
      },
      kDeliveryTimeout_s));
  std::lock_guard<std::mutex> lock(mutex);
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const double ratio = 0.1 * (i + 1);
    EXPECT_NEAR(motors.front().control[i], ratio * ratio, test::kFloat32StateTol);
  }
  EXPECT_TRUE(std::isnan(motors.front().control[8]));  // unused outputs stay NaN
  EXPECT_GT(motors.front().timestamp, 0u);
  EXPECT_EQ(commands.front(), kVehicleCmdDoSetMode);
}

}  // namespace
}  // namespace aerobull::hw::dds
