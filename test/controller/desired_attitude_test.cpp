#include "aerobull/controller/desired_attitude.hpp"

#include <gtest/gtest.h>

#include <random>

#include "aerobull/controller/frames.hpp"
#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

TEST(DesiredAttitude, HoverForceGivesLevelAttitude) {
  const DesiredAttitude d = desiredAttitude({0.0, 0.0, 30.6}, 0.0, 0.0);
  EXPECT_NEAR(d.roll_rad, 0.0, test::kAlgebraTol);
  EXPECT_NEAR(d.F1_N, 0.0, test::kAlgebraTol);
  EXPECT_NEAR(d.F3_N, 30.6, test::kClosedFormTol);
}

TEST(DesiredAttitude, SidewaysForceNeedsRoll) {
  // a force to +y (left) with no y_B thrust: roll right-wing-down... positive roll about x
  // turns z_B toward -y, so the roll is negative
  const DesiredAttitude d = desiredAttitude({0.0, 5.0, 30.0}, 0.0, 0.0);
  EXPECT_NEAR(d.roll_rad, std::atan2(-5.0, 30.0), test::kClosedFormTol);
}

TEST(DesiredAttitude, ReproducesTheWorldForceForRandomInputs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> f(-20.0, 20.0), ang(-1.2, 1.2), yaw(-3.0, 3.0);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d F_W(f(rng), f(rng), 30.0 + f(rng));
    const DesiredAttitude d = desiredAttitude(F_W, ang(rng), yaw(rng));
    EXPECT_GE(d.F3_N, 0.0);
    const Eigen::Vector3d F_back = d.R_WB * Eigen::Vector3d(d.F1_N, 0.0, d.F3_N);
    EXPECT_LT((F_back - F_W).norm(), test::kForceRoundTripRelTol * F_W.norm()) << "sample " << k;
  }
}

}  // namespace
}  // namespace aerobull::controller
