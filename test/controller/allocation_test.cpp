// Allocation: H(alpha) against hand-derived columns, the tilt formula, bounded solutions.
#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tolerances.hpp"

namespace aerobull::controller {
namespace {

constexpr double kDeg = kDegToRad;

// The paper's rotor layout written out by hand (not through rotorPosition_B): x sign (front
// +), y sign (2,7,3,8 at +W), drag sign (-1)^i.
struct RotorRow {
  int id;
  double x_sign, y_sign, drag_sign;
  bool back;
};
constexpr RotorRow kLayout[8] = {
    {1, +1, -1, -1, false}, {2, +1, +1, +1, false}, {3, -1, +1, -1, true},  {4, -1, -1, +1, true},
    {5, -1, -1, -1, true},  {6, +1, -1, +1, false}, {7, +1, +1, -1, false}, {8, -1, +1, +1, true},
};

class AllocationMatrixByHand : public ::testing::TestWithParam<double> {};

TEST_P(AllocationMatrixByHand, ColumnsMatchPaperEquations) {
  const VehicleGeometry g;
  const RotorParams r;
  const double alpha = GetParam() * kDeg;
  const double s = std::sin(alpha), c = std::cos(alpha), cb = r.kb_over_kt_m;
  const AllocationMatrix H = allocationMatrix(g, r, alpha);
  for (const RotorRow& row : kLayout) {
    Eigen::Matrix<double, 6, 1> expected;
    const double y = row.y_sign * g.W_m, tau = row.drag_sign * cb;
    if (row.back) {
      // paper eqs. f_a, t_a per unit thrust: F = [s, 0, c]; Gamma1 = y c + tau s,
      // Gamma2 = L c, Gamma3 = -y s + tau c
      expected << s, 0, c, y * c + tau * s, g.L_m * c, -y * s + tau * c;
    } else {
      // F = [0, 0, 1]; Gamma1 = y, Gamma2 = -L, Gamma3 = tau
      expected << 0, 0, 1, y, -g.L_m, tau;
    }
    expected *= r.kt_N_s2;
    EXPECT_LT((H.col(row.id - 1) - expected).norm(), r.kt_N_s2 * test::kAlgebraTol)
        << "rotor " << row.id << " at alpha " << GetParam() << " deg";
  }
  EXPECT_NEAR(H.row(1).norm(), 0.0, test::kExactTol) << "no actuation along y_B";
}

INSTANTIATE_TEST_SUITE_P(Tilts, AllocationMatrixByHand,
                         ::testing::Values(0.0, 30.0, -30.0, 90.0, -90.0));

TEST(DesiredTilt, LevelHoverAndLimits) {
  const VehicleGeometry g;
  bool clamped = true;
  EXPECT_NEAR(desiredTilt_rad(g, 0.0, 30.6, 0.0, &clamped), 0.0, test::kAlgebraTol);
  EXPECT_FALSE(clamped);
  // pure forward force with the back rotors carrying no weight: tilt 90 deg
  EXPECT_NEAR(desiredTilt_rad(g, 10.0, 30.6, -30.6 * g.L_m, &clamped), kPi / 2,
              test::kClosedFormTol);
  // back rotors asked to push down while pushing forward: beyond 90 deg, clamped
  EXPECT_NEAR(desiredTilt_rad(g, 10.0, 30.6, -2 * 30.6 * g.L_m, &clamped), kPi / 2,
              test::kClosedFormTol);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(desiredTilt_rad(g, -10.0, 30.6, -2 * 30.6 * g.L_m, &clamped), -kPi / 2,
              test::kClosedFormTol);
  EXPECT_TRUE(clamped);
}

struct Bounds {
  double lo, hi;
};
Bounds paperBounds() {
  const double w_max = maxRotorSpeed_rad_s(VehicleMass{}, RotorParams{});
  return {0.0, w_max * w_max};
}

TEST(Allocation, ReproducesFeasibleWrenchesAndTiltIsConsistent) {
  const VehicleGeometry g;
  const RotorParams r;
  const Bounds b = paperBounds();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> F1(-15.0, 15.0), F3(15.0, 45.0), torque(-0.8, 0.8);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    Wrench w;
    w << F1(rng), 0.0, F3(rng), torque(rng), torque(rng), torque(rng) * 0.3;
    const double alpha = desiredTilt_rad(g, w[0], w[2], w[4]);
    const AllocationMatrix H = allocationMatrix(g, r, alpha);
    const AllocationResult a = allocate(H, w, b.lo, b.hi);
    if (a.saturated_count > 0) continue;  // infeasible ones are covered by the KKT test
    ++checked;
    EXPECT_LT(a.wrench_residual.norm(), test::kWrenchAbsTol_N) << "sample " << k;
    // the tilt formula splits the load so that the back rotors' horizontal thrust is F1*
    double back_x = 0.0, back_z = 0.0;
    for (int i : {3, 4, 5, 8}) {
      back_x += r.kt_N_s2 * a.lambda_rad2_s2[i - 1] * std::sin(alpha);
      back_z += r.kt_N_s2 * a.lambda_rad2_s2[i - 1] * std::cos(alpha);
    }
    EXPECT_NEAR(back_x, w[0], test::kWrenchAbsTol_N);
    EXPECT_NEAR(back_z, (w[2] * g.L_m + w[4]) / (2 * g.L_m), test::kBackThrustSplitTol_N);
  }
  EXPECT_GT(checked, 1500) << "the random wrenches should mostly be feasible";
}

// Box-constrained least squares optimality: gradient g = H^T (H lambda - w) is ~0 on free
// rotors, >= 0 on rotors at the lower bound and <= 0 at the upper bound.
void expectKkt(const AllocationMatrix& H, const Wrench& w, const AllocationResult& a,
               const Bounds& b, int sample) {
  const Eigen::Matrix<double, 8, 1> grad = H.transpose() * a.wrench_residual;
  const double scale = (H.transpose() * w).cwiseAbs().maxCoeff() + 1e-30;
  for (int i = 0; i < 8; ++i) {
    const double l = a.lambda_rad2_s2[i];
    EXPECT_GE(l, b.lo);
    EXPECT_LE(l, b.hi);
    switch (a.saturation[i]) {
      case RotorSaturation::kNone:
        EXPECT_LT(std::abs(grad[i]) / scale, test::kGradRelTol)
            << "free rotor " << i + 1 << " s" << sample;
        break;
      case RotorSaturation::kLow:
        EXPECT_GT(grad[i] / scale, -test::kGradRelTol) << "low rotor " << i + 1 << " s" << sample;
        break;
      case RotorSaturation::kHigh:
        EXPECT_LT(grad[i] / scale, test::kGradRelTol) << "high rotor " << i + 1 << " s" << sample;
        break;
    }
  }
}

TEST(Allocation, NegativeSquaredSpeedsAreBoundedAndReported) {
  // a large yaw torque with little thrust: the pseudo-inverse asks some rotors to spin
  // "negatively", which the paper's claim of guaranteed positive values does not cover
  const VehicleGeometry g;
  const RotorParams r;
  const Bounds b = paperBounds();
  const AllocationMatrix H = allocationMatrix(g, r, 0.0);
  Wrench w;
  w << 0.0, 0.0, 10.0, 0.0, 0.0, 1.5;
  const AllocationResult a = allocate(H, w, b.lo, b.hi);
  EXPECT_LT(a.lambda_unbounded_rad2_s2.minCoeff(), 0.0) << "case must exercise the bound";
  EXPECT_GT(a.saturated_count, 0);
  EXPECT_GE(a.lambda_rad2_s2.minCoeff(), 0.0);
  expectKkt(H, w, a, b, 0);
  // the least-squares trade-off gives up the yaw torque that drag alone cannot make (drag
  // torque is 0.0277 m x thrust), while the thrust moves by less than 1 %
  const Wrench achieved = H * a.lambda_rad2_s2;
  EXPECT_NEAR(achieved[2], 10.0, test::kThrustTradeOffTol_N);
  EXPECT_LT(achieved[5], 1.5);
  EXPECT_GT(std::abs(a.wrench_residual[5]), 10 * std::abs(a.wrench_residual[2]));
}

TEST(Allocation, ThrustAboveMaximumSaturatesHigh) {
  const VehicleGeometry g;
  const RotorParams r;
  const Bounds b = paperBounds();
  const AllocationMatrix H = allocationMatrix(g, r, 0.0);
  Wrench w;
  w << 0.0, 0.0, 8 * r.kt_N_s2 * b.hi * 1.2, 0.0, 0.0, 0.0;
  const AllocationResult a = allocate(H, w, b.lo, b.hi);
  EXPECT_EQ(a.saturated_count, 8);
  for (auto s : a.saturation) EXPECT_EQ(s, RotorSaturation::kHigh);
  EXPECT_NEAR(a.lambda_rad2_s2.minCoeff(), b.hi, b.hi * test::kAlgebraTol);
}

TEST(Allocation, RandomInfeasibleWrenchesMeetOptimality) {
  const VehicleGeometry g;
  const RotorParams r;
  const Bounds b = paperBounds();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> F1(-60.0, 60.0), F3(-20.0, 140.0), torque(-8.0, 8.0),
      tilt(-kPi / 2, kPi / 2);
  int saturated_samples = 0;
  for (int k = 0; k < 1000; ++k) {
    Wrench w;
    w << F1(rng), 0.0, F3(rng), torque(rng), torque(rng), torque(rng) * 0.3;
    const AllocationMatrix H = allocationMatrix(g, r, tilt(rng));
    const AllocationResult a = allocate(H, w, b.lo, b.hi);
    // the optimality check says something about the bounds only where one binds: the feasible
    // samples are the exact-reproduction test's
    if (a.saturated_count == 0) continue;
    ++saturated_samples;
    // the unbounded solution left the box, and a rotor reported saturated sits on its bound
    const bool unbounded_outside = a.lambda_unbounded_rad2_s2.minCoeff() < b.lo ||
                                   a.lambda_unbounded_rad2_s2.maxCoeff() > b.hi;
    EXPECT_TRUE(unbounded_outside) << "sample " << k << " reports saturation inside the box";
    int active = 0;
    for (int i = 0; i < 8; ++i) {
      const double l = a.lambda_rad2_s2[i];
      if (a.saturation[i] == RotorSaturation::kLow &&
          std::abs(l - b.lo) <= b.hi * test::kAlgebraTol) {
        ++active;
      }
      if (a.saturation[i] == RotorSaturation::kHigh &&
          std::abs(l - b.hi) <= b.hi * test::kAlgebraTol) {
        ++active;
      }
    }
    EXPECT_GE(active, 1) << "sample " << k << ": no bound active";
    expectKkt(H, w, a, b, k);
  }
  // the ranges reach well past the feasible set (forces to 140 N, torques to 8 N m): most
  // samples must saturate (975 of 1000 with this seed), or this test checks little
  EXPECT_GT(saturated_samples, 500);
}

}  // namespace
}  // namespace aerobull::controller
