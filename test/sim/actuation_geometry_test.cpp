// The wrench MuJoCo applies to `base` per newton of each rotor's thrust (from actuator_moment,
// i.e. the MJCF sites and gears) equals the controller's H(alpha) column divided by k_t, for
// tilts over the whole range and for arbitrary vehicle poses.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include <Eigen/Geometry>

#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/model_names.hpp"
#include "sim_test_support.hpp"

namespace aerobull::sim {
namespace {

using controller::kDegToRad;
using test::kGeometryTolerance;

struct Pose {
  const char* name;  ///< the test's name in ctest's list
  double tilt_deg;
  Eigen::Matrix3d R_WB;
};

// what gtest (and so ctest's list) prints for a parameter
void PrintTo(const Pose& pose, std::ostream* os) { *os << pose.name; }

class ActuationGeometry : public ::testing::TestWithParam<Pose> {};

TEST_P(ActuationGeometry, MujocoWrenchPerUnitThrustEqualsAllocationColumn) {
  const controller::VehicleParams vehicle;
  ModelPtr m = loadModel(defaultScenePath());
  DataPtr d = makeData(m.get());
  const int root = mj_name2id(m.get(), mjOBJ_JOINT, names::kRootJoint);
  const int tilt = mj_name2id(m.get(), mjOBJ_JOINT, names::kTiltJoint);
  const int root_dof = m->jnt_dofadr[root];
  const double tilt_rad = GetParam().tilt_deg * kDegToRad;
  const Eigen::Matrix3d& R_WB = GetParam().R_WB;

  // pose the vehicle away from the origin, then compute the actuator moments
  double* q = d->qpos + m->jnt_qposadr[root];
  q[0] = 0.4;
  q[1] = -0.3;
  q[2] = 1.2;
  controller::rotationToWxyz(R_WB, q + 3);
  d->qpos[m->jnt_qposadr[tilt]] = tilt_rad;
  mj_forward(m.get(), d.get());

  const controller::AllocationMatrix H =
      controller::allocationMatrix(vehicle.geometry, vehicle.rotor, tilt_rad);
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR, names::kRotors[static_cast<std::size_t>(i)]);
    const mjtNum* moment = d->actuator_moment + a * m->nv;
    // free joint: generalized force = [force in W ; torque about the body origin in B]
    const Eigen::Vector3d F_W(moment[root_dof], moment[root_dof + 1], moment[root_dof + 2]);
    Eigen::Matrix<double, 6, 1> wrench_B;
    wrench_B << R_WB.transpose() * F_W,
        Eigen::Vector3d(moment[root_dof + 3], moment[root_dof + 4], moment[root_dof + 5]);
    const Eigen::Matrix<double, 6, 1> expected = H.col(i) / vehicle.rotor.kt_N_s2;
    for (int r = 0; r < 6; ++r) {
      EXPECT_NEAR(wrench_B[r], expected[r], kGeometryTolerance)
          << "rotor " << i + 1 << " row " << r << " tilt " << GetParam().tilt_deg << " deg";
    }
    // thrust lines pass through the hinge axis: the rotors put no load on the tilt servo
    EXPECT_NEAR(moment[m->jnt_dofadr[tilt]], 0.0, kGeometryTolerance) << "rotor " << i + 1;
  }
}

Eigen::Matrix3d someAttitude() { return controller::rotationFromRollPitchYaw(0.3, -0.2, 1.1); }

INSTANTIATE_TEST_SUITE_P(
    TiltsAndPoses, ActuationGeometry,
    ::testing::Values(Pose{"Level_Tilt0", 0.0, Eigen::Matrix3d::Identity()},
                      Pose{"Level_Tilt30", 30.0, Eigen::Matrix3d::Identity()},
                      Pose{"Level_TiltMinus30", -30.0, Eigen::Matrix3d::Identity()},
                      Pose{"Level_Tilt90", 90.0, Eigen::Matrix3d::Identity()},
                      Pose{"Level_TiltMinus90", -90.0, Eigen::Matrix3d::Identity()},
                      Pose{"Rotated_Tilt17", 17.0, someAttitude()},
                      Pose{"Rotated_TiltMinus65", -65.0, someAttitude()}),
    [](const ::testing::TestParamInfo<Pose>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(ActuationGeometry, RotorSitesArePairCentresOnTheHingeAxis) {
  const controller::VehicleGeometry geometry;
  ModelPtr m = loadModel(vehicleModelPath());
  DataPtr d = makeData(m.get());
  for (int k = 0; k < 3; ++k) d->qpos[k] = 0.0;
  mj_forward(m.get(), d.get());
  for (int i = 1; i <= controller::kNumRotors; ++i) {
    const int site =
        mj_name2id(m.get(), mjOBJ_SITE, names::kRotors[static_cast<std::size_t>(i - 1)]);
    const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                            d->site_xpos[3 * site + 2]);
    EXPECT_TRUE(p.isApprox(controller::rotorPosition_B(geometry, i), kGeometryTolerance))
        << "rotor " << i << ": " << p.transpose();
  }
}

}  // namespace
}  // namespace aerobull::sim
