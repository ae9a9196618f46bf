// The runner end to end on a short push: determinism, contact physics, failure reporting; the
// verdict's sensor noise it derives from the scenario's estimator (verdict_noise.hpp), by hand:
// the impedance controller's F = K_x e + D_x de/dt applied to the estimate's noise.
#include "aerobull/scenarios/runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios {
namespace {

const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kData = std::string(AEROBULL_SOURCE_DIR) + "/test/scenarios/data";
const std::string kScenarios = std::string(AEROBULL_SOURCE_DIR) + "/scenarios";

RunOptions keepingSamples() {
  RunOptions options;
  options.keep_samples = true;
  return options;
}

TEST(Runner, SameSeedGivesByteIdenticalTimeseries) {
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  const RunResult a = runScenario(s, keepingSamples()), b = runScenario(s, keepingSamples());
  EXPECT_EQ(timeseriesCsv(a.record), timeseriesCsv(b.record));
  EXPECT_EQ(summaryJson(s, a.record, a.model_hash), summaryJson(s, b.record, b.model_hash));
  // and the seed matters: the estimator noise differs
  RunOptions other = keepingSamples();
  other.seed = 4;
  EXPECT_NE(timeseriesCsv(a.record), timeseriesCsv(runScenario(s, other).record));
}

TEST(Runner, KeepsNoSamplesUnlessAskedAndItsObserverSeesEachOnce) {
  // what `aerobull run` does: timeseries.csv written from the observer while the run goes
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  const std::string csv =
      testing::TempDir() + "runner_observer_" + std::to_string(getpid()) + "_timeseries.csv";
  RunOptions streamed;
  std::optional<TimeseriesWriter> writer(csv);
  streamed.observer = [&](const sim::Plant&, const Sample& sample, const std::string&) {
    writer->write(sample);
  };
  const RunResult a = runScenario(s, streamed);
  writer->finish();
  const RunResult b = runScenario(s, keepingSamples());
  EXPECT_TRUE(a.record.samples.empty());
  EXPECT_EQ(b.record.samples.size(), static_cast<std::size_t>(9.0 / 0.004));
  std::ifstream in(csv, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::remove(csv.c_str());
  EXPECT_EQ(text.str(), timeseriesCsv(b.record));
  EXPECT_EQ(summaryJson(s, a.record, a.model_hash), summaryJson(s, b.record, b.model_hash));
}

TEST(Runner, PushSettlesAtImpedanceForce) {
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  const RunResult r = runScenario(s, keepingSamples());
  ASSERT_EQ(r.record.phases.size(), 2u);
  const PhaseMetrics& push = r.record.phases[1];
  EXPECT_TRUE(push.stable) << push.verdict;
  EXPECT_DOUBLE_EQ(push.contact_fraction, 1.0);
  // static balance of the impedance: F = K_x delta_p = 22 x 0.6 = 13.2 N, less the EE
  // spring's share and whatever the contact point moved while the EE compressed
  EXPECT_NEAR(push.force_mean_N, 13.2, test::kImpedanceForceRelTol * 13.2);
  EXPECT_EQ(r.record.samples.size(), static_cast<std::size_t>(9.0 / 0.004));
}

TEST(Runner, FlipIsDetectedAndEndsTheRun) {
  Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  // an attitude loop with the wrong sign: the estimator noise seeds an error that grows
  // exponentially, so the vehicle turns over within a second or two
  s.controller.gains.KR_Nm.setConstant(-5.0);
  s.controller.gains.KI_Nm_per_rad.setZero();
  s.initial.position_W_m.z() = 3.0;
  s.phases[0].waypoint_W_m->z() = 3.0;
  const RunResult r = runScenario(s, keepingSamples());
  EXPECT_EQ(r.record.failure, Failure::kFlip) << failureName(r.record.failure);
  EXPECT_FALSE(r.record.phases[0].stable);
  EXPECT_EQ(r.record.phases[0].verdict, "flip");
  EXPECT_FALSE(r.record.phases[1].completed);
  EXPECT_LT(r.record.samples.size(), static_cast<std::size_t>(2.0 / 0.004));
}

TEST(Runner, StopFlagEndsTheRunAfterTheStepThatSawIt) {
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  // raised during step 600 (t = 2.4 s, the push phase), as a signal handler would
  std::atomic<bool> stop{false};
  std::size_t steps = 0;
  RunOptions options = keepingSamples();
  options.stop = &stop;
  options.observer = [&](const sim::Plant&, const Sample&, const std::string&) {
    if (++steps == 600) stop = true;
  };
  const RunResult r = runScenario(s, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.interrupted_phase, "push");
  EXPECT_EQ(r.record.samples.size(), 600u);
  EXPECT_EQ(steps, 600u);
  // the hover phase is complete, the interrupted push has no metrics
  ASSERT_EQ(r.record.phases.size(), 1u);
  EXPECT_EQ(r.record.phases[0].name, "hover");
  EXPECT_FALSE(runScenario(s).interrupted);
}

TEST(Runner, SummaryNamesThePlantItsOptionsStartedFrom) {
  const Scenario ideal = loadScenario(kData + "/short_push.yaml", kModels);  // base: ideal
  const Scenario shipped = loadScenario(kScenarios + "/case1.yaml", kModels);
  const RunRecord empty;
  EXPECT_NE(summaryJson(ideal, empty, "h").find("\"plant_base\": \"ideal\""), std::string::npos);
  EXPECT_NE(summaryJson(shipped, empty, "h").find("\"plant_base\": \"plant.yaml\""),
            std::string::npos);
}

TEST(VerdictNoise, IdealEstimatorCommandsTheImpedanceGainsTimesItsNoise) {
  // plant: {base: ideal}: 0.5 mm and 0.01 m/s of white noise, K_x 22 N/m, D_x 10 N s/m
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  const StabilityRule rule = stabilityRuleFor(s);
  EXPECT_NEAR(rule.force_noise_std_N, std::hypot(22.0 * 0.0005, 10.0 * 0.01), test::kClosedFormTol);
  EXPECT_NEAR(rule.attitude_noise_std_deg, 0.0017 * 180.0 / controller::kPi, test::kClosedFormTol);
}

TEST(VerdictNoise, ShippedMocapPathHasTheDifferencedNoiseAndNoiseOffChangesNothing) {
  // the shipped plant (models/plant.yaml): mocap at 120 Hz, velocity low-passed at 20 Hz
  Scenario s = loadScenario(kScenarios + "/case1.yaml", kModels);
  const double a = std::exp(-2.0 * controller::kPi * 20.0 / 120.0);
  const double sigma_v_m_s = 0.0005 * 120.0 * (1.0 - a) * std::sqrt(2.0 / (1.0 + a));
  const StabilityRule rule = stabilityRuleFor(s);
  EXPECT_NEAR(rule.force_noise_std_N, std::hypot(22.0 * 0.0005, 10.0 * sigma_v_m_s),
              test::kClosedFormTol);
  EXPECT_GT(
      rule.force_noise_std_N,
      4.0 * stabilityRuleFor(loadScenario(kData + "/short_push.yaml", kModels)).force_noise_std_N);
  // the sensors' noise, not the run's: a noise-free run is judged by the same rule
  s.plant.estimator_noise = false;
  EXPECT_EQ(stabilityRuleFor(s).force_noise_std_N, rule.force_noise_std_N);
  // and the rest of the rule is the caller's
  StabilityRule base;
  base.attitude_error_max_deg = 5.0;
  EXPECT_EQ(stabilityRuleFor(s, base).attitude_error_max_deg, 5.0);
}

}  // namespace
}  // namespace aerobull::scenarios
