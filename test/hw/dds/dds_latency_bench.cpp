// Publish-to-receive latency of the DDS link at the loop's 250 Hz: VehicleOdometry (PX4 side ->
// companion) and ActuatorMotors (companion -> PX4 side), two participants over UDP loopback with
// intra-process delivery off, the PX4 topics' QoS. Latency = receive time - the timestamp the
// writer stamped (linkTime_us, one clock). Prints median, 99th percentile and max per topic.
//
// usage: hw_dds_latency_bench [DURATION_S]   (default 10 s)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "aerobull/hw/dds/dds_participant.hpp"
#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"

namespace {

using namespace aerobull::hw;
using namespace aerobull::hw::dds;
namespace msg = px4_msgs::msg::dds_;

struct Latencies {
  std::mutex mutex;
  std::vector<double> us;
  void add(std::uint64_t stamp_us) {
    const double latency = static_cast<double>(linkTime_us() - stamp_us);
    std::lock_guard<std::mutex> lock(mutex);
    us.push_back(latency);
  }
  void print(const char* name, std::size_t sent) {
    std::lock_guard<std::mutex> lock(mutex);
    std::sort(us.begin(), us.end());
    if (us.empty()) {
      std::printf("%-16s sent %zu received 0\n", name, sent);
      return;
    }
    const auto at = [&](double q) { return us[static_cast<std::size_t>(q * (us.size() - 1))]; };
    std::printf("%-16s sent %zu received %zu  median %.0f us  p99 %.0f us  max %.0f us\n", name,
                sent, us.size(), at(0.5), at(0.99), us.back());
  }
};

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  disableIntraprocessDelivery();
  const int domain = 1 + static_cast<int>(static_cast<unsigned>(::getpid()) % kMaxDomainId);
  DdsParticipant px4(domain, "bench px4");
  DdsParticipant companion(domain, "bench companion");
  Latencies odometry_latency;
  Latencies motors_latency;
  DdsWriter<msg::VehicleOdometry_PubSubType> odometry_writer(px4, kVehicleOdometry, kPx4WriterQos);
  DdsReader<msg::VehicleOdometry_PubSubType> odometry_reader(
      companion, kVehicleOdometry, kCompanionQos,
      [&](const msg::VehicleOdometry_& m) { odometry_latency.add(m.timestamp()); });
  DdsWriter<msg::ActuatorMotors_PubSubType> motors_writer(companion, kActuatorMotors,
                                                          kCompanionQos);
  DdsReader<msg::ActuatorMotors_PubSubType> motors_reader(
      px4, kActuatorMotors, kPx4ReaderQos,
      [&](const msg::ActuatorMotors_& m) { motors_latency.add(m.timestamp()); });

  // matched both ways before measuring
  const double give_up_s = monotonicNow_s() + 10.0;
  while ((odometry_writer.matchedReaders() == 0 || odometry_reader.matchedWriters() == 0 ||
          motors_writer.matchedReaders() == 0 || motors_reader.matchedWriters() == 0) &&
         monotonicNow_s() < give_up_s) {
    sleepFor(0.01);
  }

  const double period_s = 1.0 / 250.0;
  const auto cycles = static_cast<std::size_t>(duration_s / period_s);
  msg::VehicleOdometry_ odometry;
  msg::ActuatorMotors_ motors;
  double next_s = monotonicNow_s();
  for (std::size_t i = 0; i < cycles; ++i) {
    next_s += period_s;
    odometry.timestamp(linkTime_us());
    odometry_writer.write(odometry);
    motors.timestamp(linkTime_us());
    motors_writer.write(motors);
    const double wait_s = next_s - monotonicNow_s();
    if (wait_s > 0.0) sleepFor(wait_s);
  }
  sleepFor(0.1);
  std::printf("DDS loopback at 250 Hz for %.1f s (UDPv4 127.0.0.1, domain %d)\n", duration_s,
              domain);
  odometry_latency.print("vehicle_odometry", cycles);
  motors_latency.print("actuator_motors", cycles);
  return 0;
}
