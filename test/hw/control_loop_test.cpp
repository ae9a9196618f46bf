// The 250 Hz loop around the controller: timing statistics of a wall-clock run, and
// NaN-as-no-command when the state stops coming (hold the last command for a bounded number of
// cycles, then disarm, latched until rearm()).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "../common/tolerances.hpp"
#include "aerobull/controller/controller.hpp"
#include "aerobull/hw/control_loop.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/px4_motor_sink.hpp"
#include "loop_test_support.hpp"

namespace aerobull::hw {
namespace {

using test::HoverPoseSource;
using test::RecordingPx4Publisher;
using test::RecordingSink;

/// 2 s at 250 Hz.
constexpr double kRunDuration_s = 2.0;
constexpr double kRate_Hz = 250.0;
/// Fresh cycles before the state stops in the guard tests: enough for the controller to have
/// produced a command to hold.
constexpr int kFreshCycles = 10;

controller::Reference hoverReference() {
  controller::Reference reference;
  reference.p_W = Eigen::Vector3d(0.0, 0.0, 1.0);
  return reference;
}

/// A test's loop, its controller and seams, with events kept instead of printed.
struct LoopRig {
  controller::Controller controller;
  HoverPoseSource pose;
  ConstantReference reference{hoverReference()};
  RecordingSink sink;
  RecordingPx4Publisher px4;
  Px4MotorSink motors{px4, px4MotorMapFor(controller.params().vehicle)};
  ControlLoop loop;
  std::vector<std::string> log;

  explicit LoopRig(const ControlLoopParams& params = {})
      : loop(controller, pose, reference, params) {
    loop.addSink(sink);
    loop.addSink(motors);
    loop.setLog([this](const std::string& line) { log.push_back(line); });
  }
};

bool allRotorsNan(const controller::ActuatorCommand& command) {
  for (const double omega : command.rotor_speed_rad_s) {
    if (!std::isnan(omega)) return false;
  }
  return true;
}

bool sameCommand(const controller::ActuatorCommand& a, const controller::ActuatorCommand& b) {
  // a held command is a copy of the last one, bit for bit: compare with zero tolerance but
  // without ==, so NaN fields compare equal too
  const auto same = [](double x, double y) {
    return (std::isnan(x) && std::isnan(y)) || std::fabs(x - y) <= 0.0;
  };
  if (!same(a.tilt_rad, b.tilt_rad) || !same(a.plate_position_m, b.plate_position_m)) return false;
  for (int i = 0; i < controller::kNumRotors; ++i) {
    if (!same(a.rotor_speed_rad_s[i], b.rotor_speed_rad_s[i])) return false;
  }
  return true;
}

bool anyLineContains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& line : lines) {
    if (line.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(ControlLoop, TwoSecondsAt250HzReportPeriodStatistics) {
  ControlLoopParams params;
  params.rate_Hz = kRate_Hz;
  LoopRig rig(params);
  const double start_s = monotonicNow_s();
  const LoopReport report = rig.loop.run(kRunDuration_s);
  const double elapsed_s = monotonicNow_s() - start_s;
  const double period_s = 1.0 / kRate_Hz;
  std::printf("%s", report.summary().c_str());

  // every deadline of the run is either a cycle or a counted skip
  ASSERT_EQ(report.expected_cycles, static_cast<std::uint64_t>(kRunDuration_s * kRate_Hz));
  EXPECT_EQ(report.counters.cycles + report.timing.missedDeadlines(), report.expected_cycles);
  EXPECT_GE(static_cast<double>(report.counters.cycles),
            test::kMinCycleFraction * static_cast<double>(report.expected_cycles));
  // one period between consecutive wake-ups, each in the histogram exactly once
  EXPECT_EQ(report.timing.periods(), report.counters.cycles - 1);
  const auto& bins = report.timing.histogram();
  EXPECT_EQ(std::accumulate(bins.begin(), bins.end(), std::uint64_t{0}) +
                report.timing.underflow() + report.timing.overflow(),
            report.timing.periods());
  // the statistics describe a 4 ms loop
  EXPECT_NEAR(report.timing.meanPeriod_s(), period_s, test::kMeanPeriodRelTol * period_s);
  EXPECT_LE(report.timing.minPeriod_s(), report.timing.meanPeriod_s());
  EXPECT_GE(report.timing.maxPeriod_s(), report.timing.meanPeriod_s());
  EXPECT_GE(report.timing.stddevPeriod_s(), 0.0);
  EXPECT_GE(report.timing.maxWakeLatency_s(), report.timing.meanWakeLatency_s());
  EXPECT_GE(report.timing.meanWakeLatency_s(), 0.0);
  // wall-clock length: absolute deadlines neither stretch nor shrink the run
  EXPECT_GT(elapsed_s, kRunDuration_s - period_s);
  EXPECT_LT(elapsed_s, kRunDuration_s + test::kRunLengthSlack_s);
  // each cycle had a fresh state, ran the controller and wrote the sinks
  EXPECT_EQ(report.counters.fresh_states, report.counters.cycles);
  EXPECT_EQ(rig.sink.commands.size(), report.counters.cycles);
  EXPECT_EQ(rig.px4.published, static_cast<long>(report.counters.cycles));
  EXPECT_EQ(report.final_mode, GuardMode::kActive);
  EXPECT_NE(report.summary().find("period mean"), std::string::npos);
  EXPECT_NE(report.summary().find("loop jitter"), std::string::npos);
}

TEST(ControlLoop, MissingStateHoldsLastCommandThenDisarms) {
  ControlLoopParams params;
  LoopRig rig(params);
  const double period_s = 1.0 / params.rate_Hz;
  const int hold = params.guard.hold_cycles;
  ASSERT_GT(hold, 0);

  int cycle = 0;
  const auto next = [&] { return rig.loop.step(period_s * cycle++); };
  for (int n = 0; n < kFreshCycles; ++n) {
    const CycleRecord& record = next();
    ASSERT_TRUE(record.controller_ran);
    ASSERT_EQ(record.mode, GuardMode::kActive);
  }
  const controller::ActuatorCommand last = rig.loop.lastCycle().command;
  const double last_fresh_s = rig.loop.lastCycle().time_s;
  ASSERT_FALSE(allRotorsNan(last));

  // the state stops: the last command is held for exactly hold cycles ...
  rig.pose.fresh = false;
  for (int n = 0; n < hold; ++n) {
    const CycleRecord& record = next();
    EXPECT_EQ(record.mode, GuardMode::kHolding) << "missed cycle " << n + 1;
    EXPECT_FALSE(record.controller_ran);
    EXPECT_TRUE(sameCommand(record.command, last)) << "missed cycle " << n + 1;
    EXPECT_TRUE(sameCommand(rig.sink.commands.back(), last));
  }
  // ... then every field is "no command": rotors disarmed at PX4, servos hold
  const CycleRecord& disarm = next();
  EXPECT_EQ(disarm.mode, GuardMode::kDisarmed);
  EXPECT_TRUE(allRotorsNan(disarm.command));
  EXPECT_TRUE(std::isnan(disarm.command.tilt_rad));
  EXPECT_TRUE(std::isnan(disarm.command.plate_position_m));
  for (int rotor = 0; rotor < controller::kNumRotors; ++rotor) {
    EXPECT_TRUE(std::isnan(rig.px4.last.control[static_cast<std::size_t>(rotor)]))
        << "PX4 motor " << rotor + 1;
  }
  // bounded: disarmed hold + 1 periods after the last fresh sample
  EXPECT_NEAR(disarm.time_s - last_fresh_s, (hold + 1) * period_s, test::kCycleGridTimeTol_s);
  EXPECT_EQ(rig.loop.counters().held_cycles, static_cast<std::uint64_t>(hold));
  EXPECT_TRUE(anyLineContains(rig.log, "holding the last command"));
  EXPECT_TRUE(anyLineContains(rig.log, "disarmed"));

  // fresh samples do not spin the rotors up again: disarm latches
  rig.pose.fresh = true;
  for (int n = 0; n < kFreshCycles; ++n) {
    const CycleRecord& record = next();
    EXPECT_EQ(record.mode, GuardMode::kDisarmed);
    EXPECT_FALSE(record.controller_ran);
    EXPECT_TRUE(allRotorsNan(record.command));
  }
  // until rearm(): the next fresh cycle commands again
  rig.loop.rearm();
  const CycleRecord& rearmed = next();
  EXPECT_EQ(rearmed.mode, GuardMode::kActive);
  EXPECT_TRUE(rearmed.controller_ran);
  EXPECT_FALSE(allRotorsNan(rearmed.command));
}

TEST(ControlLoop, OneLateSampleIsBridgedWithoutDisarming) {
  LoopRig rig;
  const double period_s = 1.0 / rig.loop.params().rate_Hz;
  int cycle = 0;
  for (int n = 0; n < kFreshCycles; ++n) rig.loop.step(period_s * cycle++);
  rig.pose.fresh = false;
  EXPECT_EQ(rig.loop.step(period_s * cycle++).mode, GuardMode::kHolding);
  rig.pose.fresh = true;
  const CycleRecord& back = rig.loop.step(period_s * cycle++);
  EXPECT_EQ(back.mode, GuardMode::kActive);
  // the attitude integral sees the real gap (two periods), not one
  EXPECT_NEAR(back.controller_dt_s, 2 * period_s, test::kCycleGridTimeTol_s);
  EXPECT_EQ(rig.loop.counters().disarmed_cycles, 0u);
}

TEST(ControlLoop, NonFiniteStateCountsAsMissing) {
  class NanPose final : public StateSource {
   public:
    bool read(controller::State& state) override {
      state.p_WB_W.x() = std::nan("");
      return true;
    }
    const char* name() const override { return "nan pose"; }
  } pose;
  controller::Controller controller;
  ConstantReference reference(hoverReference());
  ControlLoop loop(controller, pose, reference);
  loop.setLog([](const std::string&) {});
  const CycleRecord& record = loop.step(0.0);
  EXPECT_FALSE(record.state_fresh);
  EXPECT_FALSE(record.controller_ran);
  EXPECT_EQ(loop.counters().invalid_states, 1u);
  EXPECT_TRUE(allRotorsNan(record.command));  // nothing valid was ever computed
}

TEST(ControlLoop, WallClockRunHoldsThenDisarmsWhenTheStateStops) {
  ControlLoopParams params;
  LoopRig rig(params);
  // the pose answers for the first half of a 1 s run
  constexpr double kRun_s = 1.0;
  rig.pose.answer_reads = static_cast<long>(0.5 * kRun_s * params.rate_Hz);
  const LoopReport report = rig.loop.run(kRun_s);
  const auto hold = static_cast<std::uint64_t>(params.guard.hold_cycles);
  EXPECT_EQ(report.counters.fresh_states, static_cast<std::uint64_t>(rig.pose.answer_reads));
  EXPECT_EQ(report.counters.held_cycles, hold);
  EXPECT_EQ(report.counters.disarmed_cycles,
            report.counters.cycles - report.counters.fresh_states - hold);
  EXPECT_EQ(report.final_mode, GuardMode::kDisarmed);
  EXPECT_TRUE(anyLineContains(report.events, "disarmed"));
  EXPECT_TRUE(allRotorsNan(rig.sink.commands.back()));
}

TEST(ControlLoop, RejectsNonPositiveRate) {
  controller::Controller controller;
  HoverPoseSource pose;
  ConstantReference reference(hoverReference());
  ControlLoopParams params;
  params.rate_Hz = 0.0;
  EXPECT_THROW(ControlLoop(controller, pose, reference, params), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::hw
