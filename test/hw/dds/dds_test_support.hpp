// Shared helpers of the DDS tests: a test-private domain id and polling waits.
#pragma once

#include <unistd.h>

#include <functional>

#include "../../common/tolerances.hpp"
#include "aerobull/hw/dds/dds_topics.hpp"
#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw::dds::test {

/// A domain id of this test process, so parallel tests (ctest -j) do not meet: derived from the
/// PID, within 1..kMaxDomainId (0, ROS 2's default, is left to any ROS 2 node on the machine).
inline int privateDomainId(int offset = 0) {
  return 1 + static_cast<int>((static_cast<unsigned>(::getpid()) + static_cast<unsigned>(offset)) %
                              static_cast<unsigned>(kMaxDomainId));
}

/// Polls done every kPoll_s until it is true or timeout_s passes; returns done().
inline bool waitFor(const std::function<bool()>& done, double timeout_s) {
  const double end_s = monotonicNow_s() + timeout_s;
  while (!done()) {
    if (monotonicNow_s() > end_s) return done();
    sleepFor(kPoll_s);
  }
  return true;
}

}  // namespace aerobull::hw::dds::test
