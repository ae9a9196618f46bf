// Mass properties of the compiled model against the paper: total and plate mass, the CoM shift
// d = (m_S / m) l, and the composite inertia about the CoM against the CAD regression.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/controller/vehicle_model.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/model_names.hpp"
#include "sim_test_support.hpp"

namespace aerobull::sim {
namespace {

using namespace test;
using controller::kPi;

struct Fixture {
  ModelPtr m = loadModel(vehicleModelPath());
  DataPtr d = makeData(m.get());
  int base = mj_name2id(m.get(), mjOBJ_BODY, names::kBaseBody);
  int shift_qpos = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, names::kShiftJoint)];
  int tilt_qpos = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, names::kTiltJoint)];

  /// Base at the origin, level; plate at l, tilt alpha; returns the CoM in B (= W here).
  Eigen::Vector3d pose(double l_m, double tilt_rad) {
    mj_resetData(m.get(), d.get());
    for (int k = 0; k < 3; ++k) d->qpos[k] = 0.0;
    d->qpos[shift_qpos] = l_m;
    d->qpos[tilt_qpos] = tilt_rad;
    mj_forward(m.get(), d.get());
    return {d->subtree_com[3 * base], d->subtree_com[3 * base + 1], d->subtree_com[3 * base + 2]};
  }
};

/// The paper's CAD regression of the inertia about the CoM, typed from the paper (not through
/// controller::InertiaRegression, so a changed coefficient there fails here):
/// I_xx = 0.0444, I_yy = 0.49 l^2 + 0.0538, I_zz = 0.52 l^2 + 0.0795 kg m^2.
Eigen::Vector3d paperInertiaDiagonal_kgm2(double l_m) {
  return {0.0444, 0.49 * l_m * l_m + 0.0538, 0.52 * l_m * l_m + 0.0795};
}

TEST(MassProperties, TotalAndPlateMass) {
  const controller::VehicleMass mass;
  Fixture f;
  EXPECT_NEAR(mj_getTotalmass(f.m.get()), mass.m_kg, kMassTolerance_kg);
  EXPECT_NEAR(f.m->body_subtreemass[f.base], mass.m_kg, kMassTolerance_kg);
  const int plate = mj_name2id(f.m.get(), mjOBJ_BODY, names::kPlateBody);
  EXPECT_NEAR(f.m->body_mass[plate], mass.mS_kg, kMassTolerance_kg);
}

TEST(MassProperties, ComShiftIsMsOverMTimesL) {
  const controller::VehicleMass mass;
  const controller::VehicleGeometry geometry;
  Fixture f;
  for (double l : {0.0, 0.05, 0.1, 0.18, geometry.plateTravelMax_m()}) {
    for (double tilt : {0.0, kPi / 2.0, -kPi / 2.0, 0.4}) {
      const Eigen::Vector3d com = f.pose(l, tilt);
      EXPECT_NEAR(com.x(), controller::comDisplacement_m(mass, l), kComTolerance_m)
          << "l " << l << " tilt " << tilt;
      EXPECT_NEAR(com.y(), 0.0, kComTolerance_m);
      EXPECT_NEAR(com.z(), 0.0, kComTolerance_m);
    }
  }
}

TEST(MassProperties, InertiaAtZeroMatchesTheRegressionExactly) {
  Fixture f;
  f.pose(0.0, 0.0);
  const Eigen::Matrix3d I = compositeInertiaAboutCom_W(f.m.get(), f.d.get(), f.base);
  const Eigen::Vector3d paper = paperInertiaDiagonal_kgm2(0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(I(k, k) / paper[k], 1.0, kInertiaTypedRelativeTolerance) << "axis " << k;
  }
}

TEST(MassProperties, InertiaFollowsTheRegressionWithinTenPercent) {
  Fixture f;
  double worst = 0.0;
  for (double l = 0.0; l <= 0.18 + 1e-12; l += 0.01) {
    for (double tilt : {0.0, kPi / 2.0, -kPi / 2.0}) {
      f.pose(l, tilt);
      const Eigen::Matrix3d I = compositeInertiaAboutCom_W(f.m.get(), f.d.get(), f.base);
      const Eigen::Vector3d paper = paperInertiaDiagonal_kgm2(l);
      for (int k = 0; k < 3; ++k) {
        const double error = I(k, k) / paper[k] - 1.0;
        worst = std::max(worst, std::abs(error));
        EXPECT_LE(std::abs(error), kInertiaRegressionRelativeTolerance)
            << "axis " << k << " l " << l << " tilt " << tilt;
      }
      // principal axes are the body axes
      for (int r = 0; r < 3; ++r) {
        for (int c = r + 1; c < 3; ++c) {
          EXPECT_LE(std::abs(I(r, c)), kProductOfInertiaRelativeTolerance * I(0, 0))
              << "I(" << r << "," << c << ") at l " << l << " tilt " << tilt;
        }
      }
    }
  }
  std::printf("largest relative inertia error vs regression over l in [0, 0.18]: %.2f %%\n",
              100.0 * worst);
}

TEST(MassProperties, InertiaGrowsAsAPointMassPlateOnTheVehicle) {
  // d/d(l^2) of I_yy and I_zz is m_S (1 - m_S / m) for a rigid plate sliding on x_B: the
  // model's value, which the paper's regression (0.49, 0.52) undershoots (MODEL_CARD.md)
  const controller::VehicleMass mass;
  Fixture f;
  f.pose(0.0, 0.0);
  const Eigen::Matrix3d I0 = compositeInertiaAboutCom_W(f.m.get(), f.d.get(), f.base);
  const double l = 0.18;
  f.pose(l, 0.0);
  const Eigen::Matrix3d I1 = compositeInertiaAboutCom_W(f.m.get(), f.d.get(), f.base);
  const double expected = mass.mS_kg * (1.0 - mass.mS_kg / mass.m_kg);
  EXPECT_NEAR((I1(1, 1) - I0(1, 1)) / (l * l), expected, kParallelAxisSlopeTol_kg);
  EXPECT_NEAR((I1(2, 2) - I0(2, 2)) / (l * l), expected, kParallelAxisSlopeTol_kg);
  EXPECT_NEAR(I1(0, 0) - I0(0, 0), 0.0, kAxialShiftIxxTol_kg_m2);
}

}  // namespace
}  // namespace aerobull::sim
