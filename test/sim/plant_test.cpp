// The plant without the controller: stepping, command semantics, servos, wall pose, contact
// and crash sensing, warnings, model checks, determinism, no allocation in step().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>

#include "../common/tolerances.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "aerobull/sim/plant.hpp"
#include "plant_test_access.hpp"
#include "sim_test_support.hpp"

// ---- allocation counter for the no-heap test ---------------------------------------------
// ASan owns operator new/delete (and GCC rejects a malloc-based replacement beside it), so the
// sanitizer build leaves them alone and skips the test; the release build runs it.
#if defined(__SANITIZE_ADDRESS__)
#define AEROBULL_COUNT_ALLOCATIONS 0
#else
#define AEROBULL_COUNT_ALLOCATIONS 1
#endif
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
#if AEROBULL_COUNT_ALLOCATIONS
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace aerobull::sim {
namespace {

using controller::ActuatorCommand;
using controller::kNumRotors;

// The control period is a sum of four 1 ms steps: exact to round-off.
constexpr double kTimeTolerance_s = aerobull::test::kClosedFormTol;
using test::kHoverDrift_m;

ActuatorCommand hoverCommand(const Plant& plant) {
  ActuatorCommand c;
  const double hover = std::sqrt(plant.totalMass_kg() * controller::kGravity_m_s2 /
                                 (kNumRotors * plant.config().vehicle.rotor.kt_N_s2));
  c.rotor_speed_rad_s.fill(hover);
  c.tilt_rad = 0.0;
  c.plate_position_m = 0.0;
  return c;
}

PlantConfig idealConfig() {
  PlantConfig config;
  config.estimator.noise_enabled = false;
  config.estimator.latency_enabled = false;
  return config;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Plant, ControlPeriodIsFourPhysicsSteps) {
  Plant plant(defaultScenePath());
  EXPECT_EQ(plant.substepsPerControlPeriod(), 4);
  EXPECT_NEAR(plant.controlPeriod_s(), 0.004, kTimeTolerance_s);
  EXPECT_NEAR(plant.physicsStep_s(), 0.001, kTimeTolerance_s);
  EXPECT_DOUBLE_EQ(plant.time_s(), 0.0);
  plant.step(hoverCommand(plant));
  EXPECT_NEAR(plant.time_s(), 0.004, kTimeTolerance_s);
}

TEST(Plant, RejectsAControlRateThatIsNotWholeSteps) {
  PlantConfig config;
  config.control_rate_Hz = 300.0;  // 3.33 ms
  EXPECT_THROW(Plant(defaultScenePath(), config), SimulationError);
}

TEST(Plant, OpenLoopHoverAtTheHoverSpeedStaysPut) {
  Plant plant(defaultScenePath(), idealConfig());
  const controller::State start = plant.trueState();
  const ActuatorCommand hover = hoverCommand(plant);
  for (int n = 0; n < 250; ++n) plant.step(hover);
  const controller::State end = plant.trueState();
  EXPECT_LT((end.p_WB_W - start.p_WB_W).norm(), kHoverDrift_m);
  EXPECT_LT(end.w_B.norm(), kHoverDrift_m);
  // thrust = k_t Omega^2 is what the actuators receive
  const mjModel* m = plant.model();
  for (int i = 1; i <= kNumRotors; ++i) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, names::kRotors[static_cast<std::size_t>(i - 1)]);
    EXPECT_DOUBLE_EQ(plant.data()->ctrl[a], plant.rotorThrust_N(i));
  }
}

TEST(Plant, EstimateIsDelayedTruth) {
  PlantConfig config;
  config.estimator.noise_enabled = false;
  Plant plant(defaultScenePath(), config);
  // free fall: z(t) = z0 - g t^2 / 2 is known in closed form; the estimate lags by the latency
  ActuatorCommand off;  // all NaN: rotors disarmed
  for (int n = 0; n < 50; ++n) plant.step(off);
  const double latency_s = config.estimator.pose_latency_s;
  EXPECT_LT(plant.state().p_WB_W.z(), 1.0);
  EXPECT_GT(plant.state().p_WB_W.z(), plant.trueState().p_WB_W.z());
  EXPECT_NEAR(plant.state().v_WB_W.z() - plant.trueState().v_WB_W.z(),
              controller::kGravity_m_s2 * latency_s,
              test::kLatencyLagRelTol * controller::kGravity_m_s2 * latency_s);
}

TEST(Plant, NanCommandsHoldServosAndDisarmRotors) {
  Plant plant(defaultScenePath(), idealConfig());
  ActuatorCommand c = hoverCommand(plant);
  c.tilt_rad = 0.3;
  c.plate_position_m = 0.01;
  plant.step(c);
  ActuatorCommand none;  // every field NaN
  plant.step(none);
  EXPECT_DOUBLE_EQ(plant.heldCommand().tilt_rad, 0.3);
  EXPECT_DOUBLE_EQ(plant.heldCommand().plate_position_m, 0.01);
  for (double w : plant.heldCommand().rotor_speed_rad_s) EXPECT_EQ(w, 0.0);
  // rotors spin down with the motor lag, not instantly
  const double hover = c.rotor_speed_rad_s[0];
  EXPECT_LT(plant.rotorSpeeds_rad_s()[0], hover);
  EXPECT_GT(plant.rotorSpeeds_rad_s()[0], 0.5 * hover);
  // the servo goals keep moving toward the held targets
  const double goal_before = plant.tiltGoal_rad();
  plant.step(none);
  EXPECT_GT(plant.tiltGoal_rad(), goal_before);
}

TEST(Plant, InfiniteCommandsAreRejected) {
  Plant plant(defaultScenePath());
  ActuatorCommand c = hoverCommand(plant);
  c.rotor_speed_rad_s[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(plant.step(c), std::invalid_argument);
}

TEST(Plant, TiltServoFollowsAtTheAx12aRate) {
  Plant plant(defaultScenePath(), idealConfig());
  ActuatorCommand c = hoverCommand(plant);
  c.tilt_rad = 0.5;
  plant.step(c);
  const double rate = plant.config().tilt_servo.max_rate;
  EXPECT_NEAR(plant.tiltGoal_rad(), rate * plant.controlPeriod_s(), test::kGeometryTolerance);
  // reached after 0.5 rad / 6.18 rad/s = 81 ms; the PD (30 Hz, damping 0.65) settles in ~40 ms
  for (int n = 0; n < 40; ++n) plant.step(c);
  EXPECT_DOUBLE_EQ(plant.tiltGoal_rad(), 0.5);
  EXPECT_NEAR(plant.trueState().tilt_rad, 0.5, test::kTiltFollowTol_rad);
}

TEST(Plant, PlateServoFollowsAtTheLeadScrewRate) {
  Plant plant(defaultScenePath(), idealConfig());
  ActuatorCommand c = hoverCommand(plant);
  c.plate_position_m = 0.05;
  for (int n = 0; n < 250; ++n) plant.step(c);  // 1 s
  EXPECT_NEAR(plant.plateGoal_m(), plant.config().plate_servo.max_rate * 1.0,
              test::kPlateGoalTol_m);
  // the stiff screw drive tracks the moving goal to a few micrometres
  EXPECT_NEAR(plant.trueState().plate_position_m, plant.plateGoal_m(), test::kPlateTrackingTol_m);
}

TEST(Plant, WallPoseAndContactDirection) {
  Plant plant(defaultScenePath(), idealConfig());
  // surface 1 mm behind the EE tip's foremost point: the tip presses in
  const controller::VehicleGeometry geometry;
  WallPose pose;
  pose.distance_m = geometry.eeTipX_m() - 0.001;
  plant.setWallPose(pose);
  const EeContact& contact = plant.eeContact();
  ASSERT_TRUE(contact.in_contact);
  EXPECT_GT(contact.normal_force_N, 0.0);  // the EE pushes into the wall (+x_S)
  EXPECT_NEAR(contact.penetration_m, 0.001, aerobull::test::kKinematicsTol);
  EXPECT_FALSE(plant.crashed());

  // inclined: x_S = Ry(inclination) e1, and the wall plane's normal (its z) faces the vehicle
  pose.inclination_rad = 0.3;
  plant.setWallPose(pose);
  const int wall_body = mj_name2id(plant.model(), mjOBJ_BODY, names::kWallBody);
  const double* R_WS = plant.data()->xmat + 9 * wall_body;
  EXPECT_NEAR(R_WS[0], std::cos(0.3), test::kGeometryTolerance);
  EXPECT_NEAR(R_WS[6], -std::sin(0.3), test::kGeometryTolerance);
  const int wall = mj_name2id(plant.model(), mjOBJ_GEOM, names::kWallGeom);
  const double* R_Wg = plant.data()->geom_xmat + 9 * wall;
  EXPECT_NEAR(R_Wg[2], -std::cos(0.3), test::kGeometryTolerance);
  EXPECT_NEAR(R_Wg[8], std::sin(0.3), test::kGeometryTolerance);
  EXPECT_DOUBLE_EQ(plant.wallPose().inclination_rad, 0.3);
}

TEST(Plant, CrashIntoTheWallIsReported) {
  Plant plant(defaultScenePath(), idealConfig());
  WallPose pose;
  pose.distance_m = 0.2;  // inside the guiding frame: the frame and front rotors hit it
  plant.setWallPose(pose);
  plant.step(hoverCommand(plant));
  EXPECT_TRUE(plant.crashed());
  EXPECT_TRUE(plant.crashedSinceReset());
  pose.distance_m = 3.0;
  plant.setWallPose(pose);
  plant.reset();
  plant.step(hoverCommand(plant));
  EXPECT_FALSE(plant.crashed());
  EXPECT_FALSE(plant.crashedSinceReset());
}

TEST(Plant, MujocoWarningFailsTheStep) {
  Plant plant(defaultScenePath());
  PlantTestAccess::data(plant)->qvel[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plant.step(hoverCommand(plant)), SimulationError);
  // reset makes it usable again
  plant.reset();
  EXPECT_NO_THROW(plant.step(hoverCommand(plant)));
}

TEST(Plant, RefusesAModelWhoseDragGearDisagreesWithTheRotorParameters) {
  std::string vehicle = readFile(vehicleModelPath());
  const std::string rotor2 = R"(site="rotor2" gear="0 0 1 0 0 0.0277")";
  const std::size_t at = vehicle.find(rotor2);
  ASSERT_NE(at, std::string::npos);
  vehicle.replace(at, rotor2.size(), R"(site="rotor2" gear="0 0 1 0 0 -0.0277")");
  // named inside the models folder, so MuJoCo finds the vehicle's meshes beside it
  const std::string wrong_path = shippedModelsDir() + "/wrong_gear.xml";
  try {
    Plant plant(loadModelFromString(vehicle, wrong_path));
    ADD_FAILURE() << "a model with the wrong drag gear was accepted";
  } catch (const SimulationError& e) {
    // the refusal must be the gear check's, not a load failure of the edited file
    EXPECT_NE(std::string(e.what()).find("rotor2"), std::string::npos) << e.what();
  }
  // the unmodified vehicle (no scene, no wall) is accepted
  EXPECT_NO_THROW(Plant(
      loadModelFromString(readFile(vehicleModelPath()), shippedModelsDir() + "/vehicle.xml")));
}

TEST(Plant, MissingSceneIsAClearError) {
  EXPECT_THROW(Plant("/no/such/scene.xml"), ModelLoadError);
}

TEST(Plant, SameSeedSameRun) {
  auto run = [](std::uint64_t seed) {
    Plant plant(defaultScenePath());
    plant.reset(InitialState{}, seed);
    std::vector<double> trace;
    ActuatorCommand c = hoverCommand(plant);
    for (int n = 0; n < 100; ++n) {
      c.tilt_rad = 0.2 * std::sin(0.05 * n);
      plant.step(c);
      const controller::State& s = plant.state();
      trace.insert(trace.end(), s.p_WB_W.data(), s.p_WB_W.data() + 3);
      trace.insert(trace.end(), s.R_WB.data(), s.R_WB.data() + 9);
      trace.insert(trace.end(), s.w_B.data(), s.w_B.data() + 3);
    }
    return trace;
  };
  const std::vector<double> a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  // determinism means bit-identical, so compare bytes
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

TEST(Plant, StepDoesNotAllocate) {
  if (!AEROBULL_COUNT_ALLOCATIONS) GTEST_SKIP() << "operator new belongs to ASan in this build";
  Plant plant(defaultScenePath());
  const ActuatorCommand c = hoverCommand(plant);
  plant.step(c);
  const long before = g_allocations.load();
  for (int n = 0; n < 100; ++n) plant.step(c);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(Plant, StepWithEveryFidelityOptionDoesNotAllocate) {
  // the shipped plant turns several on: the shadow's disc area, the battery, the tilt drive,
  // the mocap path and stick-slip run in every physics step
  if (!AEROBULL_COUNT_ALLOCATIONS) GTEST_SKIP() << "operator new belongs to ASan in this build";
  PlantConfig config;
  config.thrust_losses.coaxial_lower_thrust_ratio = 0.8;
  config.thrust_losses.plate_inflow_loss = 0.5;
  config.thrust_losses.plate_width_m = 0.45;
  config.battery.internal_resistance_Ohm = 0.02;
  config.tilt_drive.enabled = true;
  config.estimator.mocap_velocity = true;
  config.stick_slip.enabled = true;
  Plant plant(defaultScenePath(), config);
  InitialState initial;
  initial.tilt_rad = 0.8;  // the plate's shadow falls on the back discs
  plant.reset(initial);
  ActuatorCommand c = hoverCommand(plant);
  c.tilt_rad = 0.8;
  plant.step(c);
  ASSERT_GT(plant.thrustLosses().shadowFractions()[2], 0.0) << "the shadow path must run";
  const long before = g_allocations.load();
  for (int n = 0; n < 100; ++n) plant.step(c);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace aerobull::sim
