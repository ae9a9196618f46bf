#include "aerobull/scenarios/metrics.hpp"
#include "aerobull/controller/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aerobull::scenarios {
namespace {

Scenario pushScenario() {
  Scenario s;
  Phase p;
  p.name = "push";
  p.duration_s = 10.0;
  p.settle_s = 4.0;
  p.delta_p_m = 0.6;
  s.phases.push_back(p);
  return s;
}

std::vector<Sample> samples(double amplitude_N, bool contact) {
  std::vector<Sample> v;
  for (int k = 0; k < 2500; ++k) {
    Sample s;
    s.time_s = k * 0.004;
    s.force_N = 13.0 + amplitude_N * std::sin(2 * controller::kPi * 2.0 * s.time_s);
    s.contact = contact;
    s.rotor_ratio = {0.4, 0.4, 0.7, 0.7, 0.7, 0.4, 0.4, 0.7};
    v.push_back(s);
  }
  return v;
}

TEST(Metrics, SteadyPushIsStableWithItsStatistics) {
  const auto m =
      computePhaseMetrics(pushScenario(), 0, samples(0.2, true), 0.0, Failure::kNone, true);
  EXPECT_NEAR(m.force_mean_N, 13.0, 0.01);
  EXPECT_NEAR(m.force_std_N, 0.2 / std::sqrt(2.0), 0.01);  // std of a sine is A / sqrt 2
  EXPECT_NEAR(m.omega_ratio_max_back, 0.7, 1e-12);
  EXPECT_NEAR(m.omega_ratio_max_front, 0.4, 1e-12);
  EXPECT_EQ(m.samples, 1500);  // 6 s after the 4 s settle at 250 Hz
  EXPECT_TRUE(m.stable) << m.verdict;
}

TEST(Metrics, OscillationLostContactAndFailuresAreUnstable) {
  EXPECT_FALSE(
      computePhaseMetrics(pushScenario(), 0, samples(5.0, true), 0, Failure::kNone, true).stable);
  EXPECT_FALSE(
      computePhaseMetrics(pushScenario(), 0, samples(0.2, false), 0, Failure::kNone, true).stable);
  const auto f =
      computePhaseMetrics(pushScenario(), 0, samples(0.2, true), 0, Failure::kFlip, true);
  EXPECT_FALSE(f.stable);
  EXPECT_EQ(f.verdict, "flip");
}

}  // namespace
}  // namespace aerobull::scenarios
