// ClosedLoop against runScenario (the same samples, bit for bit) and its snapshots (restore,
// and the run continues bit for bit; branch, and it does not).
#include "aerobull/scenarios/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios {
namespace {

const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kData = std::string(AEROBULL_SOURCE_DIR) + "/test/scenarios/data";

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
bool sameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!sameBits(a[i], b[i])) return false;
  }
  return true;
}

/// Every field of two samples, doubles compared by their bits.
bool sameBits(const Sample& a, const Sample& b) {
  return sameBits(a.time_s, b.time_s) && a.phase == b.phase &&
         sameBits(a.position_m, b.position_m) && sameBits(a.attitude_deg, b.attitude_deg) &&
         sameBits(a.attitude_ref_deg, b.attitude_ref_deg) &&
         sameBits(a.attitude_error_deg, b.attitude_error_deg) && sameBits(a.plate_m, b.plate_m) &&
         sameBits(a.plate_ref_m, b.plate_ref_m) && sameBits(a.tilt_deg, b.tilt_deg) &&
         sameBits(a.tilt_ref_deg, b.tilt_ref_deg) && sameBits(a.delta_p_m, b.delta_p_m) &&
         sameBits(a.force_N, b.force_N) && sameBits(a.friction_N, b.friction_N) &&
         a.contact == b.contact && sameBits(a.rotor_ratio, b.rotor_ratio) &&
         a.saturated == b.saturated;
}

void expectSameSeries(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(sameBits(a[i], b[i])) << "sample " << i << " at t = " << a[i].time_s;
  }
}

TEST(ClosedLoop, GivesTheRunnersSamplesBitForBit) {
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  RunOptions keep;
  keep.keep_samples = true;
  const RunResult run = runScenario(s, keep);
  ClosedLoop loop(s);
  std::vector<Sample> samples;
  while (std::optional<Sample> sample = loop.step()) samples.push_back(*sample);
  EXPECT_TRUE(loop.ended());
  expectSameSeries(run.record.samples, samples);
}

TEST(ClosedLoop, RestoredSnapshotContinuesBitForBit) {
  // T = 3 s is in the push, after the contact latched (noise, latency, motor lag all on)
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(3.0));
  const ClosedLoopSnapshot at_T = loop.snapshot();
  const double t_s = loop.time_s();
  std::vector<Sample> first, second;
  ASSERT_TRUE(loop.runUntil(5.0, &first));
  loop.restore(at_T);
  EXPECT_EQ(loop.time_s(), t_s);
  ASSERT_TRUE(loop.runUntil(5.0, &second));
  ASSERT_FALSE(first.empty());
  ASSERT_TRUE(first.front().contact);
  expectSameSeries(first, second);

  // a copy of the snapshot is as good as the snapshot
  const ClosedLoopSnapshot copy = at_T;
  std::vector<Sample> third;
  loop.restore(copy);
  ASSERT_TRUE(loop.runUntil(5.0, &third));
  expectSameSeries(first, third);
}

TEST(ClosedLoop, RestoredSnapshotContinuesBitForBitWithEveryFidelityOption) {
  // the state the fidelity options add: stick-slip (it writes the pair friction into mjModel
  // before each physics step), the tilt drive's torque law, the mocap sample-and-hold and filter,
  // the thrust-loss factors and the battery's speed limit
  Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  s.plant.stick_slip = true;
  s.plant.tilt_drive = true;
  s.plant.mocap_velocity = true;
  s.plant.coaxial_lower_thrust_ratio = 0.8;
  s.plant.plate_inflow_loss = 0.5;
  s.plant.plate_width_m = 0.45;
  s.plant.battery_resistance_Ohm = 0.04;
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(3.0));
  const ClosedLoopSnapshot at_T = loop.snapshot();
  std::vector<Sample> first, second;
  ASSERT_TRUE(loop.runUntil(5.0, &first));
  loop.restore(at_T);
  ASSERT_TRUE(loop.runUntil(5.0, &second));
  expectSameSeries(first, second);
}

TEST(ClosedLoop, BranchesFromASnapshot) {
  // "what if delta_p were 1.0 from here": the branch pushes harder than the original
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(4.0));
  const ClosedLoopSnapshot at_T = loop.snapshot();
  std::vector<Sample> original, branch;
  ASSERT_TRUE(loop.runUntil(8.0, &original));
  loop.restore(at_T);
  loop.scenario().phases[1].delta_p_m = 1.0;
  ASSERT_TRUE(loop.runUntil(8.0, &branch));
  ASSERT_EQ(original.size(), branch.size());
  // the setpoint moved 0.4 m further in: K_x 0.4 = 8.8 N more force once settled (at least
  // half of it after 4 s of the 1.6 rad/s x loop)
  EXPECT_GT(branch.back().force_N, original.back().force_N + 4.4);
}

TEST(ClosedLoop, RefusesASnapshotOfAnotherPlant) {
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  ClosedLoop a(s), b(s);
  EXPECT_THROW(b.restore(a.snapshot()), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios
