// Unit tests of the actuator and estimator models, without MuJoCo in the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/sim/estimator_model.hpp"
#include "aerobull/sim/motor_model.hpp"
#include "aerobull/sim/servo_model.hpp"

namespace aerobull::sim {
namespace {

using controller::kNumRotors;
using controller::RotorArray;

constexpr double kDt_s = 0.001;
using controller::kPi;
constexpr double kOmegaMin_rad_s = 50.0;
constexpr double kOmegaMax_rad_s = 1150.0;

RotorArray filled(double value) {
  RotorArray a;
  a.fill(value);
  return a;
}

TEST(MotorModel, FirstOrderLagWithSeparateUpAndDownTimeConstants) {
  MotorModelParams params;
  MotorModel motors;
  motors.configure(params, kOmegaMin_rad_s, kOmegaMax_rad_s, kDt_s);
  motors.reset(filled(500.0));
  const int up_steps = static_cast<int>(std::lround(params.tau_up_s / kDt_s));
  for (int n = 0; n < up_steps; ++n) motors.step(filled(800.0));
  const double after_tau_up = 500.0 + 300.0 * (1.0 - std::exp(-up_steps * kDt_s / params.tau_up_s));
  EXPECT_NEAR(motors.speeds_rad_s()[0], after_tau_up, test::kExactDiscretisationTolerance);
  EXPECT_NEAR(after_tau_up, 500.0 + 300.0 * (1.0 - std::exp(-1.0)),
              test::kOneTimeConstantTol_rad_s);

  motors.reset(filled(800.0));
  const int down_steps = static_cast<int>(std::lround(params.tau_down_s / kDt_s));
  for (int n = 0; n < down_steps; ++n) motors.step(filled(500.0));
  EXPECT_NEAR(motors.speeds_rad_s()[7], 800.0 - 300.0 * (1.0 - std::exp(-1.0)),
              test::kExactDiscretisationTolerance);
  // spin-down is slower than spin-up (tau_down > tau_up)
  EXPECT_GT(params.tau_down_s, params.tau_up_s);
}

TEST(MotorModel, LagOffFollowsInOneStep) {
  MotorModelParams params;
  params.lag_enabled = false;
  MotorModel motors;
  motors.configure(params, kOmegaMin_rad_s, kOmegaMax_rad_s, kDt_s);
  motors.reset(filled(500.0));
  motors.step(filled(700.0));
  EXPECT_DOUBLE_EQ(motors.speeds_rad_s()[3], 700.0);
}

TEST(MotorModel, SpeedsAreClampedToTheRotorRange) {
  MotorModelParams params;
  params.lag_enabled = false;
  MotorModel motors;
  motors.configure(params, kOmegaMin_rad_s, kOmegaMax_rad_s, kDt_s);
  RotorArray command = filled(600.0);
  command[0] = 5000.0;
  command[1] = -10.0;
  motors.step(command);
  EXPECT_DOUBLE_EQ(motors.speeds_rad_s()[0], kOmegaMax_rad_s);
  EXPECT_DOUBLE_EQ(motors.speeds_rad_s()[1], kOmegaMin_rad_s);
  // clamping off: only the physical floor (a rotor does not spin backwards) remains
  params.clamp_enabled = false;
  motors.configure(params, kOmegaMin_rad_s, kOmegaMax_rad_s, kDt_s);
  motors.step(command);
  EXPECT_DOUBLE_EQ(motors.speeds_rad_s()[0], 5000.0);
  EXPECT_DOUBLE_EQ(motors.speeds_rad_s()[1], 0.0);
}

TEST(MotorModel, RejectsBadParameters) {
  MotorModel motors;
  MotorModelParams params;
  params.tau_up_s = 0.0;
  EXPECT_THROW(motors.configure(params, 0.0, 1.0, kDt_s), std::invalid_argument);
  EXPECT_THROW(motors.configure(MotorModelParams{}, 2.0, 1.0, kDt_s), std::invalid_argument);
}

TEST(Servo, DatasheetRates) {
  // AX-12A 59 rev/min at 12 V, gear 1:1; XL430 61 rev/min at 12 V capped by its factory
  // Velocity Limit (265 x 0.229 rev/min), x 1 mm per turn
  EXPECT_NEAR(tiltServoDefaults().max_rate, 59.0 * 2.0 * kPi / 60.0, test::kDatasheetRateTol_rad_s);
  EXPECT_NEAR(plateServoDefaults().max_rate, 265 * 0.229 / 60.0 * 1e-3,
              test::kDatasheetRateTol_m_s);
}

TEST(Servo, GoalMovesAtTheRateLimitAndStopsAtTheTarget) {
  RateLimitedServo servo;
  const ServoParams params = tiltServoDefaults();
  servo.configure(params, -kPi / 2.0, kPi / 2.0);
  servo.reset(0.0);
  const double target = 1.0;
  const int steps = 100;
  for (int n = 0; n < steps; ++n) servo.step(target, kDt_s);
  EXPECT_NEAR(servo.goal(), steps * kDt_s * params.max_rate, test::kRateLimitedGoalTol_rad);
  EXPECT_NEAR(servo.goalRate(), params.max_rate, test::kRateLimitedRateTol_rad_s);
  for (int n = 0; n < 1000; ++n) servo.step(target, kDt_s);
  EXPECT_DOUBLE_EQ(servo.goal(), target);
  EXPECT_DOUBLE_EQ(servo.goalRate(), 0.0);
  // beyond the joint range: clamped
  for (int n = 0; n < 1000; ++n) servo.step(3.0, kDt_s);
  EXPECT_DOUBLE_EQ(servo.goal(), kPi / 2.0);
}

TEST(Servo, RateLimitOffJumps) {
  RateLimitedServo servo;
  ServoParams params = plateServoDefaults();
  params.rate_limit_enabled = false;
  servo.configure(params, 0.0, 0.218);
  servo.reset(0.0);
  servo.step(0.1, kDt_s);
  EXPECT_DOUBLE_EQ(servo.goal(), 0.1);
}

controller::State sampleAt(int n) {
  controller::State s;
  s.p_WB_W = Eigen::Vector3d(n * 1e-3, 0.0, 1.0);
  s.v_WB_W = Eigen::Vector3d(0.0, n * 1e-3, 0.0);
  s.w_B = Eigen::Vector3d(0.0, 0.0, n * 1e-3);
  return s;
}

TEST(Estimator, LatencyDelaysPoseAndRatesByWholeSteps) {
  EstimatorParams params;
  params.noise_enabled = false;
  params.pose_latency_s = 0.010;
  params.angular_velocity_latency_s = 0.004;
  EstimatorModel estimator;
  estimator.configure(params, kDt_s);
  estimator.reset(sampleAt(0), 1);
  const int now = 50;
  for (int n = 1; n <= now; ++n) estimator.push(sampleAt(n));
  const controller::State s = estimator.estimate(0.05, 0.2);
  EXPECT_NEAR(s.p_WB_W.x(), (now - 10) * 1e-3, test::kReplayedSampleTol);
  EXPECT_NEAR(s.v_WB_W.y(), (now - 10) * 1e-3, test::kReplayedSampleTol);
  EXPECT_NEAR(s.w_B.z(), (now - 4) * 1e-3, test::kReplayedSampleTol);
  EXPECT_DOUBLE_EQ(s.plate_position_m, 0.05);
  EXPECT_DOUBLE_EQ(s.tilt_rad, 0.2);
  // off: the newest sample
  params.latency_enabled = false;
  estimator.configure(params, kDt_s);
  estimator.reset(sampleAt(0), 1);
  estimator.push(sampleAt(7));
  EXPECT_NEAR(estimator.estimate(0.0, 0.0).p_WB_W.x(), 7e-3, test::kReplayedSampleTol);
}

TEST(Estimator, NoiseHasTheConfiguredStandardDeviation) {
  EstimatorParams params;
  params.latency_enabled = false;
  EstimatorModel estimator;
  estimator.configure(params, kDt_s);
  const controller::State truth = sampleAt(0);
  estimator.reset(truth, 42);
  const int samples = 20000;
  double sum_p = 0.0, sum_p2 = 0.0, sum_w2 = 0.0, sum_R2 = 0.0;
  for (int n = 0; n < samples; ++n) {
    const controller::State s = estimator.estimate(0.0, 0.0);
    const double e_p = s.p_WB_W.x() - truth.p_WB_W.x();
    sum_p += e_p;
    sum_p2 += e_p * e_p;
    sum_w2 += std::pow(s.w_B.y() - truth.w_B.y(), 2);
    // small rotation: the angle about z is R(1,0)
    sum_R2 += std::pow(s.R_WB(1, 0), 2);
  }
  // the sample standard deviation of N normals has relative spread 1/sqrt(2N) = 0.5 %: allow
  // kSigmas of those
  const double relative = test::kSigmas / std::sqrt(2.0 * samples);
  EXPECT_NEAR(std::sqrt(sum_p2 / samples) / params.position_noise_m, 1.0, relative);
  EXPECT_NEAR(std::sqrt(sum_w2 / samples) / params.angular_velocity_noise_rad_s, 1.0, relative);
  EXPECT_NEAR(std::sqrt(sum_R2 / samples) / params.attitude_noise_rad, 1.0, relative);
  // zero mean: the mean of N samples spreads by sigma / sqrt(N); allow kSigmas of those
  EXPECT_NEAR(sum_p / samples, 0.0, test::kSigmas * params.position_noise_m / std::sqrt(samples));
}

TEST(Estimator, SameSeedSameSequenceOtherSeedOther) {
  EstimatorModel a, b, c;
  for (EstimatorModel* e : {&a, &b, &c}) e->configure(EstimatorParams{}, kDt_s);
  a.reset(sampleAt(0), 7);
  b.reset(sampleAt(0), 7);
  c.reset(sampleAt(0), 8);
  bool any_difference = false;
  for (int n = 0; n < 100; ++n) {
    const controller::State sa = a.estimate(0.0, 0.0);
    const controller::State sb = b.estimate(0.0, 0.0);
    const controller::State sc = c.estimate(0.0, 0.0);
    // determinism is bit identity, so compare exactly here
    EXPECT_EQ(sa.p_WB_W, sb.p_WB_W);
    EXPECT_EQ(sa.R_WB, sb.R_WB);
    EXPECT_EQ(sa.w_B, sb.w_B);
    any_difference = any_difference || sa.p_WB_W != sc.p_WB_W;
  }
  EXPECT_TRUE(any_difference);
}

}  // namespace
}  // namespace aerobull::sim
