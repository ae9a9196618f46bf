// The in-process SITL pushes: Case 1 up to the end of its first contact phase (approach,
// standoff, contact at delta_p = 0.6 m with the plate at l = 0) through the vehicle's loop in
// wall-clock time, 22 s. The settled force of the contact phase must be the runner's on the
// same plant within the SITL's push tolerance, the one the two-process push
// (sitl_dds_push_test.cpp) is held to.
#include <gtest/gtest.h>

#include <cstdio>

#include "../../common/tolerances.hpp"
#include "sitl_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

TEST(SitlPush, Case1sFirstContactPushesWithTheRunnersForce) {
  const Scenario scenario = test::firstContactScenario();
  ASSERT_EQ(scenario.phases.size(), 3u);
  const Phase& contact = scenario.phases.back();
  ASSERT_EQ(contact.name, "contact");

  const test::RunnerPush in_process = test::runnerPush(scenario);
  ASSERT_TRUE(in_process.ok) << in_process.failure;
  const double in_process_N = in_process.settled_force_N;

  SitlRig rig(scenario, test::quietOptions());
  const SitlResult result = rig.run(scenario.duration_s());
  std::printf("%s", result.summary().c_str());
  EXPECT_EQ(result.failure, Failure::kNone) << result.failure_detail;
  EXPECT_EQ(result.loop.final_mode, hw::GuardMode::kActive);

  // the contact phase's settled window, in loop time as the runner's in sim time
  const double start_s = scenario.duration_s() - contact.duration_s;
  const double from_s = start_s + contact.settle_s;
  const double to_s = scenario.duration_s();
  ASSERT_TRUE(result.first_contact_s.has_value()) << "the EE never touched the wall";
  EXPECT_GT(*result.first_contact_s, start_s);
  EXPECT_LT(*result.first_contact_s, from_s);
  const double sitl_N = meanNormalForce_N(result.contact_force, from_s, to_s);
  std::printf(
      "push: in-process SITL settled force %.3f N, runner %.3f N (difference %.3f N, "
      "tolerance %.3f N)\n",
      sitl_N, in_process_N, sitl_N - in_process_N, aerobull::test::kSitlPushForceTol_N);
  EXPECT_NEAR(sitl_N, in_process_N, aerobull::test::kSitlPushForceTol_N);
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
