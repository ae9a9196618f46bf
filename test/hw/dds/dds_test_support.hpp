// Shared helpers of the DDS tests: the test-private domain id and polling waits.
#pragma once

#include <unistd.h>

#include <functional>

#include "../../common/private_dds_domain.hpp"
#include "../../common/tolerances.hpp"
#include "aerobull/hw/dds/dds_topics.hpp"
#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw::dds::test {

/// A domain id no other test process holds (test/common/private_dds_domain.hpp).
using ::aerobull::test::privateDomainId;
static_assert(::aerobull::test::kTestDomainIds == kMaxDomainId, "the test ids span every id");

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
