// Moving the shifting-mass plate 0 -> 0.18 m in hover: the CoM walks forward by
// d = (m_S/m) l = 5.2 cm, the controller's G_ang(l) and I(l) follow the measured l, and the
// attitude stays within 2 deg throughout. Slow: the XL430 lead-screw drive moves 1 mm/s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../common/tolerances.hpp"
#include "closed_loop_support.hpp"

#include "aerobull/controller/angles.hpp"

namespace aerobull::sim {
namespace {

using test::ClosedLoop;
using test::rotationAngle_rad;

using controller::kRadToDeg;
/// Attitude within 2 deg while the plate moves.
constexpr double kAttitudeBudget_deg = aerobull::test::kPlateShiftAttitudeBudget_deg;
/// The plate must arrive: the screw drive tracks its goal to micrometres (plant test).
constexpr double kPlateArrival_m = 1e-4;
/// Time after the plate's travel at the XL430 rate to let the loops settle [s].
constexpr double kSettle_s = 5.0;

TEST(ClosedLoop, PlateShiftInHoverKeepsAttitude) {
  const PlantConfig config;
  const controller::ControllerParams params;
  ClosedLoop loop(config, params);
  controller::Reference ref;
  ref.p_W = loop.plant.trueState().p_WB_W;
  ref.plate_position_m = params.vehicle.plate_limit_m;
  const double travel_s = ref.plate_position_m / config.plate_servo.max_rate;
  double worst_attitude_rad = 0.0, worst_position_m = 0.0;
  loop.fly(ref, travel_s + kSettle_s, [&](const ClosedLoop& l) {
    const controller::State s = l.plant.trueState();
    worst_attitude_rad =
        std::max(worst_attitude_rad, rotationAngle_rad(s.R_WB, Eigen::Matrix3d::Identity()));
    worst_position_m = std::max(worst_position_m, (s.p_WB_W - ref.p_W).norm());
  });
  std::printf(
      "plate 0 -> %.2f m in %.0f s: max attitude error %.3f deg, max position error "
      "%.2f mm\n",
      ref.plate_position_m, travel_s, worst_attitude_rad * kRadToDeg, 1e3 * worst_position_m);
  EXPECT_NEAR(loop.plant.trueState().plate_position_m, ref.plate_position_m, kPlateArrival_m);
  EXPECT_LT(worst_attitude_rad * kRadToDeg, kAttitudeBudget_deg);
  // the front rotors now carry more than the back ones (moment balance about the new CoM)
  const auto& omega = loop.plant.rotorSpeeds_rad_s();
  const double front = omega[0] + omega[1] + omega[5] + omega[6];
  const double back = omega[2] + omega[3] + omega[4] + omega[7];
  EXPECT_GT(front, back);
}

}  // namespace
}  // namespace aerobull::sim
