// The plate moved 2 cm in hover through the emulated XL430 and its lead screw. It must
// arrive within the travel time the datasheet speed gives (0.02 m at ~1.02 mm/s, ~20 s) and
// not sooner (which would mean the plant, not the emulated servo, moved it), while the flight
// stays within the hover budgets. Slow: the travel is in wall-clock time; 2 cm take 130 times the
// wall-clock slack, enough to tell the lead screw's speed from any other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sitl_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

/// Plate travel asked of the emulated XL430 [m].
constexpr double kPlateTarget_m = 0.02;

/// After the expected travel the run may go on this long before the test gives up [s].
constexpr double kGiveUpAfter_s = 5.0;

TEST(Sitl, PlateReaches2cmWithinTheLeadScrewTravelTime) {
  const Scenario scenario = test::hoverScenario();
  SitlOptions options = test::quietOptions();
  options.reference.hover = true;
  options.reference.plate_m = kPlateTarget_m;
  const double tolerance_m = options.stepper.plate_arrival_tolerance_m;
  // stop once the plate is there: the remaining hover adds nothing
  options.on_cycle = [tolerance_m](const hw::CycleRecord&, SitlRig& rig) {
    if (std::fabs(rig.plant().trueState().plate_position_m - kPlateTarget_m) < tolerance_m) {
      rig.loop().requestStop();
    }
  };
  SitlRig rig(scenario, options);
  const double speed_m_s = test::plateSpeed_m_s(rig.hardware().plate_map);
  const double travel_s = kPlateTarget_m / speed_m_s;
  const SitlResult result = rig.run(travel_s + kGiveUpAfter_s);
  std::printf("%s", result.summary().c_str());

  ASSERT_TRUE(result.plate_arrival_s.has_value()) << "plate at " << result.final_plate_m << " m";
  std::printf("plate at 0.02 m after %.1f s (lead screw travel %.1f s)\n", *result.plate_arrival_s,
              travel_s);
  // "arrived" is within the tolerance of the target: that much travel before the end
  const double arrival_s = (kPlateTarget_m - tolerance_m) / speed_m_s;
  EXPECT_NEAR(*result.plate_arrival_s, arrival_s, test::kWallClockSlack_s);
  EXPECT_EQ(result.failure, Failure::kNone) << result.failure_detail;
  // a servo may miss replies while the shared host stalls, but must be answering at the end
  EXPECT_TRUE(result.devices_faulty_at_end.empty());
  EXPECT_LT(result.max_position_error_m, test::kHoverPositionBudget_m);
  EXPECT_LT(result.max_attitude_error_deg, test::kHoverAttitudeBudget_deg);
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
