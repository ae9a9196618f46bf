// The two-process SITL pushes: Case 1 up to the end of its first contact phase (approach,
// standoff, contact at delta_p = 0.6 m with the plate at l = 0), the PX4 stand-in in this test
// process and `aerobull companion case1.yaml --dds` as a child, 22 s of wall-clock flight.
//
// The companion learns of the touch from the odometry and the wall's pose
// (wall_contact_detector.hpp), the runner from the plant's contact force; both hang the push
// setpoints on the estimated O_B then. The estimate lags the truth by its 10 ms latency, so the
// runner's point lies ~1 cm short of where O_B touched (at ~1 m/s), the companion's within a
// cycle of it: the setpoints differ by that, and the settled force by K_x times it (the
// impedance law the runner's tests hold). So the test checks (a) the companion's contact point
// against the true O_B at the plant's first touch, and (b) the settled force of the contact
// phase, which the stand-in records, against the runner's plus K_x times the difference of the
// two contact points, within the in-process SITL's push tolerance (sitl_push_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "../../common/tolerances.hpp"
#include "aerobull/scenarios/reference_generator.hpp"
#include "aerobull/scenarios/sitl/px4_standin.hpp"
#include "sitl_dds_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

using test::Child;
using test::companionArgs;
using test::guardEndedFlight;
using test::kArmTimeout_s;
using test::kAttempts;
using test::outputPath;
using test::standInParams;
using test::StandInThread;

/// The O_B the companion latched the contact on, from its summary line.
std::optional<Eigen::Vector3d> latchedContact_m(const std::string& companion_output) {
  const std::size_t at = companion_output.find("contact latched at t = ");
  if (at == std::string::npos) return {};
  double t_s = 0.0;
  Eigen::Vector3d p_m;
  if (std::sscanf(companion_output.c_str() + at,
                  "contact latched at t = %lf s, O_B = (%lf, %lf, %lf)", &t_s, &p_m.x(), &p_m.y(),
                  &p_m.z()) != 4) {
    return {};
  }
  return p_m;
}

TEST(SitlDdsPush, Case1sFirstContactPushesWithTheInProcessForce) {
  const Scenario scenario = test::firstContactScenario();
  ASSERT_EQ(scenario.phases.size(), 3u);
  const Phase& contact = scenario.phases.back();
  ASSERT_EQ(contact.name, "contact");
  ASSERT_TRUE(contact.isPush());
  EXPECT_DOUBLE_EQ(*contact.delta_p_m, 0.6);
  EXPECT_DOUBLE_EQ(contact.plate_m, 0.0);
  // a vertical wall: the push is along x_W, where K_x acts
  ASSERT_DOUBLE_EQ(scenario.wall.inclination_rad, 0.0);
  const Eigen::Vector3d push_dir_W = pushDirection_W(scenario.wall);
  const double K_x_N_m = scenario.controller.gains.K_N_m.x();

  const test::RunnerPush in_process = test::runnerPush(scenario);
  ASSERT_TRUE(in_process.ok) << in_process.failure;
  std::printf("in-process: contact phase settled force %.3f N, setpoints latched at x %.4f m\n",
              in_process.settled_force_N, in_process.latched_p_WB_W.x());

  const double flight_s = scenario.duration_s();
  const double settled_s = contact.duration_s - contact.settle_s;
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    Px4StandIn stand_in(scenario, standInParams());
    StandInThread thread(stand_in, flight_s + 2.0 * kArmTimeout_s);
    Child companion(companionArgs(stand_in, flight_s, {}), outputPath("push"));
    const std::optional<int> status = companion.wait(flight_s + kArmTimeout_s);
    stand_in.requestStop();
    const StandInResult& result = thread.join();
    const std::string output = companion.output();
    std::printf("--- companion ---\n%s--- stand-in ---\n%s", output.c_str(),
                result.summary().c_str());
    if (attempt < kAttempts && guardEndedFlight(output, result, attempt)) continue;

    ASSERT_TRUE(status.has_value()) << "the companion did not end";
    EXPECT_EQ(*status, 0);
    EXPECT_TRUE(test::endedFlying(output));
    EXPECT_TRUE(result.simulation_error.empty()) << result.simulation_error;
    ASSERT_TRUE(result.last_motors_at_s.has_value());
    EXPECT_FALSE(result.failsafe_at_s && *result.failsafe_at_s < *result.last_motors_at_s)
        << "the failsafe fired while the companion flew";

    // (a) the touch: seen by the plant, and by the companion from the odometry
    ASSERT_TRUE(result.first_contact_at_s.has_value()) << "the EE never touched the wall";
    const std::optional<Eigen::Vector3d> latched_m = latchedContact_m(output);
    ASSERT_TRUE(latched_m.has_value()) << "the companion latched no contact";
    const double latch_error_m = (*latched_m - result.first_contact_p_WB_W).dot(push_dir_W);
    std::printf(
        "contact: true O_B x %.4f m at the plant's first touch; the companion latched x %.4f m "
        "(%+.1f mm), the runner x %.4f m\n",
        result.first_contact_p_WB_W.x(), latched_m->x(), 1e3 * latch_error_m,
        in_process.latched_p_WB_W.x());
    EXPECT_NEAR(latch_error_m, 0.0, aerobull::test::kSitlContactLatchTol_m);

    // (b) the settled push: the contact phase's last (duration - settle) seconds, which end
    // with the companion's last setpoint (its loop stops at the end of the contact phase)
    const double to_s = *result.last_motors_at_s;
    const double from_s = to_s - settled_s;
    EXPECT_LT(*result.first_contact_at_s, from_s) << "touched only in the settled window";
    const double sitl_N = meanNormalForce_N(result.contact_force, from_s, to_s);
    const double setpoint_shift_m = (*latched_m - in_process.latched_p_WB_W).dot(push_dir_W);
    const double expected_N = in_process.settled_force_N + K_x_N_m * setpoint_shift_m;
    std::printf(
        "push: two-process settled force %.3f N; in-process %.3f N + K_x x %.1f mm of setpoint "
        "= %.3f N (difference %+.3f N, tolerance %.3f N); attempt %d of %d\n",
        sitl_N, in_process.settled_force_N, 1e3 * setpoint_shift_m, expected_N, sitl_N - expected_N,
        aerobull::test::kSitlPushForceTol_N, attempt, kAttempts);
    EXPECT_NEAR(sitl_N, expected_N, aerobull::test::kSitlPushForceTol_N);
    return;
  }
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
