#include "aerobull/controller/vehicle_model.hpp"

#include <gtest/gtest.h>

#include "aerobull/controller/frames.hpp"
#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

TEST(VehicleModel, ComDisplacementMatchesPaper) {
  const VehicleMass mass;
  // paper: d = (m_S/m) l; at l_max = 0.18 m, d = 0.9/3.12*0.18 = 0.0519 m
  EXPECT_NEAR(comDisplacement_m(mass, 0.18), 0.9 / 3.12 * 0.18, test::kAlgebraTol);
  // paper: d = L at l = (m/m_S) L = 0.478 m
  EXPECT_NEAR(comDisplacement_m(mass, 3.12 / 0.9 * 0.138), 0.138, test::kAlgebraTol);
}

TEST(VehicleModel, InertiaRegressionMatchesThePaperAtGivenPlatePositions) {
  // the paper's regression, I_xx = 0.0444, I_yy = 0.49 l^2 + 0.0538, I_zz = 0.52 l^2 + 0.0795
  // kg m^2, evaluated by hand at each l (not through the implementation's formula)
  struct PaperPoint {
    double l_m, Ixx, Iyy, Izz;
  };
  const PaperPoint points[] = {
      {0.0, 0.0444, 0.0538, 0.0795},
      {0.05, 0.0444, 0.055025, 0.0808},    // 0.49 x 0.0025, 0.52 x 0.0025
      {0.1, 0.0444, 0.0587, 0.0847},       // 0.49 x 0.01, 0.52 x 0.01
      {0.18, 0.0444, 0.069676, 0.096348},  // 0.49 x 0.0324, 0.52 x 0.0324 (l_max)
  };
  for (const PaperPoint& p : points) {
    const Eigen::Matrix3d I = inertia_kgm2(InertiaRegression{}, p.l_m);
    EXPECT_NEAR(I(0, 0), p.Ixx, test::kAlgebraTol) << "l " << p.l_m;
    EXPECT_NEAR(I(1, 1), p.Iyy, test::kAlgebraTol) << "l " << p.l_m;
    EXPECT_NEAR(I(2, 2), p.Izz, test::kAlgebraTol) << "l " << p.l_m;
    // body axes are principal (paper footnote)
    EXPECT_NEAR((I - Eigen::Matrix3d(I.diagonal().asDiagonal())).norm(), 0.0, test::kAlgebraTol);
  }
}

TEST(VehicleModel, GravityWrenchHoversAndPitchesNoseForward) {
  const VehicleMass mass;
  const double mg = mass.m_kg * kGravity_m_s2;
  const auto G0 = gravityWrench_B(mass, Eigen::Matrix3d::Identity(), 0.0);
  EXPECT_NEAR(G0[2], mg, test::kClosedFormTol);
  EXPECT_NEAR(G0.tail<3>().norm(), 0.0, test::kClosedFormTol);
  // plate forward: the CoM sits d ahead of O_B; holding it needs a negative pitch torque
  // (front rotors pushing up more), Gamma_2 = -d m g
  const double d = comDisplacement_m(mass, 0.18);
  const auto G = gravityWrench_B(mass, Eigen::Matrix3d::Identity(), 0.18);
  EXPECT_NEAR(G[4], -d * mg, test::kClosedFormTol);
  // rolled 90 deg the weight lies along the body y axis and a forward CoM yaws instead
  const auto Gr = gravityWrench_B(mass, rotationFromRollPitchYaw(1.5707963267948966, 0, 0), 0.18);
  EXPECT_NEAR(Gr[1], mg, test::kBalanceTol);
  EXPECT_NEAR(Gr[5], d * mg, test::kBalanceTol);
}

}  // namespace
}  // namespace aerobull::controller
