// Selective impedance against a toy plant: a point mass pushed into a linear spring wall.
#include <gtest/gtest.h>

#include "aerobull/controller/impedance_controller.hpp"
#include "aerobull/controller/parameters.hpp"
#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

TEST(ImpedanceContact, SettlesAtStiffnessTimesDeltaP) {
  const ControlGains gains;
  const double m = VehicleMass{}.m_kg;
  // a stiff wall: the contact force is K k_w/(K + k_w) delta_p, within 0.5 % of K delta_p
  constexpr double kWallStiffness_N_m = 5000.0, kWallDamping_N_s_m = 50.0;
  constexpr double kWallX_m = 1.0;
  constexpr double dt = 0.001, control_dt = 0.004, duration_s = 20.0;
  for (double delta_p : {0.4, 0.6, 1.0, 1.2}) {
    Eigen::Vector3d p(kWallX_m - 0.3, 0.0, 1.0), v = Eigen::Vector3d::Zero();
    const Eigen::Vector3d p_ref(kWallX_m + delta_p, 0.0, 1.0);
    Eigen::Vector3d F_a = Eigen::Vector3d::Zero();
    double wall_force_N = 0.0;
    for (int k = 0; k * dt < duration_s; ++k) {
      if (k % static_cast<int>(control_dt / dt) == 0) {
        F_a = impedanceForce_W(gains, m, p - p_ref, v, Eigen::Vector3d::Zero(),
                               Eigen::Vector3d::Zero(), v);
      }
      const double penetration = p.x() - kWallX_m;
      wall_force_N =
          penetration > 0.0
              ? std::max(0.0, kWallStiffness_N_m * penetration + kWallDamping_N_s_m * v.x())
              : 0.0;
      const Eigen::Vector3d F = F_a + Eigen::Vector3d(-wall_force_N, 0.0, -m * kGravity_m_s2);
      v += dt * F / m;  // semi-implicit Euler
      p += dt * v;
    }
    const double K = gains.K_N_m.x();
    const double series = K * kWallStiffness_N_m / (K + kWallStiffness_N_m) * delta_p;
    EXPECT_NEAR(wall_force_N, series, test::kSeriesSpringForceRelTol * series)
        << "delta_p " << delta_p;
    EXPECT_NEAR(wall_force_N, K * delta_p, test::kToyWallImpedanceLawRelTol * K * delta_p)
        << "delta_p " << delta_p;
    EXPECT_NEAR(p.z(), 1.0, test::kToyHoverHeightTol_m) << "hover height held";
  }
}

}  // namespace
}  // namespace aerobull::controller
