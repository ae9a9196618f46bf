// Hover with zero errors: thrust m g, and the front/back split the plate position asks for.
#include <gtest/gtest.h>

#include <cmath>

#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/controller.hpp"
#include "aerobull/controller/vehicle_model.hpp"
#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

struct Split {
  double front_N = 0.0, back_N = 0.0;
};

Split hoverSplit(double l, Controller& c) {
  State s;
  s.plate_position_m = l;
  Reference ref;
  ref.plate_position_m = l;
  const ActuatorCommand cmd = c.update(s, ref, 0.004);
  const double kt = c.params().vehicle.rotor.kt_N_s2;
  Split split;
  for (int i = 1; i <= 8; ++i) {
    const double T = kt * cmd.rotor_speed_rad_s[i - 1] * cmd.rotor_speed_rad_s[i - 1];
    (isBackRotor(i) ? split.back_N : split.front_N) += T;
  }
  EXPECT_NEAR(cmd.tilt_rad, 0.0, test::kClosedFormTol);
  EXPECT_EQ(c.diagnostics().allocation.saturated_count, 0);
  return split;
}

TEST(Hover, ZeroErrorsGiveWeightAndEqualSplitAtPlateHome) {
  Controller c;
  const double mg = c.params().vehicle.mass.m_kg * kGravity_m_s2;
  const Split s = hoverSplit(0.0, c);
  EXPECT_NEAR(s.front_N + s.back_N, mg, test::kBalanceTol);
  EXPECT_NEAR(s.front_N, s.back_N, test::kBalanceTol);
  // the paper's hover ratio: each rotor at half of Omega_max
  State st;
  const ActuatorCommand cmd = c.update(st, Reference{}, 0.004);
  for (double w : cmd.rotor_speed_rad_s)
    EXPECT_NEAR(w / c.maxRotorSpeed_rad_s(), 0.5, test::kBalanceTol);
}

TEST(Hover, PlateForwardMovesLoadToTheFront) {
  Controller c;
  const VehicleParams& v = c.params().vehicle;
  const double mg = v.mass.m_kg * kGravity_m_s2;
  const double l = 0.18, d = comDisplacement_m(v.mass, l);
  EXPECT_NEAR(d, 0.0519, test::kPaperFourDecimalsTol_m);
  const Split s = hoverSplit(l, c);
  EXPECT_NEAR(s.front_N + s.back_N, mg, test::kBalanceTol);
  // moment balance about O_B: (T_front - T_back) L = d m g
  EXPECT_NEAR((s.front_N - s.back_N) * v.geometry.L_m, d * mg, test::kBalanceTol);
  EXPECT_GT(s.front_N, s.back_N);
}

TEST(Hover, NanStateGivesNoCommand) {
  Controller c;
  State s;
  s.p_WB_W.x() = std::nan("");
  const ActuatorCommand cmd = c.update(s, Reference{}, 0.004);
  EXPECT_TRUE(c.diagnostics().input_invalid);
  EXPECT_TRUE(std::isnan(cmd.tilt_rad));
  for (double w : cmd.rotor_speed_rad_s) EXPECT_TRUE(std::isnan(w));
}

TEST(Hover, PlateTargetBeyondLimitIsClampedAndReported) {
  Controller c;
  Reference ref;
  ref.plate_position_m = 0.25;
  const ActuatorCommand cmd = c.update(State{}, ref, 0.004);
  EXPECT_NEAR(cmd.plate_position_m, 0.18, test::kAlgebraTol);
  EXPECT_TRUE(c.diagnostics().plate_target_clamped);
}

}  // namespace
}  // namespace aerobull::controller
