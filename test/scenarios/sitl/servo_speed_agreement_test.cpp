// The simulator's servo models (sim/servo_model) and the hardware side's servo data (hw/) state
// the same datasheet speeds in two places, because sim/ and hw/ may not depend on each other.
// This test, which links both, keeps them equal: the plant flies the servos SITL emulates.
#include <gtest/gtest.h>

#include "../../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/hw/ax12a.hpp"
#include "aerobull/hw/plate_servo_map.hpp"
#include "aerobull/hw/tilt_servo_map.hpp"
#include "aerobull/hw/xl430.hpp"
#include "aerobull/sim/servo_model.hpp"

namespace aerobull {
namespace {

using controller::kPi;
constexpr double kSecondsPerMinute = 60.0;
// both sides compute the same product of the same constants: only round-off may differ
constexpr double kRelTol = aerobull::test::kClosedFormTol;

TEST(ServoSpeeds, PlateServoModelMovesAtTheXl430TopSpeedOnTheLeadScrew) {
  const hw::PlateServoMapParams map;
  const double hw_m_s = hw::xl430::kTopSpeed_rpm / kSecondsPerMinute * map.lead_m_per_turn;
  EXPECT_NEAR(sim::plateServoDefaults().max_rate, hw_m_s, kRelTol * hw_m_s);
}

TEST(ServoSpeeds, TiltServoModelMovesAtTheAx12aSpeedThroughTheGear) {
  const hw::TiltServoMapParams map;
  const double hw_rad_s =
      hw::ax12a::kNoLoadSpeed_rpm * 2.0 * kPi / kSecondsPerMinute / map.gear_ratio;
  EXPECT_NEAR(sim::tiltServoDefaults().max_rate, hw_rad_s, kRelTol * hw_rad_s);
}

}  // namespace
}  // namespace aerobull
