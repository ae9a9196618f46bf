// The two-process SITL over the DDS link: the PX4 stand-in (plant, servo emulators, PX4's
// topics) in this test process, the companion (`aerobull companion --dds`, the vehicle's loop)
// as a child process, over UDP loopback on a domain id of this test's PID. Each case is about
// 10 s of wall-clock flight.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "../../common/tolerances.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/px4_odometry_source.hpp"
#include "aerobull/scenarios/sitl/companion_rig.hpp"
#include "aerobull/scenarios/sitl/px4_standin.hpp"
#include "sitl_dds_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

/// Armed hover the hover case demands [s] (the in-process SITL's hover test flies 5 s).
constexpr double kHover_s = 5.0;
/// What the companion needs before it flies [s]: servo set-up, DDS discovery (~0.1 s on
/// loopback with the participant's fast initial announcements), 1 s of streaming setpoints
/// (OffboardHandshakeParams::stream_before_switch_s), mode switch and arm (a VehicleStatus
/// period each, 0.1 s). 3 s covers a loaded machine; the hover case waits for the arming
/// itself and ends the companion by SIGTERM.
constexpr double kStartUp_s = 3.0;
/// Flight before a fault is injected [s].
constexpr double kBeforeFault_s = 1.0;
using hw::dds::test::kFloat32StateTol;
using test::Child;
using test::companionArgs;
using test::guardEndedFlight;
using test::kArmTimeout_s;
using test::kAttempts;
using test::kHostStall_s;
using test::outputPath;
using test::standInParams;
using test::StandInThread;

/// `aerobull companion --dds --hover` for duration_s.
std::vector<std::string> hoverArgs(const Px4StandIn& stand_in, double duration_s) {
  return companionArgs(stand_in, duration_s, {"--hover"});
}

bool waitArmedFor(const Px4StandIn& stand_in, double armed_s) {
  const double end_s = hw::monotonicNow_s() + kArmTimeout_s;
  while (!stand_in.armed()) {
    if (hw::monotonicNow_s() > end_s) return false;
    hw::sleepFor(0.005);
  }
  hw::sleepFor(armed_s);
  return stand_in.armed();
}

void expectRotorsStopped(const Px4StandIn& stand_in) {
  // NaN rotor commands, which the plant holds as disarmed (0 rad/s)
  for (const double omega : stand_in.plant().heldCommand().rotor_speed_rad_s)
    EXPECT_DOUBLE_EQ(omega, 0.0);
}

TEST(SitlDds, OdometryFromStateIsTheInverseOfTheCompanionsConversion) {
  controller::State state;
  state.p_WB_W = {0.3, -1.2, 1.5};
  state.v_WB_W = {0.1, 0.2, -0.3};
  state.R_WB = controller::rotationFromRollPitchYaw(0.1, -0.2, 0.7);
  state.w_B = {0.4, -0.5, 0.6};
  controller::State back;
  ASSERT_TRUE(hw::stateFromPx4Odometry(px4OdometryFromState(state, 42), back));
  EXPECT_TRUE(back.p_WB_W.isApprox(state.p_WB_W, kFloat32StateTol));
  EXPECT_TRUE(back.v_WB_W.isApprox(state.v_WB_W, kFloat32StateTol));
  EXPECT_TRUE(back.w_B.isApprox(state.w_B, kFloat32StateTol));
  EXPECT_LT((back.R_WB - state.R_WB).norm(), kFloat32StateTol);
  // NED: z down
  EXPECT_NEAR(px4OdometryFromState(state, 42).position[2], -1.5, kFloat32StateTol);
}

TEST(SitlDds, AStopAskedForBeforeTheCompanionRunsEndsItsRunAfterTheFirstCycle) {
  // what a SIGTERM between the companion's handler installation and its loop's start does
  // (ControlLoop::run clears the loop's own stop flag when it begins); the stand-in is not run,
  // its servo emulators answer on their own
  const Scenario scenario = test::hoverScenario();
  Px4StandIn stand_in(scenario, standInParams());
  CompanionOptions options;
  options.domain_id = test::privateDomainId();
  options.reference.hover = true;
  options.realtime = false;
  options.tilt_port = stand_in.tiltPort();
  options.plate_port = stand_in.platePort();
  CompanionRig rig(scenario, options);
  rig.requestStop();
  constexpr double kRun_s = 5.0;
  const double start_s = hw::monotonicNow_s();
  const CompanionResult result = rig.run(kRun_s);
  const double ran_s = hw::monotonicNow_s() - start_s;
  std::printf("a stop asked for before run(%.0f s): ended after %llu cycles, %.3f s\n", kRun_s,
              static_cast<unsigned long long>(result.loop.counters.cycles), ran_s);
  EXPECT_EQ(result.loop.counters.cycles, 1u);
  EXPECT_LT(ran_s, kRun_s / 2.0);
}

TEST(SitlDds, TwoProcessesHoverFiveSecondsWithinTheInProcessBudgets) {
  const Scenario scenario = test::hoverScenario();
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    Px4StandIn stand_in(scenario, standInParams());
    const double companion_s = kHover_s + 2.0 * kArmTimeout_s;  // ended by SIGTERM
    StandInThread thread(stand_in, companion_s + kArmTimeout_s);
    Child companion(hoverArgs(stand_in, companion_s), outputPath("hover"));
    const bool flew = waitArmedFor(stand_in, kHover_s);
    companion.terminate();  // ends its loop after the cycle, with the summary
    const std::optional<int> status = companion.wait(kArmTimeout_s);
    stand_in.requestStop();
    const StandInResult& result = thread.join();
    const std::string output = companion.output();
    std::printf("--- companion ---\n%s--- stand-in ---\n%s", output.c_str(),
                result.summary().c_str());
    if (attempt < kAttempts && guardEndedFlight(output, result, attempt)) continue;

    EXPECT_TRUE(flew) << "not armed, or disarmed within " << kHover_s << " s";
    ASSERT_TRUE(status.has_value()) << "the companion did not end";
    EXPECT_EQ(*status, 0);
    EXPECT_TRUE(test::endedFlying(output));
    EXPECT_NE(output.find("sink_errors=0"), std::string::npos);
    ASSERT_TRUE(result.armed_at_s.has_value());
    EXPECT_GE(result.armed_s, kHover_s);
    EXPECT_FALSE(result.failsafe_at_s.has_value());
    EXPECT_TRUE(result.simulation_error.empty()) << result.simulation_error;
    EXPECT_GT(result.motors_received, 0u);
    // the in-process SITL's hover budgets, on the true state
    EXPECT_LT(result.max_position_error_m, test::kHoverPositionBudget_m);
    EXPECT_LT(result.max_attitude_error_deg, test::kHoverAttitudeBudget_deg);
    // the plant kept wall-clock time while armed
    EXPECT_GE(result.sim_time_s, result.armed_s - kHostStall_s);
    std::printf("hovered on attempt %d of %d\n", attempt, kAttempts);
    return;
  }
}

TEST(SitlDds, LostOdometryMakesTheCompanionHoldThenDisarm) {
  const Scenario scenario = test::hoverScenario();
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    Px4StandIn stand_in(scenario, standInParams());
    const double companion_s = kHover_s + kStartUp_s;
    StandInThread thread(stand_in, companion_s + kArmTimeout_s);
    Child companion(hoverArgs(stand_in, companion_s), outputPath("odometry_loss"));
    if (!waitArmedFor(stand_in, kBeforeFault_s)) {
      stand_in.requestStop();
      const StandInResult& result = thread.join();
      companion.wait(kArmTimeout_s);
      if (attempt < kAttempts && guardEndedFlight(companion.output(), result, attempt)) continue;
      FAIL() << "not armed for " << kBeforeFault_s << " s:\n" << companion.output();
    }
    const double loss_s = hw::monotonicNow_s();
    stand_in.setOdometryWithheld(true);
    // the companion ends once PX4 confirmed the disarm
    const std::optional<int> status = companion.wait(kArmTimeout_s);
    stand_in.requestStop();
    const StandInResult& result = thread.join();
    const std::string output = companion.output();
    std::printf("--- companion ---\n%s--- stand-in ---\n%s", output.c_str(),
                result.summary().c_str());

    ASSERT_TRUE(status.has_value()) << "the companion did not end";
    EXPECT_EQ(*status, 1);  // kExitUnstable: ended disarmed
    EXPECT_NE(output.find("final_mode=disarmed phase=disarmed"), std::string::npos);
    EXPECT_NE(output.find("holding"), std::string::npos);
    // disarmed by the companion's forced ARM_DISARM(0), not by the stand-in's failsafe
    ASSERT_TRUE(result.disarmed_by_command_at_s.has_value());
    EXPECT_FALSE(result.failsafe_at_s.has_value());
    // hold 3 cycles, disarm in the 4th: (hold + 1) periods after the last sample, plus the
    // command's way back and a host stall
    const auto& hardware = stand_in.hardware();
    const double disarm_bound_s =
        (hardware.loop.guard.hold_cycles + 2) / hardware.loop.rate_Hz + kHostStall_s;
    std::printf("odometry withheld -> disarmed in %.1f ms (bound %.1f ms)\n",
                1e3 * (*result.disarmed_by_command_at_s - loss_s), 1e3 * disarm_bound_s);
    EXPECT_LT(*result.disarmed_by_command_at_s - loss_s, disarm_bound_s);
    EXPECT_FALSE(result.final_status.armed);
    expectRotorsStopped(stand_in);
    return;
  }
}

TEST(SitlDds, KilledCompanionTriggersTheOffboardLossFailsafe) {
  const Scenario scenario = test::hoverScenario();
  const StandInParams params = standInParams();
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    Px4StandIn stand_in(scenario, params);
    StandInThread thread(stand_in, kHover_s + kStartUp_s + kArmTimeout_s);
    Child companion(hoverArgs(stand_in, kHover_s + kStartUp_s), outputPath("killed"));
    if (!waitArmedFor(stand_in, kBeforeFault_s)) {
      stand_in.requestStop();
      const StandInResult& result = thread.join();
      companion.wait(kArmTimeout_s);
      if (attempt < kAttempts && guardEndedFlight(companion.output(), result, attempt)) continue;
      FAIL() << "not armed for " << kBeforeFault_s << " s:\n" << companion.output();
    }
    companion.kill();
    const double kill_s = hw::monotonicNow_s();
    ASSERT_TRUE(companion.wait(kArmTimeout_s).has_value());
    const double end_s = kill_s + params.offboard_loss_timeout_s + 1.0;
    while (stand_in.armed() && hw::monotonicNow_s() < end_s) hw::sleepFor(0.005);
    hw::sleepFor(0.1);  // a few plant steps with the rotors stopped
    stand_in.requestStop();
    const StandInResult& result = thread.join();
    std::printf("--- stand-in ---\n%s", result.summary().c_str());

    ASSERT_TRUE(result.failsafe_at_s.has_value());
    EXPECT_FALSE(result.disarmed_by_command_at_s.has_value());
    const double period_s = 1.0 / params.rate_Hz;
    // fired at the first cycle after COM_OF_LOSS_T of silence
    EXPECT_GT(result.failsafe_silence_s, params.offboard_loss_timeout_s);
    EXPECT_LT(result.failsafe_silence_s, params.offboard_loss_timeout_s + period_s + kHostStall_s);
    // the last messages came at most one companion period before the kill
    const double after_kill_s = *result.failsafe_at_s - kill_s;
    std::printf("companion killed -> rotors stopped after %.3f s (COM_OF_LOSS_T %.1f s)\n",
                after_kill_s, params.offboard_loss_timeout_s);
    EXPECT_GT(after_kill_s, params.offboard_loss_timeout_s - 2.0 * period_s - kHostStall_s);
    EXPECT_LT(after_kill_s, params.offboard_loss_timeout_s + period_s + kHostStall_s);
    EXPECT_FALSE(result.final_status.armed);
    EXPECT_FALSE(result.final_status.offboard);
    expectRotorsStopped(stand_in);
    return;
  }
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
