// Residual and trend arithmetic against hand-computed cases.
#include "aerobull/scenarios/calibration/residuals.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../common/tolerances.hpp"

namespace aerobull::scenarios::calibration {
namespace {

using test::calibration::kArithmeticTol;
using test::calibration::kCostTol;

PhaseMetrics phase(const std::string& name, double delta_p, double force, double front) {
  PhaseMetrics p;
  p.name = name;
  p.push = true;
  p.delta_p_m = delta_p;
  p.force_mean_N = force;
  p.omega_ratio_max_front = front;
  p.samples = 100;
  return p;
}

const std::vector<PhaseMetrics> kPhases = {phase("push_0.8", 0.8, 17.3, 0.59),
                                           phase("push_1.0", 1.0, 21.7, 0.585),
                                           phase("push_1.2", 1.2, 26.0, 0.57)};

Target trend(int sign, double scale) {
  Target t;
  t.kind = TargetKind::kTrend;
  t.phases = {"push_0.8", "push_1.0", "push_1.2"};
  t.metric = "omega_ratio_max_front";
  t.trend_sign = sign;
  t.scale = scale;
  return t;
}

TEST(Residuals, SlopeOfThreePoints) {
  // mean x 1.0, mean y 0.581667; sum dx dy = -0.2 x 0.008333 + 0.2 x -0.011667 = -0.004;
  // sum dx^2 = 0.08; slope -0.05 per m
  EXPECT_NEAR(leastSquaresSlope({0.8, 1.0, 1.2}, {0.59, 0.585, 0.57}), -0.05, kArithmeticTol);
  EXPECT_NEAR(leastSquaresSlope({0.0, 2.0}, {1.0, 0.0}), -0.5, kArithmeticTol);
  EXPECT_TRUE(std::isnan(leastSquaresSlope({1.0}, {1.0})));
  EXPECT_TRUE(std::isnan(leastSquaresSlope({1.0, 1.0}, {1.0, 2.0}))) << "same x: no slope";
  EXPECT_TRUE(std::isnan(leastSquaresSlope({1.0, 2.0}, {1.0, std::nan("")})));
}

TEST(Residuals, ValueResidualIsTheScaledMiss) {
  EXPECT_NEAR(valueResidual(17.3, 19.0, 1.0), -1.7, kArithmeticTol);
  EXPECT_NEAR(valueResidual(0.57, 0.62, 0.05), -1.0, kArithmeticTol);
  EXPECT_EQ(valueResidual(std::nan(""), 19.0, 1.0), kFailedResidual);
}

TEST(Residuals, TrendResidualIsZeroWithTheRightSign) {
  EXPECT_EQ(trendResidual(-0.05, -1, 0.01), 0.0) << "decreasing as asked";
  EXPECT_NEAR(trendResidual(-0.05, +1, 0.01), 5.0, kArithmeticTol) << "0.05 / 0.01";
  EXPECT_NEAR(trendResidual(0.02, -1, 0.01), 2.0, kArithmeticTol);
  EXPECT_EQ(trendResidual(0.0, +1, 0.01), 0.0) << "a flat trend is not against the sign";
  EXPECT_EQ(trendResidual(std::nan(""), +1, 0.01), kFailedResidual);
}

TEST(Residuals, TargetsOnPhaseMetrics) {
  Target force;
  force.phases = {"push_0.8"};
  force.metric = "force_mean_N";
  force.value = 19.0;
  const TargetOutcome f = evaluateTarget(force, kPhases, true);
  EXPECT_NEAR(f.model, 17.3, kArithmeticTol);
  EXPECT_NEAR(f.residual, -1.7, kArithmeticTol);

  const TargetOutcome up = evaluateTarget(trend(+1, 0.01), kPhases, true);
  EXPECT_NEAR(up.model, -0.05, kArithmeticTol);
  EXPECT_NEAR(up.residual, 5.0, kArithmeticTol);
  EXPECT_EQ(evaluateTarget(trend(-1, 0.01), kPhases, true).residual, 0.0);

  // cost: 1 x 1.7^2 + 2 x 5^2 + 0
  std::vector<Target> ts = {force, trend(+1, 0.01), trend(-1, 0.01)};
  ts[1].weight = 2.0;
  const std::vector<TargetOutcome> os = {f, up, evaluateTarget(ts[2], kPhases, true)};
  EXPECT_NEAR(totalCost(ts, os), 1.7 * 1.7 + 2.0 * 25.0, kCostTol);
}

TEST(Residuals, AFailedRunOrAMissingPhaseGivesThePenalty) {
  Target force;
  force.phases = {"push_0.8"};
  force.metric = "force_mean_N";
  force.value = 19.0;
  EXPECT_EQ(evaluateTarget(force, kPhases, false).residual, kFailedResidual);
  EXPECT_EQ(evaluateTarget(trend(-1, 0.01), kPhases, false).residual, kFailedResidual);
  force.phases = {"push_2.0"};
  EXPECT_EQ(evaluateTarget(force, kPhases, true).residual, kFailedResidual);
  std::vector<PhaseMetrics> unreached = kPhases;
  unreached[2].samples = 0;  // the run ended before this phase's window
  EXPECT_EQ(evaluateTarget(trend(-1, 0.01), unreached, true).residual, kFailedResidual);
  EXPECT_TRUE(std::isfinite(kFailedResidual * kFailedResidual)) << "finite for the optimizer";
}

TEST(Residuals, PitchAndYawErrorsAreTheSettledWindowsPerAxisMaxima) {
  PhaseMetrics p;
  p.attitude_error_max_deg = 9.0;
  p.settled.attitude_error_max_axis_deg = {1.0, 2.0, 3.0};  // roll, pitch, yaw
  EXPECT_EQ(findMetric("attitude_error_max_pitch_deg")->value(p), 2.0);
  EXPECT_EQ(findMetric("attitude_error_max_yaw_deg")->value(p), 3.0);
}

TEST(Residuals, OscillationAmplitudesAreTheSettledWindows) {
  PhaseMetrics p;
  p.whole_phase.force.amplitude = 9.0;  // the step transient: not what a fit asks about
  p.settled.force.amplitude = 0.4;
  p.settled.pitch.amplitude = 0.2;
  p.settled.yaw.amplitude = 1.9;
  EXPECT_EQ(findMetric("force_oscillation_amplitude_N")->value(p), 0.4);
  EXPECT_EQ(findMetric("pitch_oscillation_amplitude_deg")->value(p), 0.2);
  EXPECT_EQ(findMetric("yaw_oscillation_amplitude_deg")->value(p), 1.9);
}

TEST(Residuals, MetricListNamesSummaryJsonFields) {
  for (const char* name :
       {"force_mean_N", "force_std_N", "force_max_N", "omega_ratio_max_back",
        "omega_ratio_max_front", "attitude_error_max_deg", "attitude_error_max_pitch_deg",
        "attitude_error_max_yaw_deg", "force_oscillation_amplitude_N",
        "pitch_oscillation_amplitude_deg", "yaw_oscillation_amplitude_deg", "contact_fraction"}) {
    EXPECT_NE(findMetric(name), nullptr) << name;
  }
  EXPECT_EQ(findMetric("verdict"), nullptr);
}

}  // namespace
}  // namespace aerobull::scenarios::calibration
