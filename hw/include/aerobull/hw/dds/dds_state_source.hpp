// The loop's pose and twist over DDS: PX4's VehicleOdometry on rt/fmu/out/vehicle_odometry
// -> controller::State, through the same conversion as Px4OdometrySource (px4_odometry_source.hpp,
// frames.hpp). Late and out-of-order samples are dropped by timestamp before they reach the
// loop, so a missing sample is what the command guard sees (hold, then disarm).
#pragma once

#include <atomic>
#include <cstdint>

#include "aerobull/hw/dds/dds_participant.hpp"
#include "aerobull/hw/dds/latency_recorder.hpp"
#include "aerobull/hw/px4_odometry_source.hpp"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"

namespace aerobull::hw::dds {

struct DdsStateSourceParams {
  /// A sample whose timestamp_sample is older than this on arrival is dropped [s]; 0 keeps all.
  /// 0.02 s = 5 control periods: older than the guard's hold (3 cycles), the pose is stale.
  double max_age_s = 0.02;
  /// The topic: kVehicleOdometry (PX4's EKF output); a test may read another.
  TopicSpec topic = kVehicleOdometry;
};

class DdsStateSource final : public StateSource {
 public:
  /// Subscribes at once. clock gives "now" for the age check [us] (the publisher's clock).
  /// Throws std::invalid_argument for a negative max_age_s, std::runtime_error from DDS.
  DdsStateSource(DdsParticipant& participant, const DdsStateSourceParams& params = {},
                 LinkClock clock = linkTime_us);

  bool read(controller::State& state) override { return inner_.read(state); }
  const char* name() const override { return "DDS vehicle_odometry"; }

  std::uint64_t receivedSamples() const { return received_.load(); }
  /// timestamp_sample not after the newest accepted one (a duplicate or out of order).
  std::uint64_t droppedOutOfOrder() const { return out_of_order_.load(); }
  /// Older than max_age_s on arrival.
  std::uint64_t droppedLate() const { return late_.load(); }
  /// Accepted by timestamp, then not usable (frame, NaN): counted by read().
  std::uint64_t unusableSamples() const { return inner_.unusableMessages(); }
  int matchedWriters() const { return reader_.matchedWriters(); }
  /// Publish-to-receive latency of every sample (its timestamp against clock on arrival).
  LatencySummary receiveLatency() const { return latency_.summary(); }

 private:
  void onSample(const px4_msgs::msg::dds_::VehicleOdometry_& message);

  DdsStateSourceParams params_;
  LinkClock clock_;
  Px4OdometrySource inner_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> out_of_order_{0};
  std::atomic<std::uint64_t> late_{0};
  LatencyRecorder latency_;
  std::uint64_t newest_sample_us_ = 0;  // listener thread only
  bool any_accepted_ = false;           // listener thread only
  // last: it starts calling onSample as soon as it exists
  DdsReader<px4_msgs::msg::dds_::VehicleOdometry_PubSubType> reader_;
};

}  // namespace aerobull::hw::dds
