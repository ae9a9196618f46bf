// The plant flown by the foundation controller (controller::Controller), with every actuator
// and estimator effect on: hover, a position step, a yaw step, pushing on the wall, and
// determinism. Budgets are the or are derived from the gains (ReducedLoop).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/frames.hpp"
#include "closed_loop_support.hpp"

namespace aerobull::sim {
namespace {

using test::ClosedLoop;
using test::ReducedLoop;
using test::rotationAngle_rad;

using controller::kPi;
using controller::kRadToDeg;

// ---- budgets ----------------------------------------------------------------------------
/// Hover: 10 s within 1 cm and 0.5 deg with motor lag on.
constexpr double kHoverDuration_s = 10.0;
using aerobull::test::kHoverAttitudeBudget_deg;
using aerobull::test::kHoverPositionBudget_m;
/// Position step: 1 m in x, flown 10 s; the reduced-order x loop (m = 3.12 kg, K = 22 N/m,
/// D = 10 N s/m, zeta = 0.60) gives the overshoot budget. Settled = within 1 cm at the end:
/// the envelope exp(-zeta w_n t) of the ideal loop is 1e-7 m by t = 10 s, so what remains is
/// estimator noise and the slow attitude integral, both well under 1 cm in the hover test.
constexpr double kStep_m = 1.0;
constexpr double kStepDuration_s = 10.0;
constexpr double kStepSettledBudget_m = 0.01;
/// Yaw step: 45 deg, flown 20 s. The yaw integral e_I = int(e_w + c2 e_R) has a slow mode with
/// time constant (K_R + K_I) / (K_I c2) = 8.75 s, so the yaw is still creeping at 20 s; the
/// reduced-order model predicts the residual, and the budget is twice that.
constexpr double kYawStep_rad = kPi / 4.0;
constexpr double kYawStepDuration_s = 20.0;
constexpr double kYawResidualFactor = 2.0;
/// Contact: the normal force equals the commanded push along the wall normal to 2 %.
constexpr double kContactForceRelativeBudget = 0.02;

// ---- the prediction from the gains ------------------------------------------------------
/// The reduced-order model of a loop with the plant's lags. The actuator lag is the motors'
/// slower (spin-down) time constant: a differential command speeds some rotors up and slows
/// others, and the slower constant bounds the response from above.
ReducedLoop lagsOf(const PlantConfig& config) {
  ReducedLoop loop;
  loop.actuator_lag_s = config.motor.tau_down_s;
  loop.pose_latency_s = config.estimator.pose_latency_s;
  loop.rate_latency_s = config.estimator.angular_velocity_latency_s;
  loop.control_period_s = 1.0 / config.control_rate_Hz;
  return loop;
}

ReducedLoop xLoop(const PlantConfig& config, const controller::ControllerParams& params) {
  ReducedLoop loop = lagsOf(config);
  loop.inertia = params.vehicle.mass.m_kg;
  loop.K = params.gains.K_N_m.x();
  loop.D = params.gains.D_N_s_m.x();
  loop.rate_latency_s = config.estimator.pose_latency_s;  // v comes with the pose
  return loop;
}

ReducedLoop yawLoop(const PlantConfig& config, const controller::ControllerParams& params) {
  ReducedLoop loop = lagsOf(config);
  loop.inertia = params.vehicle.inertia.bzz_kgm2;
  loop.K = params.gains.KR_Nm.z();
  loop.D = params.gains.Kw_Nm_s.z();
  loop.K_I = params.gains.KI_Nm_per_rad.z();
  loop.c2_1_s = params.gains.c2_1_s;
  loop.integral_limit = params.gains.integral_torque_limit_Nm;
  loop.sine_error = true;  // e_R of a rotation by e about z_B is sin(e) e3
  // yaw authority at alpha = 0: Gamma3 = (k_b/k_t)(T_even - T_odd) with T_even + T_odd = m g
  // and every T >= 0, so |Gamma3| <= (k_b/k_t) m g
  loop.effort_limit =
      params.vehicle.rotor.kb_over_kt_m * params.vehicle.mass.m_kg * controller::kGravity_m_s2;
  return loop;
}

TEST(ClosedLoop, HoverTenSecondsWithMotorLag) {
  const PlantConfig config;  // motor lag, servo limits, estimator noise and latency all on
  ASSERT_TRUE(config.motor.lag_enabled);
  ClosedLoop loop(config);
  controller::Reference hover;
  hover.p_W = loop.plant.trueState().p_WB_W;
  double worst_position_m = 0.0, worst_attitude_rad = 0.0;
  loop.fly(hover, kHoverDuration_s, [&](const ClosedLoop& l) {
    const controller::State s = l.plant.trueState();
    worst_position_m = std::max(worst_position_m, (s.p_WB_W - hover.p_W).norm());
    worst_attitude_rad =
        std::max(worst_attitude_rad, rotationAngle_rad(s.R_WB, Eigen::Matrix3d::Identity()));
  });
  std::printf("hover 10 s: max position error %.2f mm, max attitude error %.3f deg\n",
              1e3 * worst_position_m, worst_attitude_rad * kRadToDeg);
  EXPECT_LT(worst_position_m, kHoverPositionBudget_m);
  EXPECT_LT(worst_attitude_rad * kRadToDeg, kHoverAttitudeBudget_deg);
  EXPECT_FALSE(loop.plant.crashedSinceReset());
}

TEST(ClosedLoop, PositionStepOvershootWithinWhatTheGainsPredict) {
  const PlantConfig config;
  const controller::ControllerParams params;
  ClosedLoop loop(config, params);
  controller::Reference ref;
  ref.p_W = loop.plant.trueState().p_WB_W + Eigen::Vector3d(kStep_m, 0.0, 0.0);
  double x_max = 0.0;
  loop.fly(ref, kStepDuration_s,
           [&](const ClosedLoop& l) { x_max = std::max(x_max, l.plant.trueState().p_WB_W.x()); });
  const double overshoot = (x_max - ref.p_W.x() + kStep_m) / kStep_m - 1.0;

  ReducedLoop ideal = xLoop(config, params);
  ideal.actuator_lag_s = ideal.pose_latency_s = ideal.rate_latency_s = 0.0;
  const double zeta = params.gains.D_N_s_m.x() /
                      (2.0 * std::sqrt(params.gains.K_N_m.x() * params.vehicle.mass.m_kg));
  const double textbook = std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
  const double predicted = xLoop(config, params).step(kStep_m, kStepDuration_s).overshoot;
  std::printf(
      "x step 1 m: overshoot %.2f %% (ideal 2nd order %.2f %%, zeta %.3f; with the "
      "plant's lags %.2f %%)\n",
      100.0 * overshoot, 100.0 * textbook, zeta, 100.0 * predicted);
  // the reduced model without lags is the textbook second-order system
  EXPECT_NEAR(ideal.step(kStep_m, kStepDuration_s).overshoot, textbook, test::kSampledOvershootTol);
  EXPECT_LE(overshoot, predicted);
  EXPECT_GT(overshoot, 0.5 * textbook);  // the loop really is the underdamped one of the paper
  EXPECT_LT((loop.plant.trueState().p_WB_W - ref.p_W).norm(), kStepSettledBudget_m);
}

TEST(ClosedLoop, YawStepOvershootWithinWhatTheGainsPredict) {
  const PlantConfig config;
  const controller::ControllerParams params;
  ClosedLoop loop(config, params);
  controller::Reference ref;
  ref.p_W = loop.plant.trueState().p_WB_W;
  ref.yaw_rad = kYawStep_rad;
  double yaw_max = 0.0;
  loop.fly(ref, kYawStepDuration_s, [&](const ClosedLoop& l) {
    yaw_max = std::max(yaw_max, controller::rollPitchYawFromRotation(l.plant.trueState().R_WB).z());
  });
  const double yaw_end = controller::rollPitchYawFromRotation(loop.plant.trueState().R_WB).z();
  const double overshoot = yaw_max / kYawStep_rad - 1.0;
  const ReducedLoop::Response predicted =
      yawLoop(config, params).step(kYawStep_rad, kYawStepDuration_s);
  std::printf(
      "yaw step 45 deg: overshoot %.1f %% (predicted %.1f %%), error at %.0f s %.2f deg "
      "(predicted %.2f deg)\n",
      100.0 * overshoot, 100.0 * predicted.overshoot, kYawStepDuration_s,
      (yaw_end - kYawStep_rad) * kRadToDeg, predicted.final_error * kRadToDeg);
  EXPECT_LE(overshoot, predicted.overshoot);
  EXPECT_LT(std::abs(yaw_end - kYawStep_rad), kYawResidualFactor * std::abs(predicted.final_error));
}

TEST(ClosedLoop, PushingOnTheWallReadsTheCommandedForce) {
  const PlantConfig config;
  const controller::VehicleGeometry geometry;
  ClosedLoop loop(config);
  WallPose wall;
  wall.distance_m = 1.0;
  loop.plant.setWallPose(wall);
  InitialState start;
  start.p_WB_W = Eigen::Vector3d(0.4, 0.0, wall.pivot_height_m);
  loop.plant.reset(start);

  // approach: the setpoint creeps at 0.1 m/s to 5 cm behind the surface until the EE touches
  const double approach_speed_m_s = 0.1;
  const double step_s = loop.plant.controlPeriod_s();
  controller::Reference ref;
  ref.p_W = start.p_WB_W;
  const double approach_end_x = wall.distance_m - geometry.eeTipX_m() + 0.05;
  double x_contact = std::nan("");
  for (int n = 0; std::isnan(x_contact); ++n) {
    ASSERT_LT(n * step_s, 20.0) << "no contact";
    ref.p_W.x() = std::min(ref.p_W.x() + approach_speed_m_s * step_s, approach_end_x);
    loop.fly(ref, step_s);
    if (loop.plant.eeContact().in_contact) x_contact = loop.plant.trueState().p_WB_W.x();
  }

  // push: setpoint delta_p behind the contact point (README, "delta_p"), ramped, then held
  const double delta_p_m = 0.6;
  while (ref.p_W.x() < x_contact + delta_p_m) {
    ref.p_W.x() = std::min(ref.p_W.x() + approach_speed_m_s * step_s, x_contact + delta_p_m);
    loop.fly(ref, step_s);
  }
  loop.fly(ref, 10.0);  // settle: the slowest mode is the pitch integral (~5 s)

  // steady state, averaged over 5 s against the estimator noise
  const Eigen::Matrix3d R_WS =
      Eigen::AngleAxisd(wall.inclination_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  double normal_sum = 0.0, commanded_sum = 0.0, friction_sum = 0.0;
  int samples = 0;
  bool contact_kept = true;
  loop.fly(ref, 5.0, [&](const ClosedLoop& l) {
    const EeContact& c = l.plant.eeContact();
    contact_kept = contact_kept && c.in_contact;
    normal_sum += c.normal_force_N;
    friction_sum += c.friction_force_N;
    // the push the controller commands along the wall normal; tangential friction takes the
    // rest of the desired force, and for a vertical wall this is F1* (pitch reference 0)
    commanded_sum += l.controller.diagnostics().F_W_desired.dot(R_WS.col(0));
    ++samples;
  });
  const double normal_N = normal_sum / samples, commanded_N = commanded_sum / samples;
  std::printf(
      "contact at delta_p %.2f m: normal %.3f N, commanded %.3f N (error %.2f %%), "
      "K_x delta_p %.2f N, mean friction %.3f N, EE compression %.2f mm, tip penetration "
      "%.2f mm\n",
      delta_p_m, normal_N, commanded_N, 100.0 * (normal_N / commanded_N - 1.0),
      loop.controller.params().gains.K_N_m.x() * delta_p_m, friction_sum / samples,
      1e3 * loop.plant.eeCompression_m(), 1e3 * loop.plant.eeContact().penetration_m);
  EXPECT_TRUE(contact_kept);
  EXPECT_FALSE(loop.plant.crashedSinceReset());
  EXPECT_NEAR(normal_N, commanded_N, kContactForceRelativeBudget * commanded_N);
  // and the impedance law: K_x times the setpoint's distance behind the O_B it reached
  const double impedance_N =
      loop.controller.params().gains.K_N_m.x() * (ref.p_W.x() - loop.plant.trueState().p_WB_W.x());
  EXPECT_NEAR(normal_N, impedance_N, kContactForceRelativeBudget * impedance_N);
}

TEST(ClosedLoop, SameSeedSameStateSequence) {
  auto run = [](std::uint64_t seed) {
    PlantConfig config;
    config.estimator.seed = seed;
    ClosedLoop loop(config);
    controller::Reference ref;
    ref.p_W = Eigen::Vector3d(0.3, -0.2, 1.1);
    ref.yaw_rad = 0.2;
    std::vector<double> trace;
    loop.fly(ref, 3.0, [&](const ClosedLoop& l) {
      const controller::State s = l.plant.trueState();
      trace.insert(trace.end(), s.p_WB_W.data(), s.p_WB_W.data() + 3);
      trace.insert(trace.end(), s.R_WB.data(), s.R_WB.data() + 9);
      trace.insert(trace.end(), s.v_WB_W.data(), s.v_WB_W.data() + 3);
      trace.insert(trace.end(), s.w_B.data(), s.w_B.data() + 3);
      trace.push_back(s.tilt_rad);
    });
    return trace;
  };
  const std::vector<double> a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.size(), b.size());
  // determinism is bit identity: compare bytes
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace aerobull::sim
