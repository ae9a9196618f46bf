// The thrust-loss and battery-sag options (sim/rotor_thrust_losses.hpp, sim/battery_model.hpp),
// each against a closed-form answer: the disc area under a rectangle vs the circular segment,
// the plate's shadow on a tilted back disc, the lower coaxial rotors' thrust, and the pack's
// operating point and the top speed it allows.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/sim/battery_model.hpp"
#include "aerobull/sim/plant.hpp"
#include "aerobull/sim/rotor_thrust_losses.hpp"
#include "sim_test_support.hpp"

namespace aerobull::sim {
namespace {

using controller::kPi;
constexpr double R = kPropRadius_m;

/// Area of the disc beyond the chord at distance d from the centre, over the disc's area.
double segmentFraction(double d) {
  return (R * R * std::acos(d / R) - d * std::sqrt(R * R - d * d)) / (kPi * R * R);
}

TEST(DiscFraction, MatchesTheDiscTheHalfTheQuarterAndTheSegment) {
  const double big = 1.0, tol = test::kDiscAreaFractionTol;
  EXPECT_NEAR(discFractionInside(R, {-big, big, -big, big}), 1.0, tol);
  EXPECT_NEAR(discFractionInside(R, {0.0, big, -big, big}), 0.5, tol);
  EXPECT_NEAR(discFractionInside(R, {0.0, big, 0.0, big}), 0.25, tol);
  EXPECT_NEAR(discFractionInside(R, {0.03, big, -big, big}), segmentFraction(0.03), tol);
  EXPECT_NEAR(discFractionInside(R, {-big, -0.05, -big, big}), segmentFraction(0.05), tol);
  EXPECT_NEAR(discFractionInside(R, {0.03, big, -big, 0.0}), 0.5 * segmentFraction(0.03), tol);
  // a rectangle inside the disc is its own area
  EXPECT_NEAR(discFractionInside(R, {-0.02, 0.05, -0.03, 0.01}), 0.07 * 0.04 / (kPi * R * R), tol);
  // outside, or empty
  EXPECT_EQ(discFractionInside(R, {R, big, -big, big}), 0.0);
  EXPECT_EQ(discFractionInside(R, {0.0, 0.0, -big, big}), 0.0);
}

TEST(PlateShadow, ProjectsAlongTheTiltedAxisAndKeepsOnlyTheUpstreamPart) {
  const double a = kPi / 4;
  const Eigen::Vector3d centre(-0.138, 0.225, 0.0), axis(std::sin(a), 0.0, std::cos(a));
  // top face 2 cm above the disc plane's centre, x in [-0.1, 0.1], y in [-0.06, 0.06]
  const Eigen::Vector3d plate(0.0, 0.0, 0.02);
  const DiscPlaneRect r = plateShadowOnDisc(centre, axis, plate, 0.1, 0.06);
  const double tol = test::kDiscPlaneTol_m;
  EXPECT_NEAR(r.u0, (0.038 - 0.02) * std::cos(a), tol);
  EXPECT_NEAR(r.u1, (0.238 - 0.02) * std::cos(a), tol);
  EXPECT_NEAR(r.v0, -0.285, tol);
  EXPECT_NEAR(r.v1, -0.165, tol);
  // beside the disc (|v| > R): no shadow, the model's 0.12 m plate
  EXPECT_EQ(discFractionInside(R, r), 0.0);
  // a plate wholly behind the disc plane (the wake side) casts no shadow upstream
  const DiscPlaneRect behind =
      plateShadowOnDisc(centre, axis, Eigen::Vector3d(-0.4, 0, 0.02), 0.05, 0.06);
  EXPECT_EQ(discFractionInside(R, behind), 0.0);
}

/// A plant whose rotors hold speed omega at reset (tilt, plate and options as given).
Plant plantAt(const PlantConfig& config, double tilt_rad, double plate_m) {
  Plant plant(defaultScenePath(), config);
  InitialState initial;
  initial.tilt_rad = tilt_rad;
  initial.plate_position_m = plate_m;
  plant.reset(initial);
  return plant;
}

TEST(PlateInflow, TheModelsPlateLiesBesideTheBackDiscsAtEveryPositionAndTilt) {
  PlantConfig config;
  config.thrust_losses.plate_inflow_loss = 1.0;
  for (const double l : {0.0, 0.1, 0.218}) {
    for (const double deg : {-90.0, -45.0, 0.0, 30.0, 49.0, 61.5, 90.0}) {
      Plant plant = plantAt(config, deg * controller::kDegToRad, l);
      for (double f : plant.thrustLosses().factors()) EXPECT_EQ(f, 1.0) << l << " " << deg;
    }
  }
}

TEST(PlateInflow, AWidePlateShadowsHalfASegmentOfEachBackDisc) {
  // 0.45 m wide plate at l = 0, tilt 45 deg: the face (2 cm above the disc centres) projects to
  // u >= (0.038 - 0.02) cos 45 deg and covers the inner half (v toward the body) of each disc
  PlantConfig config;
  config.thrust_losses.plate_inflow_loss = 0.6;
  config.thrust_losses.plate_width_m = 0.45;
  Plant plant = plantAt(config, kPi / 4, 0.0);
  const double shadow = 0.5 * segmentFraction(0.018 * std::cos(kPi / 4));
  const auto& losses = plant.thrustLosses();
  for (int rotor = 1; rotor <= 8; ++rotor) {
    const auto i = static_cast<std::size_t>(rotor - 1);
    const double expected = isBackRotor(rotor) ? 1.0 - 0.6 * shadow : 1.0;
    EXPECT_NEAR(losses.factors()[i], expected, test::kThrustFactorTol) << rotor;
    EXPECT_NEAR(losses.shadowFractions()[i], isBackRotor(rotor) ? shadow : 0.0,
                test::kDiscAreaFractionTol)
        << rotor;
    const double w = plant.rotorSpeeds_rad_s()[i];
    EXPECT_NEAR(plant.rotorThrust_N(rotor), config.vehicle.rotor.kt_N_s2 * w * w * expected,
                test::kThrustFactorTol * 10.0)
        << rotor;
    EXPECT_NEAR(plant.data()->ctrl[i], plant.rotorThrust_N(rotor), test::kThrustFactorTol * 10.0);
  }
  // the shadow moves away with the plate: at l = 0.218 the face starts at u = 0.225 cos 45 deg
  Plant forward = plantAt(config, kPi / 4, 0.218);
  EXPECT_EQ(forward.thrustLosses().shadowFractions()[2], 0.0);
}

TEST(CoaxialLoss, LowerRotorsGiveTheirRatioOfThrustAndTheRestIsUntouched) {
  PlantConfig config;
  config.thrust_losses.coaxial_lower_thrust_ratio = 0.7;
  Plant plant = plantAt(config, 0.0, 0.0);
  const double kt = config.vehicle.rotor.kt_N_s2;
  for (int rotor = 1; rotor <= 8; ++rotor) {
    const double w = plant.rotorSpeeds_rad_s()[static_cast<std::size_t>(rotor - 1)];
    EXPECT_NEAR(plant.rotorThrust_N(rotor), kt * w * w * (rotor >= 5 ? 0.7 : 1.0),
                test::kThrustFactorTol * 10.0)
        << rotor;
  }
  // the MJCF actuators deliver it: total thrust 4 (1 + 0.7) k_t Omega_hover^2 = 0.85 m g
  double total_N = 0.0;
  for (int a = 0; a < 8; ++a) total_N += plant.data()->actuator_force[a];
  EXPECT_NEAR(total_N / (plant.totalMass_kg() * controller::kGravity_m_s2), 0.85,
              test::kThrustFactorTol * 10.0);
}

TEST(CoaxialLoss, RefusesARatioOutsideItsBounds) {
  PlantConfig config;
  config.thrust_losses.coaxial_lower_thrust_ratio = 0.4;
  EXPECT_THROW(Plant(defaultScenePath(), config), std::invalid_argument);
  config.thrust_losses.coaxial_lower_thrust_ratio = 1.1;
  EXPECT_THROW(Plant(defaultScenePath(), config), std::invalid_argument);
}

// The pack's operating point from first principles: P = sum k_b Omega^3 / eta = I (V - R I).
struct Pack {
  double R_Ohm, V_oc, eta, kb;
  double current(double omega, int rotors = 8) const {
    const double P = rotors * kb * omega * omega * omega / eta;
    return (V_oc - std::sqrt(V_oc * V_oc - 4.0 * R_Ohm * P)) / (2.0 * R_Ohm);
  }
  double voltage(double omega) const { return V_oc - R_Ohm * current(omega); }
};

TEST(BatterySag, CurrentAndVoltageAreThePacksOperatingPoint) {
  const controller::RotorParams rotor;
  BatteryParams params;
  params.internal_resistance_Ohm = 0.04;
  params.open_circuit_voltage_V = 14.8;
  BatteryModel battery;
  battery.configure(params, rotor.kt_N_s2, rotor.kb_over_kt_m, 575.0);
  const Pack pack{0.04, 14.8, params.propulsion_efficiency, rotor.kb_over_kt_m * rotor.kt_N_s2};
  EXPECT_NEAR(battery.hoverCurrent_A(), pack.current(575.0), test::kBatteryCurrentTol_A);
  controller::RotorArray speeds;
  speeds.fill(700.0);
  const double I = battery.current_A(speeds);
  EXPECT_NEAR(I, pack.current(700.0), test::kBatteryCurrentTol_A);
  EXPECT_NEAR(battery.speedLimitScale(speeds), pack.voltage(700.0) / pack.voltage(575.0),
              test::kThrustFactorTol);
  // lighter than hover: the ceiling stays the nominal one
  speeds.fill(400.0);
  EXPECT_EQ(battery.speedLimitScale(speeds), 1.0);
  // a pack that cannot deliver the hover power is refused, naming both keys
  params.internal_resistance_Ohm = 0.08;
  params.open_circuit_voltage_V = 14.0;
  try {
    battery.configure(params, rotor.kt_N_s2, rotor.kb_over_kt_m, 575.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("battery_resistance_Ohm"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("battery_voltage_V"), std::string::npos);
  }
}

TEST(BatterySag, RotorsCommandedFlatOutSettleAtTheSaggedTopSpeed) {
  PlantConfig config;
  config.battery.internal_resistance_Ohm = 0.04;
  config.battery.open_circuit_voltage_V = 14.8;
  Plant plant(defaultScenePath(), config);
  controller::ActuatorCommand full;
  full.tilt_rad = 0.0;
  full.plate_position_m = 0.0;
  full.rotor_speed_rad_s.fill(5000.0);
  for (int k = 0; k < 500; ++k) plant.step(full);  // 2 s: the vehicle climbs, nothing else
  // independent fixed point Omega = Omega_max V(Omega) / V(Omega_hover), by bisection
  const controller::RotorParams& rotor = config.vehicle.rotor;
  const Pack pack{0.04, 14.8, config.battery.propulsion_efficiency,
                  rotor.kb_over_kt_m * rotor.kt_N_s2};
  const double omega_max = plant.maxRotorSpeed_rad_s();
  const double hover =
      std::sqrt(plant.totalMass_kg() * controller::kGravity_m_s2 / (8.0 * rotor.kt_N_s2));
  double lo = hover, hi = omega_max;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (omega_max * pack.voltage(mid) / pack.voltage(hover) > mid ? lo : hi) = mid;
  }
  for (double w : plant.rotorSpeeds_rad_s()) EXPECT_NEAR(w, lo, test::kSagFixedPointTol_rad_s);
  EXPECT_LT(lo, 0.9 * omega_max);  // the sag is real: over 10 % of the top speed
  EXPECT_NEAR(plant.rotorSpeedLimit_rad_s(), lo, test::kSagFixedPointTol_rad_s);
}

}  // namespace
}  // namespace aerobull::sim
