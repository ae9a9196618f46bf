#include "aerobull/scenarios/analysis/oscillation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../../common/tolerances.hpp"
#include "signals.hpp"

namespace aerobull::scenarios::analysis {
namespace {

using testing::kDt_s;
using testing::kPi;
using testing::sinusoid;

// spacing of the zero-padded spectrum analyzeOscillation evaluates [Hz]: the peak bin is within
// half of it of the true peak and the parabolic refinement moves it by at most half a bin more
double paddedBin_Hz(int n, const OscillationOptions& o = {}) {
  const std::size_t count = static_cast<std::size_t>(n);
  const std::size_t target = std::max(
      count, std::min(count * static_cast<std::size_t>(o.zero_pad_factor), o.max_padded_samples));
  std::size_t m = 1;
  while (m < target) m *= 2;
  return 1.0 / (static_cast<double>(m) * kDt_s);
}

// standard deviation of the envelope growth rate [1/s] that noise of noise_std gives the fit:
// each peak's amplitude is a parabola vertex over M = 2h + 1 samples, whose value has variance
// noise^2 s4 / (s0 s4 - s2^2) (least squares, u = -h..h); ln a then errs by that / a(t); the
// slope of the pooled fit over maxima (t = k / f) and minima (t = (k + 1/2) / f) has variance
// sum (t - mean_g)^2 var_i / (sum (t - mean_g)^2)^2
double growthStd_per_s(int n, double amplitude, double frequency_Hz, double growth_per_s,
                       double noise_std, const OscillationOptions& o = {}) {
  const long h = std::lround(o.peak_fit_periods / (frequency_Hz * kDt_s));
  double s0 = 0, s2 = 0, s4 = 0;
  for (long u = -h; u <= h; ++u) {
    s0 += 1;
    s2 += double(u * u);
    s4 += double(u * u * u * u);
  }
  const double vertex_var = noise_std * noise_std * s4 / (s0 * s4 - s2 * s2);
  const double t_first = h * kDt_s, t_last = (n - 1 - h) * kDt_s;
  double num = 0, sxx = 0;
  for (double phase : {0.0, 0.5}) {
    std::vector<double> t;
    for (int k = 0;; ++k) {
      const double tk = (k + phase) / frequency_Hz;
      if (tk > t_last) break;
      if (tk >= t_first) t.push_back(tk);
    }
    double mean = 0;
    for (double tk : t) mean += tk / double(t.size());
    for (double tk : t) {
      const double a = amplitude * std::exp(growth_per_s * tk);
      num += (tk - mean) * (tk - mean) * vertex_var / (a * a);
      sxx += (tk - mean) * (tk - mean);
    }
  }
  return std::sqrt(num) / sxx;
}

TEST(AnalysisOscillation, DampedSinusoidGivesItsFrequencyAndDecayRate) {
  // m s^2 + ... with f_n = 1.5 Hz, zeta = 0.02: e^(-zeta w_n t) cos(w_d t), 2 N on 13 N, noise
  // 0.05 N (the force noise floor), 8 s; the last peaks are still 0.45 N, 9 x the noise
  const double f_n = 1.5, zeta = 0.02, amplitude = 2.0, noise = 0.05;
  const double w_n = 2 * kPi * f_n;
  const double f_d = f_n * std::sqrt(1 - zeta * zeta);
  const double growth = -zeta * w_n;
  const int n = 2000;
  const Oscillation o =
      analyzeOscillation(sinusoid(n, 13.0, amplitude, f_d, growth, noise, 7), kDt_s);
  ASSERT_TRUE(o.found) << o.reason;
  EXPECT_NEAR(o.frequency_Hz, f_d, paddedBin_Hz(n));
  const double tol = test::kSigmas * growthStd_per_s(n, amplitude, f_d, growth, noise);
  EXPECT_NEAR(o.envelope_growth_per_s, growth, tol);
  EXPECT_LT(tol, 0.1 * std::abs(growth));  // the check resolves the decay to 10 %
  EXPECT_GE(o.peaks, 20);                  // 12 periods, a maximum and a minimum in each
}

TEST(AnalysisOscillation, GrowingSinusoidGivesPositiveGrowth) {
  const double f = 2.5, growth = 0.15, amplitude = 0.5, noise = 0.05;
  const int n = 2000;
  const Oscillation o =
      analyzeOscillation(sinusoid(n, 0.0, amplitude, f, growth, noise, 11), kDt_s);
  ASSERT_TRUE(o.found) << o.reason;
  EXPECT_NEAR(o.frequency_Hz, f, paddedBin_Hz(n));
  EXPECT_GT(o.envelope_growth_per_s, 0.0);
  EXPECT_NEAR(o.envelope_growth_per_s, growth,
              test::kSigmas * growthStd_per_s(n, amplitude, f, growth, noise));
}

TEST(AnalysisOscillation, SustainedSinusoidAmplitudeAndRms) {
  // 1 N at 2 Hz over exactly 16 periods: the sampled cosine's mean is 0 and its least-squares
  // line has slope -6 / (n^2 - 1) per sample, at most 3 A / n over the window
  const double f = 2.0, amplitude = 1.0, noise = 0.05;
  const int n = 2000;
  std::vector<double> e;
  const Oscillation o =
      analyzeOscillation(sinusoid(n, 13.0, amplitude, f, 0.0, noise, 3, &e), kDt_s);
  ASSERT_TRUE(o.found) << o.reason;

  // the noise after its own line fit, computed here apart from the code under test
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd ev(n);
  for (int k = 0; k < n; ++k) {
    design(k, 0) = 1.0;
    design(k, 1) = k * kDt_s;
    ev[k] = e[static_cast<std::size_t>(k)];
  }
  const Eigen::VectorXd coef = design.colPivHouseholderQr().solve(ev);
  const Eigen::VectorXd e_detrended = ev - design * coef;
  const double e_max = e_detrended.cwiseAbs().maxCoeff();
  const double e_rms = std::sqrt(e_detrended.squaredNorm() / n);

  // half peak-to-peak and rms are 1-Lipschitz (sup and rms norm): the detrended signal is the
  // cosine, minus its line (<= 3 A / n), plus the detrended noise; sampling misses the crest by
  // at most A (1 - cos(w dt / 2)) <= A (w dt)^2 / 8
  const double w = 2 * kPi * f;
  const double line = 3 * amplitude / n;
  EXPECT_NEAR(o.amplitude, amplitude, e_max + line + amplitude * w * w * kDt_s * kDt_s / 8);
  EXPECT_NEAR(o.rms, amplitude / std::sqrt(2.0), e_rms + line);
  // the removed slope is the noise's plus the cosine's -6 A / ((n^2 - 1) dt), exactly
  EXPECT_NEAR(o.trend_per_s, coef[1] - 6 * amplitude / ((double(n) * n - 1) * kDt_s),
              test::kLineFitAgreementTol_per_s);
  EXPECT_NEAR(o.envelope_growth_per_s, 0.0,
              test::kSigmas * growthStd_per_s(n, amplitude, f, 0.0, noise));
}

TEST(AnalysisOscillation, ConstantAndRampHaveNoFrequency) {
  const std::vector<double> constant(1500, 13.0);
  const Oscillation c = analyzeOscillation(constant, kDt_s);
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.reason, "flat");
  EXPECT_TRUE(std::isnan(c.frequency_Hz));
  EXPECT_TRUE(std::isnan(c.envelope_growth_per_s));
  EXPECT_LT(c.amplitude, test::kFlatAmplitudeRelTol * 13.0);

  std::vector<double> ramp(1500);
  for (std::size_t k = 0; k < ramp.size(); ++k) ramp[k] = 2.0 + 0.5 * double(k) * kDt_s;
  const Oscillation r = analyzeOscillation(ramp, kDt_s);
  EXPECT_FALSE(r.found);
  EXPECT_NEAR(r.trend_per_s, 0.5, test::kRampSlopeTol_per_s);
}

TEST(AnalysisOscillation, WindowShorterThanTwoPeriodsHasNoFrequency) {
  // 1 Hz over 1.2 s: 1.2 periods, below the 2 the band starts at
  const Oscillation slow = analyzeOscillation(sinusoid(300, 0.0, 1.0, 1.0, 0.0, 0.0, 1), kDt_s);
  EXPECT_FALSE(slow.found);
  EXPECT_TRUE(std::isnan(slow.frequency_Hz));
  // the same 1.2 s with the search capped at 1 Hz: the band [2 / 1.2 s, 1 Hz] is empty
  OscillationOptions capped;
  capped.max_frequency_Hz = 1.0;
  const Oscillation empty =
      analyzeOscillation(sinusoid(300, 0.0, 1.0, 1.0, 0.0, 0.0, 1), kDt_s, capped);
  EXPECT_FALSE(empty.found);
  EXPECT_NE(empty.reason.find("window shorter"), std::string::npos) << empty.reason;
  // 3 periods of the same 1 Hz are enough
  EXPECT_TRUE(analyzeOscillation(sinusoid(750, 0.0, 1.0, 1.0, 0.0, 0.0, 1), kDt_s).found);
}

TEST(AnalysisOscillation, LongWindowsArePaddedLessAndStillFindTheirFrequency) {
  // 1200 s at 250 Hz (300,000 samples) of 0.7 Hz: padded 8x it would be 4 Mi samples; the cap
  // pads it to 2^20, whose bins are 3.8 mHz apart
  const double f = 0.7;
  const int n = 300000;
  OscillationOptions uncapped;
  uncapped.max_padded_samples = std::size_t{1} << 30;
  ASSERT_GT(paddedBin_Hz(n), 2.0 * paddedBin_Hz(n, uncapped));  // the cap binds here
  const Oscillation o = analyzeOscillation(sinusoid(n, 13.0, 0.5, f, 0.0, 0.05, 5), kDt_s);
  ASSERT_TRUE(o.found) << o.reason;
  EXPECT_NEAR(o.frequency_Hz, f, paddedBin_Hz(n));
  // a window of a few seconds is padded as before: the same figures, bit for bit
  const std::vector<double> short_x = sinusoid(2000, 13.0, 2.0, 1.5, -0.2, 0.05, 7);
  const Oscillation a = analyzeOscillation(short_x, kDt_s);
  const Oscillation b = analyzeOscillation(short_x, kDt_s, uncapped);
  EXPECT_EQ(a.frequency_Hz, b.frequency_Hz);
  EXPECT_EQ(a.envelope_growth_per_s, b.envelope_growth_per_s);
}

TEST(AnalysisOscillation, RejectsBadInput) {
  EXPECT_THROW(analyzeOscillation({}, kDt_s), std::invalid_argument);
  EXPECT_THROW(analyzeOscillation({1.0, std::numeric_limits<double>::quiet_NaN()}, kDt_s),
               std::invalid_argument);
  EXPECT_THROW(analyzeOscillation({1.0, 2.0}, 0.0), std::invalid_argument);
  OscillationOptions bad;
  bad.min_peaks = 1;
  EXPECT_THROW(analyzeOscillation({1.0, 2.0}, kDt_s, bad), std::invalid_argument);
  OscillationOptions no_bins;
  no_bins.max_padded_samples = 0;
  EXPECT_THROW(analyzeOscillation({1.0, 2.0}, kDt_s, no_bins), std::invalid_argument);
  EXPECT_THROW(detrend({}, kDt_s), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::analysis
