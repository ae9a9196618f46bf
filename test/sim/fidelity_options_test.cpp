// The plant's fidelity options, each alone against an answer known in closed form: the geometry
// offsets (tip height, hinge height, thrust points off the hinge), the AX-12A tilt drive's torque
// law with its dead zone, the mocap-differenced velocity, the rotors' real top speed, stick-slip.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/sim/estimator_model.hpp"
#include "aerobull/sim/geometry_offsets.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/plant.hpp"
#include "aerobull/sim/stick_slip_friction.hpp"
#include "aerobull/sim/tilt_drive_model.hpp"
#include "sim_test_support.hpp"

namespace aerobull::sim {
namespace {

using aerobull::test::kDiscreteResponseTol_m_s;
using aerobull::test::kKinematicsTol;
using aerobull::test::kSettledAngleTol_rad;

using controller::kPi;
constexpr double kDt_s = 0.001;

struct LoadedVehicle {
  ModelPtr model = loadModel(vehicleModelPath());
  DataPtr data = makeData(model.get());
  int id(mjtObj type, const char* name) const { return mj_name2id(model.get(), type, name); }
};

TEST(GeometryOffsets, TipAtItsHeightAndTheCoMStaysAtOB) {
  LoadedVehicle v;
  GeometryOffsets offsets;
  offsets.ee_tip_height_m = 0.07;
  offsets.hinge_height_m = -0.02;
  applyGeometryOffsets(v.model.get(), v.data.get(), offsets);
  mj_forward(v.model.get(), v.data.get());
  const mjData* d = v.data.get();
  const int base = v.id(mjOBJ_BODY, names::kBaseBody);
  const int tip = v.id(mjOBJ_SITE, names::kEeContactSite);
  const int tilt = v.id(mjOBJ_BODY, names::kTiltBody);
  const double base_z = d->xpos[3 * base + 2];
  EXPECT_NEAR(d->site_xpos[3 * tip + 2] - base_z, 0.07, kKinematicsTol);
  EXPECT_NEAR(d->xpos[3 * tilt + 2] - base_z, -0.02, kKinematicsTol);
  // the base's CoM moved down by what the plunger and the tilting assembly moved up
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(d->subtree_com[3 * base + k], d->xpos[3 * base + k], kKinematicsTol) << k;
  }
}

TEST(GeometryOffsets, APushAtTheRaisedTipPitchesByPTimesH) {
  LoadedVehicle v;
  const double h_m = 0.07, push_N = 20.0;
  GeometryOffsets offsets;
  offsets.ee_tip_height_m = h_m;
  applyGeometryOffsets(v.model.get(), v.data.get(), offsets);
  mj_forward(v.model.get(), v.data.get());
  mjData* d = v.data.get();
  const int tip = v.id(mjOBJ_SITE, names::kEeContactSite);
  const int ee = v.id(mjOBJ_BODY, names::kEeBody);
  const int root = v.id(mjOBJ_JOINT, names::kRootJoint);
  // the wall's reaction -P x_B at the tip; level vehicle, so body and world axes agree
  mjtNum force[3] = {-push_N, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
  mjtNum point[3] = {d->site_xpos[3 * tip], d->site_xpos[3 * tip + 1], d->site_xpos[3 * tip + 2]};
  mj_applyFT(v.model.get(), d, force, torque, point, ee, d->qfrc_applied);
  // (r x F)_y about O_B = z F_x - x F_z = h (-P): the nose-up moment of the paper's "momentum arm"
  const int pitch_dof = v.model->jnt_dofadr[root] + 4;
  EXPECT_NEAR(d->qfrc_applied[pitch_dof], -push_N * h_m, kKinematicsTol);
}

TEST(GeometryOffsets, ThrustOffTheHingeAxisLoadsTheHinge) {
  LoadedVehicle v;
  const double e_m = 0.02, thrust_N = 6.0;
  GeometryOffsets offsets;
  offsets.back_thrust_offset_m = e_m;
  applyGeometryOffsets(v.model.get(), v.data.get(), offsets);
  const int rotor3 = v.id(mjOBJ_ACTUATOR, names::kRotors[2]);
  const int tilt_dof = v.model->jnt_dofadr[v.id(mjOBJ_JOINT, names::kTiltJoint)];
  v.data->ctrl[rotor3] = thrust_N;
  mj_forward(v.model.get(), v.data.get());
  // thrust T along z_tilt at x_tilt = e: (r x F)_y = -e T about the hinge
  EXPECT_NEAR(v.data->qfrc_actuator[tilt_dof], -e_m * thrust_N, kKinematicsTol);
}

TEST(GeometryOffsets, RefusesOffsetsBeyondTheAirframe) {
  LoadedVehicle v;
  GeometryOffsets offsets;
  offsets.ee_tip_height_m = bounds::kVerticalOffset_m * 1.01;
  EXPECT_THROW(applyGeometryOffsets(v.model.get(), v.data.get(), offsets), std::invalid_argument);
  offsets = {};
  offsets.back_thrust_offset_m = -bounds::kThrustOffset_m * 1.01;
  EXPECT_THROW(applyGeometryOffsets(v.model.get(), v.data.get(), offsets), std::invalid_argument);
  offsets = {};
  offsets.hinge_height_m = std::nan("");
  EXPECT_THROW(applyGeometryOffsets(v.model.get(), v.data.get(), offsets), std::invalid_argument);
}

TEST(TiltDrive, DeadZoneThenPLawWithBackEmfDampingAndStall) {
  TiltDriveParams p;
  p.compliance_margin_rad = 0.005;
  p.backlash_rad = 0.010;
  const TiltDrive drive(p);
  const double dz = 0.005 + 0.010 / 2.0;
  EXPECT_DOUBLE_EQ(drive.deadZone_rad(), dz);
  EXPECT_EQ(drive.torque_Nm(dz * 0.99, 0.0, 0.0), 0.0);
  EXPECT_EQ(drive.torque_Nm(-dz * 0.99, 0.0, 5.0), 0.0);  // no damping while disengaged
  EXPECT_NEAR(drive.torque_Nm(dz + 0.02, 0.0, 0.0), p.stiffness_Nm_per_rad * 0.02,
              test::kDriveTorqueTol_Nm);
  EXPECT_NEAR(drive.torque_Nm(-dz - 0.02, 0.0, 0.1),
              -p.stiffness_Nm_per_rad * 0.02 - p.damping_Nm_s_per_rad * 0.1,
              test::kDriveTorqueTol_Nm);
  EXPECT_DOUBLE_EQ(drive.torque_Nm(1.0, 0.0, 0.0), p.stall_torque_Nm);
  EXPECT_DOUBLE_EQ(drive.torque_Nm(-1.0, 0.0, 0.0), -p.stall_torque_Nm);
}

TEST(TiltDrive, GoalsRoundToTheServosResolution) {
  const TiltDrive drive;  // 300 deg / 1024
  const double unit = 300.0 / 1024.0 * kPi / 180.0;
  EXPECT_NEAR(drive.quantizedGoal_rad(0.4 * unit), 0.0, test::kQuantizedZeroTol_rad);
  EXPECT_NEAR(drive.quantizedGoal_rad(0.6 * unit), unit, test::kTypedResolutionTol_rad_per_step);
  const double steps = 10.0;
  EXPECT_NEAR(drive.quantizedGoal_rad(-(steps + 0.4) * unit), -steps * unit,
              steps * test::kTypedResolutionTol_rad_per_step);
  TiltDriveParams bad;
  bad.backlash_rad = -0.001;
  EXPECT_THROW(TiltDrive{bad}, std::invalid_argument);
}

// A hinge with the tilting assembly's inertia, a constant load torque, the drive holding goal 0:
// it settles where the P law beyond the dead zone balances the load,
// theta = -(dead zone + load / stiffness).
TEST(TiltDrive, ALoadedHingeSettlesBeyondTheDeadZone) {
  const char* mjcf = R"(<mujoco><option timestep="0.001"/><worldbody><body>
      <joint name="hinge" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.32" diaginertia="0.0155 0.0008 0.0149"/></body></worldbody>
      <actuator><motor joint="hinge" gear="1"/></actuator></mujoco>)";
  ModelPtr model = loadModel(test::writeTempFile("tilt_hinge.xml", mjcf));
  DataPtr data = makeData(model.get());
  const TiltDrive drive;  // datasheet defaults, 0.5 deg backlash
  const double load_Nm = 0.2;
  for (int k = 0; k < 2000; ++k) {
    data->qfrc_applied[0] = load_Nm;
    data->ctrl[0] = drive.torque_Nm(0.0, data->qpos[0], data->qvel[0]);
    mj_step(model.get(), data.get());
  }
  const double expected =
      drive.deadZone_rad() + load_Nm / TiltDrive{}.params().stiffness_Nm_per_rad;
  EXPECT_NEAR(data->qpos[0], expected, kSettledAngleTol_rad);
}

// p = A sin(w t) sampled at 125 Hz (every 8 physics steps), differenced and low-passed:
// v_k = Re{ H(e^{jwT}) A w ... } with H(z) = (1 - z^-1) / T * b / (1 - (1 - b) z^-1),
// b = 1 - exp(-2 pi f_c T). Compared at the physics steps where a new sample lands.
TEST(MocapVelocity, MatchesTheDiscreteTransferFunction) {
  EstimatorParams params;
  params.noise_enabled = false;
  params.latency_enabled = false;
  params.mocap_velocity = true;
  params.mocap_rate_Hz = 125.0;
  params.velocity_filter_cutoff_Hz = 20.0;
  EstimatorModel estimator;
  estimator.configure(params, kDt_s);
  const double A_m = 0.01, w_rad_s = 2.0 * kPi * 3.0, T_s = 1.0 / 125.0;
  auto truthAt = [&](int n) {
    controller::State s;
    s.p_WB_W = Eigen::Vector3d(A_m * std::sin(w_rad_s * n * kDt_s), 0.0, 1.0);
    s.v_WB_W = Eigen::Vector3d(A_m * w_rad_s * std::cos(w_rad_s * n * kDt_s), 0.0, 0.0);
    return s;
  };
  estimator.reset(truthAt(0), 1);
  const double b = 1.0 - std::exp(-2.0 * kPi * 20.0 * T_s);
  const std::complex<double> z = std::polar(1.0, w_rad_s * T_s);
  const std::complex<double> H = (1.0 - 1.0 / z) / T_s * b / (1.0 - (1.0 - b) / z);
  int compared = 0;
  for (int n = 1; n <= 4000; ++n) {
    estimator.push(truthAt(n));
    if (n % 8 != 0 || n < 2000) continue;
    // the response to A sin(w t) is A |H| sin(w t + arg H)
    const double expected = A_m * std::abs(H) * std::sin(w_rad_s * n * kDt_s + std::arg(H));
    EXPECT_NEAR(estimator.estimate(0.0, 0.0).v_WB_W.x(), expected, kDiscreteResponseTol_m_s) << n;
    ++compared;
  }
  EXPECT_EQ(compared, 251);  // samples at 2000, 2008, ..., 4000 ms
  // and the answer is not the truth: the filter lags it (about 11 deg at 3 Hz)
  EXPECT_GT(std::abs(std::arg(H / std::complex<double>(0.0, w_rad_s))), 0.1);
}

TEST(MocapVelocity, NoiseStdIsTheDifferencedAndFilteredPositionNoise) {
  EstimatorParams params;
  params.latency_enabled = false;
  params.mocap_velocity = true;
  params.mocap_rate_Hz = 125.0;  // 8 physics steps: the sample spacing is exact
  params.velocity_filter_cutoff_Hz = 20.0;
  params.position_noise_m = 0.0005;
  EstimatorModel estimator;
  estimator.configure(params, kDt_s);
  const controller::State at_rest;
  estimator.reset(at_rest, 7);
  constexpr int kSamples = 20000;
  double sum = 0.0, sum_sq = 0.0;
  for (int n = 1; n <= 8 * kSamples; ++n) {
    estimator.push(at_rest);
    if (n % 8 != 0) continue;
    const double v = estimator.estimate(0.0, 0.0).v_WB_W.x();
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / kSamples;
  const double std_m_s = std::sqrt(sum_sq / kSamples - mean * mean);
  const double expected_m_s = velocityNoiseStd_m_s(params);
  // 0.5 mm at 125 Hz through 20 Hz: a = exp(-2 pi 20 / 125) = 0.366, 0.048 m/s
  EXPECT_NEAR(std_m_s / expected_m_s, 1.0, aerobull::test::kNoiseStdRelTol);
  // the delayed true velocity's noise is its own parameter
  params.mocap_velocity = false;
  EXPECT_EQ(velocityNoiseStd_m_s(params), params.velocity_noise_m_s);
}

TEST(MocapVelocity, HoldsThePoseBetweenSamplesAndRejectsRatesOutOfBounds) {
  EstimatorParams params;
  params.noise_enabled = false;
  params.latency_enabled = false;
  params.mocap_velocity = true;
  params.mocap_rate_Hz = 125.0;
  EstimatorModel estimator;
  estimator.configure(params, kDt_s);
  controller::State s;
  estimator.reset(s, 1);
  for (int n = 1; n <= 7; ++n) {
    s.p_WB_W.x() = n * 1e-3;
    estimator.push(s);
    EXPECT_EQ(estimator.estimate(0.0, 0.0).p_WB_W.x(), 0.0) << n;  // no new sample yet
  }
  s.p_WB_W.x() = 8e-3;
  estimator.push(s);
  EXPECT_NEAR(estimator.estimate(0.0, 0.0).p_WB_W.x(), 8e-3, test::kReplayedSampleTol);
  params.mocap_rate_Hz = bounds::kMaxMocapRate_Hz + 1.0;
  EXPECT_THROW(estimator.configure(params, kDt_s), std::invalid_argument);
}

TEST(RotorTopSpeed, PlantClampsAtItsOwnMaximum) {
  PlantConfig config;
  config.vehicle.rotor.hover_speed_ratio = 0.707;
  Plant plant(defaultScenePath(), config);
  const double hover_rad_s = std::sqrt(config.vehicle.mass.m_kg * controller::kGravity_m_s2 /
                                       (8.0 * config.vehicle.rotor.kt_N_s2));
  EXPECT_NEAR(plant.maxRotorSpeed_rad_s(), hover_rad_s / 0.707, test::kRotorTopSpeedTol_rad_s);
  controller::ActuatorCommand full;
  full.tilt_rad = 0.0;
  full.plate_position_m = 0.0;
  full.rotor_speed_rad_s.fill(2000.0);
  for (int k = 0; k < 100; ++k) plant.step(full);
  for (double w : plant.rotorSpeeds_rad_s()) EXPECT_LE(w, plant.maxRotorSpeed_rad_s());
}

// A 3.12 kg ball (the vehicle behind its EE tip: tangential motion moves the whole vehicle)
// pressed on a vertical wall with N = 10 N, no gravity, pulled along
// the wall by a force that ramps at 2 N/s: it breaks away when the pull reaches mu_s N (the
// analytic slip threshold of Coulomb friction); once sliding, a pull between mu_k N and mu_s N
// keeps it sliding, while the same pull on a ball that never slid leaves it stuck.
struct BallOnWall {
  static constexpr const char* kMjcf = R"(<mujoco><option timestep="0.001" gravity="0 0 0"/>
      <worldbody><geom name="wall" type="box" pos="0.05 0 0" size="0.01 1 1"/>
      <body name="ball" pos="0.028 0 0"><joint type="slide" axis="1 0 0"/>
        <joint name="up" type="slide" axis="0 0 1"/>
        <geom name="tip" type="sphere" size="0.012" mass="3.12"/></body></worldbody>
      <contact><pair geom1="tip" geom2="wall" condim="3" friction="1 1"
        solref="0.004 1" solimp="0.95 0.99 0.001"/></contact></mujoco>)";
  ModelPtr model = loadModel(test::writeTempFile("ball_on_wall.xml", kMjcf));
  DataPtr data = makeData(model.get());
  StickSlipFriction friction;
  explicit BallOnWall(const StickSlipParams& params) {
    friction.configure(model.get(), mj_name2id(model.get(), mjOBJ_GEOM, "tip"),
                       mj_name2id(model.get(), mjOBJ_GEOM, "wall"), params);
  }
  /// One step with normal force N toward the wall and tangential pull F (along z).
  void step(double normal_N, double pull_N) {
    data->qfrc_applied[0] = normal_N;
    data->qfrc_applied[1] = pull_N;
    friction.update(model.get(), data.get());
    mj_step(model.get(), data.get());
  }
  double upSpeed_m_s() const { return data->qvel[1]; }
};

TEST(StickSlip, BreaksAwayAtTheStaticThresholdAndSlidesOnAboveTheKineticOne) {
  StickSlipParams params;
  params.enabled = true;  // mu_s 1.2, mu_k 0.8
  const double normal_N = 10.0;
  BallOnWall ball(params);
  for (int k = 0; k < 300; ++k) ball.step(normal_N, 0.0);  // settle onto the wall
  ASSERT_FALSE(ball.friction.sliding());
  double breakaway_N = std::nan("");
  for (int k = 1; k <= 10000 && std::isnan(breakaway_N); ++k) {
    const double pull_N = 0.002 * k;  // 2 N/s
    ball.step(normal_N, pull_N);
    if (ball.friction.sliding()) breakaway_N = pull_N;
  }
  EXPECT_NEAR(breakaway_N, params.static_coefficient * normal_N,
              aerobull::test::kBreakawayRelTol * params.static_coefficient * normal_N);
  // sliding: a pull midway between the kinetic and the static limit keeps it going
  const double midway_N = 0.5 * (params.static_coefficient + params.kinetic_coefficient) * normal_N;
  for (int k = 0; k < 500; ++k) ball.step(normal_N, midway_N);
  EXPECT_TRUE(ball.friction.sliding());
  EXPECT_GT(ball.upSpeed_m_s(), params.slip_speed_m_s);
  // stuck: the same pull from rest never breaks it away
  BallOnWall fresh(params);
  for (int k = 0; k < 300; ++k) fresh.step(normal_N, 0.0);
  for (int k = 0; k < 2000; ++k) fresh.step(normal_N, midway_N);
  EXPECT_FALSE(fresh.friction.sliding());
  EXPECT_LT(std::abs(fresh.upSpeed_m_s()), params.stick_speed_m_s);
}

TEST(StickSlip, RejectsAKineticCoefficientAboveTheStaticOne) {
  StickSlipParams params;
  params.kinetic_coefficient = 1.5;
  EXPECT_THROW(BallOnWall{params}, std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::sim
