// The companion's contact detector: the EE tip (ee_reach ahead of O_B along x_B) against the
// wall plane through the pivot line, along the push direction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../../common/tolerances.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/scenarios/sitl/wall_contact_detector.hpp"

namespace aerobull::scenarios::sitl {
namespace {

using aerobull::test::kClosedFormTol;

constexpr double kReach_m = 0.3;

controller::State at(double x_m, double z_m, double pitch_rad = 0.0) {
  controller::State state;
  state.p_WB_W = {x_m, 0.2, z_m};
  state.R_WB = controller::rotationFromRollPitchYaw(0.0, pitch_rad, 0.0);
  return state;
}

TEST(WallContactDetector, TheTipTouchesAVerticalWallAtItsDistance) {
  const sim::WallPose wall{1.5, 0.0, 1.0};
  const WallContactDetector detector(wall, kReach_m);
  EXPECT_NEAR(detector.tipGap_m(at(1.0, 1.0)), 0.2, kClosedFormTol);
  EXPECT_FALSE(detector.touches(at(1.19, 1.0)));
  EXPECT_TRUE(detector.touches(at(1.2, 1.0)));
  EXPECT_TRUE(detector.touches(at(1.25, 1.0)));  // pressed in
  // the height and the lateral position do not matter on a vertical wall
  EXPECT_NEAR(detector.tipGap_m(at(1.0, 1.7)), 0.2, kClosedFormTol);
}

TEST(WallContactDetector, ThePitchedBodyCarriesTheTipAlongItsXAxis) {
  const sim::WallPose wall{1.5, 0.0, 1.0};
  const WallContactDetector detector(wall, kReach_m);
  const double pitch_rad = 0.3;  // nose down (FLU, positive pitch about y_B)
  EXPECT_NEAR(detector.tipGap_m(at(1.0, 1.0, pitch_rad)), 0.5 - kReach_m * std::cos(pitch_rad),
              kClosedFormTol);
}

TEST(WallContactDetector, AnInclinedWallIsMetAlongItsNormal) {
  // the top leans away by 0.2 rad: the plane through (1.5, 0, 1) with normal [cos, 0, -sin]
  const double incl_rad = 0.2;
  const sim::WallPose wall{1.5, incl_rad, 1.0};
  const WallContactDetector detector(wall, kReach_m);
  const double x_m = 1.0;
  const double z_m = 1.4;
  const double expected_m =
      (1.5 - (x_m + kReach_m)) * std::cos(incl_rad) - (1.0 - z_m) * std::sin(incl_rad);
  EXPECT_NEAR(detector.tipGap_m(at(x_m, z_m)), expected_m, kClosedFormTol);
}

TEST(WallContactDetector, RejectsAReachThatIsNotPositive) {
  const sim::WallPose wall{};
  EXPECT_THROW(WallContactDetector(wall, 0.0), std::invalid_argument);
  EXPECT_THROW(WallContactDetector(wall, -0.1), std::invalid_argument);
  EXPECT_THROW(WallContactDetector(wall, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
