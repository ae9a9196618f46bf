// Frame and quaternion conventions: round trips through the one conversion file.
#include "aerobull/controller/frames.hpp"
#include "aerobull/controller/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

using test::kAlgebraTol;

TEST(Frames, IdentityQuaternionIsIdentityRotation) {
  const double q[4] = {1.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(rotationFromWxyz(q).isApprox(Eigen::Matrix3d::Identity(), kAlgebraTol));
}

TEST(Frames, NinetyDegreesAboutEachAxisFromWxyz) {
  const double h = std::sqrt(0.5);
  // MuJoCo layout [w x y z]: 90 deg about x maps y -> z
  const double qx[4] = {h, h, 0.0, 0.0};
  EXPECT_TRUE((rotationFromWxyz(qx) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), kAlgebraTol));
  const double qy[4] = {h, 0.0, h, 0.0};  // z -> x
  EXPECT_TRUE((rotationFromWxyz(qy) * Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d::UnitX(), kAlgebraTol));
  const double qz[4] = {h, 0.0, 0.0, h};  // x -> y
  EXPECT_TRUE((rotationFromWxyz(qz) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), kAlgebraTol));
}

TEST(Frames, WxyzRoundTripOnRandomRotations) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    double q[4] = {n(rng), n(rng), n(rng), n(rng)};
    const Eigen::Matrix3d R = rotationFromWxyz(q);
    double back[4];
    rotationToWxyz(R, back);
    EXPECT_GE(back[0], 0.0);
    EXPECT_TRUE(rotationFromWxyz(back).isApprox(R, test::kClosedFormTol));
  }
}

TEST(Frames, RollPitchYawRoundTripAndOrder) {
  const Eigen::Matrix3d R = rotationFromRollPitchYaw(0.1, -0.4, 2.0);
  const Eigen::Vector3d rpy = rollPitchYawFromRotation(R);
  EXPECT_NEAR(rpy[0], 0.1, test::kClosedFormTol);
  EXPECT_NEAR(rpy[1], -0.4, test::kClosedFormTol);
  EXPECT_NEAR(rpy[2], 2.0, test::kClosedFormTol);
  // yaw is applied last (outermost): a pure pitch then yaw keeps the body y axis horizontal
  const Eigen::Matrix3d Rpy = rotationFromRollPitchYaw(0.0, 0.3, kPi / 2);
  EXPECT_NEAR(Rpy.col(1).z(), 0.0, kAlgebraTol);
}

TEST(Frames, GravityDirectionInBodyFrame) {
  // pitched nose-down by 30 deg (positive pitch about y_B tilts x_B toward -z), the world's
  // up axis seen from the body leans toward -x_B... R^T e3 = [-sin, 0, cos]
  const Eigen::Matrix3d R = rotationFromRollPitchYaw(0.0, kPi / 6, 0.0);
  const Eigen::Vector3d up_B = R.transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(up_B.x(), -std::sin(kPi / 6), kAlgebraTol);
  EXPECT_NEAR(up_B.z(), std::cos(kPi / 6), kAlgebraTol);
  EXPECT_LT((R * Eigen::Vector3d::UnitX()).z(), 0.0);
}

TEST(Frames, NedAndFrdRoundTrips) {
  const Eigen::Vector3d v(1.0, 2.0, 3.0);
  EXPECT_TRUE(nedToWorld(worldToNed(v)).isApprox(v, kAlgebraTol));
  EXPECT_TRUE(frdToFlu(fluToFrd(v)).isApprox(v, kAlgebraTol));
  // world up is NED "up" = -down; gravity (-z world) points down (+z NED)
  EXPECT_NEAR(worldToNed(-Eigen::Vector3d::UnitZ()).z(), 1.0, kAlgebraTol);
  // forward (x) and left (y) in world map to north = y, east = x
  EXPECT_TRUE(worldToNed(Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), kAlgebraTol));
}

TEST(Frames, SkewAndVeeAreInverse) {
  const Eigen::Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b), kAlgebraTol));
  EXPECT_TRUE(vee(skew(a)).isApprox(a, kAlgebraTol));
}

}  // namespace
}  // namespace aerobull::controller
