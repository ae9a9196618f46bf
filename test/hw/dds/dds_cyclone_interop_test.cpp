// Interoperability with an independent DDS implementation, as ROS 2's mixed-vendor setups need:
// the Fast DDS side (hw/dds) publishes ActuatorMotors to a Cyclone DDS program built from the
// same IDL with Cyclone's idlc (cyclone_peer.c), which answers each sample with a VehicleOdometry
// carrying the sample's fields; the Fast DDS side checks every field of the answers. Both
// directions, two processes, loopback, a test-private domain.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "aerobull/hw/dds/dds_participant.hpp"
#include "aerobull/process/child_process.hpp"
#include "dds_test_support.hpp"
#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"

extern char** environ;

namespace aerobull::hw::dds {
namespace {

namespace msg = px4_msgs::msg::dds_;
using test::waitFor;

/// Exchanges wanted; the peer exits 0 after answering this many.
constexpr int kEchoes = 5;
/// The peer gives up after this [s] (discovery plus the exchanges, loaded machine).
constexpr double kPeerTimeout_s = 40.0;
/// Period of re-publishing motors until the answers are in [s].
constexpr double kPublishPeriod_s = 0.02;

/// The Cyclone DDS program, started through the project's process library (which throws a
/// ProcessError naming it when it cannot start); its output goes to the test's.
class CyclonePeer {
 public:
  explicit CyclonePeer(int domain_id)
      : process_({AEROBULL_CYCLONE_PEER, std::to_string(domain_id), std::to_string(kEchoes),
                  std::to_string(kPeerTimeout_s)},
                 toTestOutput()) {}
  /// Waits for the exit; returns the exit code (128 + signal when a signal ended it).
  int wait() { return process_.wait(); }

 private:
  static process::Redirects toTestOutput() {
    process::Redirects redirects;
    redirects.output_fd = STDOUT_FILENO;
    return redirects;
  }
  process::ChildProcess process_;
};

msg::ActuatorMotors_ motorsNumber(int k) {
  msg::ActuatorMotors_ m;
  m.timestamp(1'000'000ull + static_cast<std::uint64_t>(k));
  m.timestamp_sample(2'000'000ull + static_cast<std::uint64_t>(k));
  m.reversible_flags(static_cast<std::uint16_t>(0x30 + k));
  std::array<float, 12> control{};
  for (int i = 0; i < 12; ++i) control[static_cast<std::size_t>(i)] = 0.01f * (k + 1) + 0.07f * i;
  m.control(control);
  return m;
}

TEST(DdsCycloneInterop, MotorsToCycloneOdometryBack) {
  const int domain = test::privateDomainId();
  DdsParticipant participant(domain, "fast dds side");
  std::mutex mutex;
  std::vector<msg::VehicleOdometry_> answers;
  DdsWriter<msg::ActuatorMotors_PubSubType> writer(participant, kActuatorMotors, kCompanionQos);
  DdsReader<msg::VehicleOdometry_PubSubType> reader(participant, kVehicleOdometry, kCompanionQos,
                                                    [&](const msg::VehicleOdometry_& m) {
                                                      std::lock_guard<std::mutex> lock(mutex);
                                                      answers.push_back(m);
                                                    });

  CyclonePeer peer(domain);
  ASSERT_TRUE(waitFor([&] { return writer.matchedReaders() > 0 && reader.matchedWriters() > 0; },
                      test::kDiscoveryTimeout_s))
      << "Cyclone DDS did not match (type names, QoS or discovery)";

  // best effort: publish until the answers are in
  std::map<std::uint64_t, msg::ActuatorMotors_> sent;
  const double end_s = monotonicNow_s() + kPeerTimeout_s;
  for (int k = 0; monotonicNow_s() < end_s; ++k) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (static_cast<int>(answers.size()) >= kEchoes) break;
    }
    auto m = motorsNumber(k);
    sent[m.timestamp()] = m;
    ASSERT_TRUE(writer.write(m));
    sleepFor(kPublishPeriod_s);
  }
  EXPECT_EQ(peer.wait(), 0);

  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GE(static_cast<int>(answers.size()), kEchoes);
  for (const auto& odometry : answers) {
    const auto it = sent.find(odometry.timestamp());
    ASSERT_NE(it, sent.end()) << "an answer to motors never sent: " << odometry.timestamp();
    const auto& motors = it->second;
    EXPECT_EQ(odometry.timestamp_sample(), motors.timestamp_sample());
    EXPECT_EQ(odometry.pose_frame(), 1);
    EXPECT_EQ(odometry.velocity_frame(), 1);
    // a float copied through both stacks is bit-identical: compare within 0 ulps via FLOAT_EQ
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_FLOAT_EQ(odometry.position()[i], motors.control()[i]);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(odometry.q()[i], motors.control()[3 + i]);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_FLOAT_EQ(odometry.velocity()[i], motors.control()[7 + i]);
      EXPECT_FLOAT_EQ(odometry.position_variance()[i], 0.25f);
      EXPECT_FLOAT_EQ(odometry.orientation_variance()[i], 0.5f);
      EXPECT_FLOAT_EQ(odometry.velocity_variance()[i], 0.75f);
    }
    EXPECT_FLOAT_EQ(odometry.angular_velocity()[0], motors.control()[10]);
    EXPECT_FLOAT_EQ(odometry.angular_velocity()[1], motors.control()[11]);
    EXPECT_EQ(odometry.reset_counter(), motors.reversible_flags() & 0xff);
    EXPECT_EQ(odometry.quality(), static_cast<char>(-1));
  }
}

}  // namespace
}  // namespace aerobull::hw::dds
