#include "aerobull/scenarios/analysis/modal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "../../common/tolerances.hpp"
#include "mass_spring.hpp"
#include "signals.hpp"

namespace aerobull::scenarios::analysis {
namespace {

using namespace testing;
using test::kPoleRelTol;
using test::kShareTol;

const std::vector<std::string> kNames = {"x", "vx"};

// relative distance |a - b| / |b|
double rel(std::complex<double> a, std::complex<double> b) { return std::abs(a - b) / std::abs(b); }
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(AnalysisModal, UnderdampedXAxisGivesTheClosedFormPair) {
  // K = 22 N/m, D = 10 N s/m, m = 3.12 kg: D^2 < 4 m K, one conjugate pair
  const auto modes =
      modalAnalysis(discreteMap(kKx_N_m, kDx_Ns_m), kPeriod_s, kNames, Eigen::Vector2d(1.0, 1.0));
  ASSERT_EQ(modes.size(), 1u);
  const Mode& m = modes[0];
  const std::complex<double> s = pole(kKx_N_m, kDx_Ns_m, true);  // the Im > 0 root
  EXPECT_TRUE(m.pair);
  EXPECT_FALSE(m.nyquist);
  EXPECT_LT(rel(m.s_per_s(), s), kPoleRelTol) << m.s_per_s() << " vs " << s;
  const double w_n = std::sqrt(kKx_N_m / kMass_kg);
  const double zeta = kDx_Ns_m / (2.0 * std::sqrt(kMass_kg * kKx_N_m));
  EXPECT_LT(rel(m.damping_ratio, zeta), kPoleRelTol);
  EXPECT_LT(rel(m.frequency_Hz, w_n * std::sqrt(1 - zeta * zeta) / (2 * kPi)), kPoleRelTol);
  EXPECT_LT(rel(m.time_constant_s, 2.0 * kMass_kg / kDx_Ns_m), kPoleRelTol);
  EXPECT_LT(rel(m.growth_rate_per_s, -kDx_Ns_m / (2.0 * kMass_kg)), kPoleRelTol);
}

TEST(AnalysisModal, OverdampedZAxisGivesTwoRealPolesAndNamesTheirStates) {
  // K = 80, D = 45: D^2 > 4 m K, two real poles; both have damping ratio 1, the slower first.
  // An eigenvector of A_c (shared by exp(A_c T)) is [1, s]; scaled by typical magnitudes
  // 0.1 m and 1 m/s it is [10, s], so x's share is 100 / (100 + s^2)
  const Eigen::Vector2d typical(0.1, 1.0);
  const auto modes = modalAnalysis(discreteMap(kKz_N_m, kDz_Ns_m), kPeriod_s, kNames, typical);
  ASSERT_EQ(modes.size(), 2u);
  const double s_slow = pole(kKz_N_m, kDz_Ns_m, true).real();   // -2.08 /s
  const double s_fast = pole(kKz_N_m, kDz_Ns_m, false).real();  // -12.3 /s
  EXPECT_LT(rel(modes[0].growth_rate_per_s, s_slow), kPoleRelTol);
  EXPECT_LT(rel(modes[1].growth_rate_per_s, s_fast), kPoleRelTol);
  for (const Mode& m : modes) {
    EXPECT_FALSE(m.pair);
    EXPECT_NEAR(m.damping_ratio, 1.0, kPoleRelTol);
    EXPECT_NEAR(m.frequency_Hz, 0.0, kPoleRelTol);
    ASSERT_EQ(m.dominant.size(), 2u);
  }
  const auto x_share = [](double s) { return 100.0 / (100.0 + s * s); };
  EXPECT_EQ(modes[0].dominant[0].name, "x");  // 100 / (100 + 4.3) = 0.96
  EXPECT_NEAR(modes[0].dominant[0].share, x_share(s_slow), kShareTol);
  EXPECT_EQ(modes[1].dominant[0].name, "vx");  // 152 / (100 + 152) = 0.60
  EXPECT_NEAR(modes[1].dominant[0].share, 1.0 - x_share(s_fast), kShareTol);
  EXPECT_NEAR(modes[1].dominant[0].share + modes[1].dominant[1].share, 1.0, kShareTol);

  // with typical magnitudes 1 m and 0.1 m/s the velocity weighs 100 times more
  const auto swapped =
      modalAnalysis(discreteMap(kKz_N_m, kDz_Ns_m), kPeriod_s, kNames, Eigen::Vector2d(1, 0.1));
  EXPECT_EQ(swapped[0].dominant[0].name, "vx");
}

TEST(AnalysisModal, NegativeDampingGivesTheClosedFormGrowth) {
  // D = -10 N s/m: the pair moves to the right half plane, growth D / (2 m) = +1.60 /s
  const double D = -kDx_Ns_m;
  const Eigen::MatrixXd A = discreteMap(kKx_N_m, D);
  // with a stable z-like block beside it, the unstable mode must sort first
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(4, 4);
  block.topLeftCorner(2, 2) = discreteMap(kKz_N_m, kDz_Ns_m);
  block.bottomRightCorner(2, 2) = A;
  const auto modes =
      modalAnalysis(block, kPeriod_s, {"z", "vz", "x", "vx"}, Eigen::Vector4d(0.1, 1, 0.1, 1));
  ASSERT_EQ(modes.size(), 3u);
  const Mode& m = modes[0];
  EXPECT_TRUE(m.pair);
  EXPECT_LT(m.damping_ratio, 0.0);
  EXPECT_GT(m.growth_rate_per_s, 0.0);
  EXPECT_LT(rel(m.growth_rate_per_s, -D / (2.0 * kMass_kg)), kPoleRelTol);
  EXPECT_LT(rel(m.s_per_s(), pole(kKx_N_m, D, true)), kPoleRelTol);
  EXPECT_LT(m.time_constant_s, 0.0);
  // the mode lives in the x block only
  ASSERT_EQ(m.dominant.size(), 3u);
  EXPECT_TRUE(m.dominant[0].name == "x" || m.dominant[0].name == "vx");
  EXPECT_TRUE(m.dominant[1].name == "x" || m.dominant[1].name == "vx");
  EXPECT_NEAR(m.dominant[2].share, 0.0, kShareTol);
}

TEST(AnalysisModal, NyquistDeadbeatAndIntegratorModes) {
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  // z = -0.5: flips every period, s = (ln 0.5 + i pi) / T
  const Mode flip = modalAnalysis(Eigen::MatrixXd::Constant(1, 1, -0.5), kPeriod_s, {"a"}, one)[0];
  EXPECT_TRUE(flip.nyquist);
  EXPECT_FALSE(flip.pair);
  EXPECT_LT(rel(flip.frequency_Hz, 0.5 / kPeriod_s), kPoleRelTol);
  EXPECT_LT(rel(flip.growth_rate_per_s, std::log(0.5) / kPeriod_s), kPoleRelTol);
  // z = 0: gone in one period
  const Mode dead = modalAnalysis(Eigen::MatrixXd::Zero(1, 1), kPeriod_s, {"a"}, one)[0];
  EXPECT_TRUE(dead.deadbeat);
  EXPECT_EQ(dead.growth_rate_per_s, -std::numeric_limits<double>::infinity());
  EXPECT_NEAR(dead.damping_ratio, 1.0, kPoleRelTol);
  // z = 1: an integrator, neither growing nor decaying
  const Mode hold = modalAnalysis(Eigen::MatrixXd::Ones(1, 1), kPeriod_s, {"a"}, one)[0];
  EXPECT_NEAR(hold.growth_rate_per_s, 0.0, kPoleRelTol);
  EXPECT_NEAR(hold.damping_ratio, 0.0, kPoleRelTol);
  EXPECT_TRUE(std::isinf(hold.time_constant_s));
}

TEST(AnalysisModal, TableNamesEveryMode) {
  const auto modes =
      modalAnalysis(discreteMap(kKz_N_m, kDz_Ns_m), kPeriod_s, kNames, Eigen::Vector2d(0.1, 1.0));
  const std::string table = formatModeTable(modes);
  EXPECT_NE(table.find("| damping ratio |"), std::string::npos) << table;
  EXPECT_NE(table.find("x 0.96"), std::string::npos) << table;
  EXPECT_NE(table.find("vx 0.6"), std::string::npos) << table;
  int rows = 0;
  for (char c : table) rows += c == '\n';
  EXPECT_EQ(rows, 2 + 2);  // header, rule, two modes
}

TEST(AnalysisModal, RejectsBadInput) {
  const Eigen::Vector2d one(1, 1);
  EXPECT_THROW(modalAnalysis(Eigen::MatrixXd(2, 3), kPeriod_s, kNames, one), std::invalid_argument);
  EXPECT_THROW(modalAnalysis(Eigen::Matrix2d::Identity(), 0.0, kNames, one), std::invalid_argument);
  EXPECT_THROW(modalAnalysis(Eigen::Matrix2d::Identity(), kPeriod_s, {"x"}, one),
               std::invalid_argument);
  EXPECT_THROW(modalAnalysis(Eigen::Matrix2d::Identity(), kPeriod_s, kNames, Eigen::Vector2d(1, 0)),
               std::invalid_argument);
  Eigen::Matrix2d nan = Eigen::Matrix2d::Identity();
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(modalAnalysis(nan, kPeriod_s, kNames, one), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::analysis
