// Hover 5 s in wall-clock time through the vehicle's loop, with the emulated servos
// and the plate commanded to 0.1 m. The lead screw moves the plate ~1 mm/s, so in 5 s it covers
// ~5.1 mm; the test checks that it moves at exactly that speed (the emulator, not the plant,
// is the servo) and that the flight stays within the hover budgets. The full travel to 0.1 m is
// the slow sitl_plate_travel_test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sitl_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

using test::kPlateTarget_m;

constexpr double kHover_s = 5.0;

TEST(Sitl, HoverFiveSecondsWithEmulatedServosAndPlateCommandedTo10cm) {
  const Scenario scenario = test::hoverScenario();
  SitlOptions options = test::quietOptions();
  options.reference.hover = true;
  options.reference.plate_m = kPlateTarget_m;
  SitlRig rig(scenario, options);
  const SitlResult result = rig.run(kHover_s);
  std::printf("%s", result.summary().c_str());

  // the flight
  EXPECT_EQ(result.failure, Failure::kNone) << result.failure_detail;
  // a servo may miss replies while the shared host stalls, but must be answering at the end
  EXPECT_TRUE(result.devices_faulty_at_end.empty());
  EXPECT_EQ(result.loop.final_mode, hw::GuardMode::kActive);
  EXPECT_LT(result.max_position_error_m, test::kHoverPositionBudget_m);
  EXPECT_LT(result.max_attitude_error_deg, test::kHoverAttitudeBudget_deg);

  // the plate moves at the emulated XL430's speed, toward 0.1 m
  const double speed_m_s = test::plateSpeed_m_s(rig.hardware().plate_map);
  const double travel_s = kPlateTarget_m / speed_m_s;
  std::printf("plate: %.2f mm after %.1f s (%.3f mm/s expected; 0.1 m takes %.0f s)\n",
              1e3 * result.final_plate_m, kHover_s, 1e3 * speed_m_s, travel_s);
  EXPECT_NEAR(result.final_plate_m, speed_m_s * kHover_s, speed_m_s * test::kWallClockSlack_s);
  EXPECT_NEAR(result.plate_target_m, kPlateTarget_m, hw::platePerTick_m(rig.hardware().plate_map));
  EXPECT_FALSE(result.plate_arrival_s.has_value());
  // the plant's joints are where the emulated shafts are
  const auto truth = rig.plant().trueState();
  const double shaft_plate_m = hw::xl430PositionToPlate_m(
      rig.plateEmulator().presentPosition_ticks(), rig.hardware().plate_map);
  EXPECT_NEAR(truth.plate_position_m, shaft_plate_m, test::kJointFollowsShaft_m);
  EXPECT_EQ(rig.plateEmulator().goalPosition_ticks(),
            hw::plateToXl430Goal_ticks(kPlateTarget_m, rig.hardware().plate_map));
  // the tilt shaft may have moved on since the last plant step: at most one period at the
  // AX-12A's speed, plus the tick the reading is rounded to
  const double tilt_per_tick_rad = hw::tiltPerTick_rad(rig.hardware().tilt_map);
  const double tilt_slack_rad =
      (rig.tiltEmulator().speed_ticks_s() / options.rate_Hz + 1.0) * tilt_per_tick_rad;
  EXPECT_NEAR(truth.tilt_rad,
              hw::ax12aPositionToTilt_rad(rig.tiltEmulator().presentPosition_ticks(),
                                          rig.hardware().tilt_map),
              tilt_slack_rad);

  // the loop: every deadline counted, the period near 4 ms, nothing thrown
  const hw::LoopReport& loop = result.loop;
  EXPECT_EQ(loop.counters.cycles + loop.timing.missedDeadlines(), loop.expected_cycles);
  const double period_s = 1.0 / options.rate_Hz;
  EXPECT_NEAR(loop.timing.meanPeriod_s(), period_s, test::kMeanPeriodRelTol * period_s);
  EXPECT_EQ(loop.counters.source_errors, 0u);
  EXPECT_EQ(loop.counters.sink_errors, 0u);
  // the plant kept wall-clock time: one step per deadline, skipped ones caught up
  EXPECT_NEAR(result.sim_time_s, loop.expected_cycles * period_s, test::kWallClockSlack_s);
}

TEST(Sitl, LostOdometryHoldsThenDisarmsTheRotors) {
  const Scenario scenario = test::hoverScenario();
  SitlOptions options = test::quietOptions();
  options.reference.hover = true;
  // the pose stream stops half a second in
  constexpr std::uint64_t kLossCycle = 125;
  options.on_cycle = [](const hw::CycleRecord& record, SitlRig& rig) {
    if (record.cycle == kLossCycle) rig.poseSource().setWithheld(true);
  };
  SitlRig rig(scenario, options);
  const SitlResult result = rig.run(1.0);
  const auto hold = static_cast<std::uint64_t>(rig.hardware().loop.guard.hold_cycles);
  EXPECT_EQ(result.loop.counters.held_cycles, hold);
  EXPECT_EQ(result.loop.final_mode, hw::GuardMode::kDisarmed);
  EXPECT_FALSE(result.ok());
  // the disarm event comes hold + 1 cycles after the last fresh state
  bool found = false;
  for (const SitlEvent& event : result.events) {
    if (event.text.find("disarmed") == std::string::npos) continue;
    found = true;
    EXPECT_EQ(event.cycle, kLossCycle + hold + 1);
  }
  EXPECT_TRUE(found);
  // PX4 got NaN: the plant's rotors spin down
  for (const double omega : rig.plant().heldCommand().rotor_speed_rad_s)
    EXPECT_DOUBLE_EQ(omega, 0.0);
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
