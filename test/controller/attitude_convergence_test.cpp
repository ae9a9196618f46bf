// The geometric attitude controller flying a rigid body integrated here in pure Eigen.
#include <gtest/gtest.h>

#include <cmath>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/attitude_controller.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/controller/vehicle_model.hpp"
#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

constexpr double kDeg = kDegToRad;
constexpr double kControlDt_s = 0.004;  // the paper's 250 Hz loop, zero-order hold
constexpr int kSubsteps = 4;            // 1 ms integration steps
constexpr double kFinalErrorBound_deg = 0.5;

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity() + skew(phi);
  return Eigen::AngleAxisd(a, phi / a).toRotationMatrix();
}

double errorAngle_rad(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle();  // R_d = I
}

// Rigid body I dw/dt + w x I w = tau, RK4 on w, exponential map on R.
struct RigidBody {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I;

  void step(const Eigen::Vector3d& tau, double dt) {
    auto f = [&](const Eigen::Vector3d& w_) -> Eigen::Vector3d {
      return I.ldlt().solve(tau - w_.cross(I * w_));
    };
    const Eigen::Vector3d k1 = f(w), k2 = f(w + 0.5 * dt * k1), k3 = f(w + 0.5 * dt * k2),
                          k4 = f(w + dt * k3);
    const Eigen::Vector3d w_next = w + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    R = R * expSO3(0.5 * dt * (w + w_next));
    w = w_next;
  }
};

struct Trace {
  std::vector<double> angle_rad, lyapunov;
};

// flies from R0 to identity for duration_s with the given gains; V is the single-axis
// Lyapunov function 1/2 w^T I w + sum_i K_R,i (1 - cos theta) (valid when the motion stays
// about one principal axis and K_I = 0)
Trace fly(const ControlGains& gains, const Eigen::Matrix3d& R0, double duration_s) {
  const Eigen::Matrix3d I = inertia_kgm2(InertiaRegression{}, 0.0);
  AttitudeController ctrl(gains);
  RigidBody body{R0, Eigen::Vector3d::Zero(), I};
  Trace trace;
  const int steps = static_cast<int>(duration_s / kControlDt_s);
  for (int k = 0; k < steps; ++k) {
    const auto out =
        ctrl.update(body.R, body.w, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero(), I, Eigen::Vector3d::Zero(), kControlDt_s);
    const double theta = errorAngle_rad(body.R);
    const Eigen::Vector3d axis = Eigen::AngleAxisd(body.R).axis().cwiseAbs();
    const double k_eff = gains.KR_Nm.dot(axis);  // the K_R entry of the (single) axis
    trace.angle_rad.push_back(theta);
    trace.lyapunov.push_back(0.5 * body.w.dot(I * body.w) + k_eff * (1.0 - std::cos(theta)));
    for (int s = 0; s < kSubsteps; ++s) body.step(out.torque_B, kControlDt_s / kSubsteps);
  }
  return trace;
}

struct Case {
  double angle_deg;
  int axis;  // 0 x (roll), 1 y (pitch), 2 z (yaw)
};

class SingleAxisLyapunov : public ::testing::TestWithParam<Case> {};

TEST_P(SingleAxisLyapunov, EnergyNeverGrowsAndErrorVanishes) {
  ControlGains gains;
  gains.KI_Nm_per_rad.setZero();  // the PD part is what the Lyapunov function certifies
  const Case c = GetParam();
  const Eigen::Matrix3d R0 =
      Eigen::AngleAxisd(c.angle_deg * kDeg, Eigen::Vector3d::Unit(c.axis)).toRotationMatrix();
  const Trace t = fly(gains, R0, 15.0);
  // Continuous time: dV/dt = -w^T K_w w <= 0; the zero-order hold's rise is bounded in
  // test::kLyapunovRiseRelTol
  const double slack = test::kLyapunovRiseRelTol * t.lyapunov.front();
  for (size_t k = 1; k < t.lyapunov.size(); ++k) {
    ASSERT_LE(t.lyapunov[k], t.lyapunov[k - 1] + slack) << "step " << k;
  }
  EXPECT_LT(t.angle_rad.back() / kDeg, kFinalErrorBound_deg);
}

INSTANTIATE_TEST_SUITE_P(InitialErrors, SingleAxisLyapunov,
                         ::testing::Values(Case{30, 0}, Case{90, 0}, Case{170, 0}, Case{30, 1},
                                           Case{90, 1}, Case{170, 1}, Case{30, 2}, Case{90, 2},
                                           Case{170, 2}));

class PaperGainsConvergence : public ::testing::TestWithParam<double> {};

TEST_P(PaperGainsConvergence, GenericAxisWithIntegralConverges) {
  // all of the paper's gains, integral included, about an axis mixing roll, pitch and yaw
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.7).normalized();
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(GetParam() * kDeg, axis).toRotationMatrix();
  const Trace t = fly(ControlGains{}, R0, 20.0);
  // error envelope: the largest error in each successive second does not grow
  const size_t per_second = static_cast<size_t>(1.0 / kControlDt_s);
  double previous = 1e9;
  for (size_t k = 0; k + per_second <= t.angle_rad.size(); k += per_second) {
    double worst = 0.0;
    for (size_t j = k; j < k + per_second; ++j) worst = std::max(worst, t.angle_rad[j]);
    EXPECT_LE(worst, previous + test::kEnvelopeGrowthSlack_rad) << "second " << k / per_second;
    previous = worst;
  }
  EXPECT_LT(t.angle_rad.back() / kDeg, kFinalErrorBound_deg);
}

INSTANTIATE_TEST_SUITE_P(InitialErrors, PaperGainsConvergence,
                         ::testing::Values(30.0, 90.0, 170.0));

}  // namespace
}  // namespace aerobull::controller
