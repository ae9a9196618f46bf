#include "aerobull/scenarios/metrics.hpp"
#include "aerobull/controller/angles.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "../common/tolerances.hpp"
#include "aerobull/scenarios/outputs.hpp"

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
  EXPECT_NEAR(m.force_mean_N, 13.0, test::kPhaseForceFigureTol_N);
  // std of a sine is A / sqrt 2
  EXPECT_NEAR(m.force_std_N, 0.2 / std::sqrt(2.0), test::kPhaseForceFigureTol_N);
  EXPECT_NEAR(m.omega_ratio_max_back, 0.7, test::kPickedValueTol);
  EXPECT_NEAR(m.omega_ratio_max_front, 0.4, test::kPickedValueTol);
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

// --- the figures over both windows and the four-valued verdict -----------------------------

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.004;       // 250 Hz, as the runner
constexpr double kSettle = 4.0;     // pushScenario()'s settle_s
constexpr double kNoiseStd = 0.05;  // kForceNoiseStdIdealPlantN
constexpr double kFreqTolHz = test::kFreqTol_Hz;
constexpr double kNoisePeakExcessMax = test::kNoisePeakExcessSigmas * kNoiseStd;
constexpr double kGrowthTolPerS = test::kGrowthTol_per_s;

// 10 s of phase 0 with force(t), deterministic Gaussian noise of kNoiseStd when `noisy`
std::vector<Sample> phaseSamples(const std::function<double(double)>& force, bool noisy) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, kNoiseStd);
  std::vector<Sample> v = samples(0.0, true);
  for (Sample& s : v) s.force_N = force(s.time_s) + (noisy ? noise(rng) : 0.0);
  return v;
}

PhaseMetrics metricsOf(const std::vector<Sample>& v, Failure failure = Failure::kNone,
                       bool completed = true) {
  return computePhaseMetrics(pushScenario(), 0, v, 0.0, failure, completed);
}

TEST(PhaseOscillation, SustainedSineIsOscillatingWithItsFrequencyAmplitudeAndFlatEnvelope) {
  const double f_Hz = 2.0, a_N = 0.5;
  const auto m = metricsOf(
      phaseSamples([&](double t) { return 13.0 + a_N * std::sin(2 * kPi * f_Hz * t); }, true));
  EXPECT_NEAR(m.settled.force.freq_Hz, f_Hz, kFreqTolHz);
  // half p-p includes the noise at the crest and the trough: at most ~sqrt(2 ln N) = 3.8 std
  EXPECT_GT(m.settled.force.amplitude, a_N);
  EXPECT_LT(m.settled.force.amplitude, a_N + kNoisePeakExcessMax);
  EXPECT_NEAR(m.settled.force.envelope_growth_per_s, 0.0, kGrowthTolPerS);
  EXPECT_EQ(m.oscillation_verdict, "oscillating") << m.oscillation_verdict_reason;
  EXPECT_TRUE(m.stable) << "the original verdict (std 0.35 N < 1 N) is unchanged: " << m.verdict;
  EXPECT_NEAR(m.settled.force_p99_N, 13.0 + a_N, kNoisePeakExcessMax);
}

TEST(PhaseOscillation, GrowingSineIsUnstableWithItsGrowthRate) {
  const double sigma = 0.3;  // [1/s], doubling in 2.3 s
  const auto m = metricsOf(phaseSamples(
      [&](double t) {
        return 13.0 + 0.3 * std::exp(sigma * (t - kSettle)) * std::sin(2 * kPi * 2.0 * t);
      },
      true));
  EXPECT_NEAR(m.settled.force.freq_Hz, 2.0, test::kGrowingSineFreqTol_Hz);
  EXPECT_NEAR(m.settled.force.envelope_growth_per_s, sigma, kGrowthTolPerS);
  EXPECT_EQ(m.oscillation_verdict, "unstable") << m.oscillation_verdict_reason;
}

TEST(PhaseOscillation, FlatNoisyForceIsStable) {
  const auto m = metricsOf(phaseSamples([](double) { return 13.0; }, true));
  EXPECT_LT(m.settled.force.amplitude, 6 * kNoiseStd);
  EXPECT_EQ(m.oscillation_verdict, "stable") << m.oscillation_verdict_reason;
  EXPECT_NEAR(m.settled.force_mean_N, m.force_mean_N, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.force_std_N, m.force_std_N, test::kBuiltSampleStatTol);
  EXPECT_EQ(m.settled.samples, m.samples);
}

TEST(PhaseOscillation, PitchAndYawOscillationsEnterTheVerdictAgainstTheAttitudeNoise) {
  // flat force; the attitude threshold is 6 x 0.1 deg (kAttitudeNoiseStdDeg)
  const double threshold_deg = 6 * kAttitudeNoiseStdDeg;
  const auto with = [](std::size_t axis, double amplitude_deg, double growth_per_s) {
    auto v = phaseSamples([](double) { return 13.0; }, true);
    for (Sample& s : v) {
      s.attitude_deg[axis] = amplitude_deg * std::exp(growth_per_s * (s.time_s - kSettle)) *
                             std::sin(2 * kPi * 0.8 * s.time_s);
    }
    return metricsOf(v);
  };
  const PhaseMetrics pitch = with(1, 1.0, 0.0);  // sustained 1 deg at 0.8 Hz
  EXPECT_NEAR(pitch.settled.pitch.freq_Hz, 0.8, kFreqTolHz);
  EXPECT_EQ(pitch.oscillation_verdict, "oscillating") << pitch.oscillation_verdict_reason;
  EXPECT_EQ(pitch.oscillation_verdict_reason.rfind("pitch: ", 0), 0u)
      << pitch.oscillation_verdict_reason;
  const PhaseMetrics yaw = with(2, 1.0, 0.3);  // growing at 0.3 /s
  EXPECT_NEAR(yaw.settled.yaw.envelope_growth_per_s, 0.3, kGrowthTolPerS);
  EXPECT_EQ(yaw.oscillation_verdict, "unstable") << yaw.oscillation_verdict_reason;
  EXPECT_EQ(yaw.oscillation_verdict_reason.rfind("yaw: ", 0), 0u) << yaw.oscillation_verdict_reason;
  // at 0.8 of the threshold, sustained: noise-level attitude motion, stable
  const PhaseMetrics small = with(1, 0.8 * threshold_deg, 0.0);
  EXPECT_EQ(small.oscillation_verdict, "stable") << small.oscillation_verdict_reason;
  // yaw held across +-180 deg is unwrapped, not a 360 deg swing
  auto v = phaseSamples([](double) { return 13.0; }, false);
  for (std::size_t k = 0; k < v.size(); ++k) v[k].attitude_deg[2] = k % 2 ? 179.95 : -179.95;
  const PhaseMetrics wrapped = metricsOf(v);
  EXPECT_LT(wrapped.settled.yaw.amplitude, threshold_deg);
  EXPECT_EQ(wrapped.oscillation_verdict, "stable") << wrapped.oscillation_verdict_reason;
}

TEST(PhaseOscillation, FailureAndUnreachedPhaseAreFailed) {
  const auto v = phaseSamples([](double) { return 13.0; }, true);
  EXPECT_EQ(metricsOf(v, Failure::kCrash).oscillation_verdict, "failed");
  const auto unreached = metricsOf({}, Failure::kNone, false);
  EXPECT_EQ(unreached.oscillation_verdict, "failed");
  EXPECT_EQ(unreached.oscillation_verdict_reason, "not reached");
  EXPECT_TRUE(std::isnan(unreached.settled.force_p99_N));
}

TEST(PhaseOscillation, AttitudeErrorPerAxisWrapsYaw) {
  auto v = phaseSamples([](double) { return 13.0; }, false);
  for (Sample& s : v) {
    s.attitude_deg = {1.0, -2.0, 179.0};
    s.attitude_ref_deg = {-2.0, -1.5, -179.0};  // yaw across +-180: 2 deg, not 358
  }
  v[2250].attitude_deg[0] = 4.0;  // t = 9 s, in the settled window: roll error 6
  const auto m = metricsOf(v);
  EXPECT_NEAR(m.settled.attitude_error_max_axis_deg[0], 6.0, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.attitude_error_max_axis_deg[1], 0.5, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.attitude_error_max_axis_deg[2], 2.0, test::kBuiltSampleStatTol);
}

TEST(PhaseOscillation, StartTransientShowsInTheWholePhaseOnly) {
  auto v = phaseSamples([](double t) { return t < 1.0 ? 13.0 + 10.0 * (1.0 - t) : 13.0; }, false);
  for (Sample& s : v)
    if (s.time_s < 1.0) s.rotor_ratio[2] = 0.95;  // a back rotor peaks during the transient
  const auto m = metricsOf(v);
  EXPECT_NEAR(m.whole_phase.force_max_N, 23.0, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.force_max_N, 13.0, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.whole_phase.force_min_N, 13.0, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.whole_phase.omega_ratio_max_back, 0.95, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.omega_ratio_max_back, 0.7, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.omega_ratio_p99_back, 0.7, test::kBuiltSampleStatTol);
  EXPECT_NEAR(m.settled.omega_ratio_p99_front, 0.4, test::kBuiltSampleStatTol);
  EXPECT_GT(m.whole_phase.force_p99_N, m.settled.force_p99_N);
  EXPECT_EQ(m.whole_phase.samples, 2500);
  EXPECT_EQ(m.settled.samples, 1500);
}

TEST(PhaseOscillation, SummaryJsonCarriesTheNewFieldsWithNullForUnmeasured) {
  Scenario sc = pushScenario();
  RunRecord record;
  record.samples = phaseSamples([](double) { return 13.0; }, false);  // flat: no frequency
  record.phases.push_back(metricsOf(record.samples));
  const auto j = nlohmann::json::parse(summaryJson(sc, record, "hash"));
  const auto& p = j.at("phases").at(0);
  for (const char* key :
       {"force_min_N", "force_p99_N", "omega_ratio_p99_back", "omega_ratio_p99_front",
        "attitude_error_max_roll_deg", "attitude_error_max_pitch_deg", "attitude_error_max_yaw_deg",
        "force_oscillation_freq_Hz", "force_oscillation_amplitude_N", "force_envelope_growth_per_s",
        "pitch_oscillation_freq_Hz", "pitch_oscillation_amplitude_deg",
        "pitch_envelope_growth_per_s", "yaw_oscillation_freq_Hz", "yaw_oscillation_amplitude_deg",
        "yaw_envelope_growth_per_s", "oscillation_verdict", "oscillation_verdict_reason",
        "whole_phase"})
    EXPECT_TRUE(p.contains(key)) << key;
  EXPECT_TRUE(p.at("force_oscillation_freq_Hz").is_null());
  EXPECT_TRUE(p.at("force_envelope_growth_per_s").is_null());
  EXPECT_EQ(p.at("oscillation_verdict"), "stable");
  EXPECT_EQ(p.at("whole_phase").at("samples"), 2500);
  EXPECT_DOUBLE_EQ(p.at("whole_phase").at("force_p99_N").get<double>(), 13.0);
}

}  // namespace
}  // namespace aerobull::scenarios
