#include "aerobull/scenarios/analysis/verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "aerobull/scenarios/analysis/oscillation.hpp"
#include "signals.hpp"

namespace aerobull::scenarios::analysis {
namespace {

using testing::kDt_s;
using testing::sinusoid;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Verdict verdictOf(const std::vector<double>& x) {
  const Oscillation o = analyzeOscillation(x, kDt_s);
  VerdictInputs in;
  in.amplitude = o.amplitude;
  in.envelope_growth_per_s = o.envelope_growth_per_s;
  return classify(in).verdict;
}

TEST(AnalysisVerdict, RuleOrderAndThresholds) {
  // default rule: noise threshold 6 x 0.05 = 0.3, decaying below -0.05 /s, unstable above 0.1 /s
  const auto v = [](bool failed, double amplitude, double growth, double attitude_deg) {
    return classify({failed, amplitude, growth, attitude_deg}).verdict;
  };
  EXPECT_EQ(v(true, 0.0, kNaN, 0.0), Verdict::kFailed);
  EXPECT_EQ(v(true, 5.0, 1.0, 30.0), Verdict::kFailed);  // a failure outranks everything
  EXPECT_EQ(v(false, 0.0, kNaN, 12.0), Verdict::kUnstable);
  EXPECT_EQ(v(false, 1.0, 0.2, 0.0), Verdict::kUnstable);
  EXPECT_EQ(v(false, 1.0, 0.05, 0.0), Verdict::kOscillating);
  EXPECT_EQ(v(false, 1.0, -0.04, 0.0), Verdict::kOscillating);
  EXPECT_EQ(v(false, 1.0, -0.06, 0.0), Verdict::kStable);
  EXPECT_EQ(v(false, 1.0, kNaN, 0.0), Verdict::kStable);  // a transient, not an oscillation
  EXPECT_EQ(v(false, 0.29, 0.5, 0.0), Verdict::kStable);  // growing noise-level peaks
  EXPECT_EQ(v(false, 0.31, 0.5, 0.0), Verdict::kUnstable);
  EXPECT_EQ(v(false, 0.29, 0.0, 9.9), Verdict::kStable);

  VerdictRule tighter;
  tighter.noise_std = 0.01;  // a quieter sensor moves the threshold to 0.06
  EXPECT_EQ(classify({false, 0.1, 0.0, 0.0}, tighter).verdict, Verdict::kOscillating);
  EXPECT_NE(classify({false, 1.0, 0.2, 0.0}).reason.find("envelope growth"), std::string::npos);
  EXPECT_STREQ(verdictName(Verdict::kOscillating), "oscillating");
  EXPECT_STREQ(verdictName(Verdict::kFailed), "failed");
}

TEST(AnalysisVerdict, SensorNoiseAloneIsStable) {
  // 0.05 N Gaussian noise on 13 N, 6 s at 250 Hz, several seeds: half peak-to-peak ~ 3.5-4 std,
  // under the 6 std threshold
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const std::vector<double> x = sinusoid(1500, 13.0, 0.0, 1.0, 0.0, 0.05, seed);
    const Oscillation o = analyzeOscillation(x, kDt_s);
    EXPECT_LT(o.amplitude, 0.3) << "seed " << seed;
    EXPECT_EQ(verdictOf(x), Verdict::kStable) << "seed " << seed;
  }
}

TEST(AnalysisVerdict, MeasuredSignalsGetTheirVerdict) {
  // 1 N sustained at 2 Hz: oscillating; growing at 0.3 /s: unstable; decaying at 0.5 /s: stable
  EXPECT_EQ(verdictOf(sinusoid(1500, 13.0, 1.0, 2.0, 0.0, 0.05, 2)), Verdict::kOscillating);
  EXPECT_EQ(verdictOf(sinusoid(1500, 13.0, 1.0, 2.0, 0.3, 0.05, 2)), Verdict::kUnstable);
  EXPECT_EQ(verdictOf(sinusoid(1500, 13.0, 1.0, 2.0, -0.5, 0.05, 2)), Verdict::kStable);
}

TEST(AnalysisVerdict, PhaseVerdictIsTheMostSevereSignalsEachAgainstItsOwnNoise) {
  // force noise 0.05 N (threshold 0.3 N), attitude noise 0.1 deg (threshold 0.6 deg)
  const auto phase = [](double force_amp, double pitch_amp, double pitch_growth, double yaw_amp,
                        double yaw_growth) {
    return classifyPhase(false, 0.0,
                         {{"force", 0.05, force_amp, 0.0},
                          {"pitch", 0.1, pitch_amp, pitch_growth},
                          {"yaw", 0.1, yaw_amp, yaw_growth}});
  };
  EXPECT_EQ(phase(0.2, 0.5, 0.0, 0.5, 0.0).verdict, Verdict::kStable);  // 0.5 deg: noise level
  const VerdictResult pitch = phase(0.2, 0.8, 0.0, 0.5, 0.0);
  EXPECT_EQ(pitch.verdict, Verdict::kOscillating);
  EXPECT_EQ(pitch.reason.rfind("pitch: amplitude 0.8 > 0.6", 0), 0u) << pitch.reason;
  const VerdictResult yaw = phase(0.5, 0.8, 0.0, 0.8, 0.2);  // yaw grows: outranks the others
  EXPECT_EQ(yaw.verdict, Verdict::kUnstable);
  EXPECT_EQ(yaw.reason.rfind("yaw: envelope growth", 0), 0u) << yaw.reason;
  const VerdictResult tie = phase(0.5, 0.8, 0.0, 0.5, 0.0);  // a tie names the first signal
  EXPECT_EQ(tie.reason.rfind("force: ", 0), 0u) << tie.reason;
  // the failure and the attitude error are the phase's, not a signal's
  EXPECT_EQ(classifyPhase(true, 0.0, {{"force", 0.05, 0.0, kNaN}}).reason, "failure");
  EXPECT_EQ(classifyPhase(false, 12.0, {{"force", 0.05, 0.0, kNaN}}).verdict, Verdict::kUnstable);
  EXPECT_THROW(classifyPhase(false, 0.0, {}), std::invalid_argument);
}

TEST(AnalysisVerdict, RejectsNaNFiguresAndBadThresholds) {
  EXPECT_THROW(classify({false, kNaN, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(classify({false, 0.0, 0.0, kNaN}), std::invalid_argument);
  VerdictRule bad;
  bad.noise_std = -1.0;
  EXPECT_THROW(classify({}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::analysis
