// Speed of the plant: raw mj_step on the shipped scene (what
// mujoco-testspeed measures), the plant's step (actuator and estimator models, checks), and the
// closed loop with the controller, in free flight and pushing on the wall. Counters:
// physics_steps_per_s and the real-time factor rtf (simulated s per wall-clock s).
#include <benchmark/benchmark.h>

#include <cmath>

#include "../sim/plant_test_access.hpp"
#include "aerobull/controller/controller.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::sim {
namespace {

constexpr double kPushDeltaP_m = 0.6;  // Case 1's first contact phase
constexpr double kSettle_s = 10.0;     // long enough for the push to reach steady state

void setCounters(benchmark::State& state, double physics_steps_per_iteration, double dt_s) {
  state.counters["physics_steps_per_s"] = benchmark::Counter(
      physics_steps_per_iteration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rtf"] = benchmark::Counter(physics_steps_per_iteration * dt_s,
                                             benchmark::Counter::kIsIterationInvariantRate);
}

/// Pushes on the wall at kPushDeltaP_m behind the contact point until steady.
void pressOnWall(Plant& plant, controller::Controller& ctl, controller::Reference& ref) {
  const controller::VehicleGeometry geometry;
  WallPose wall;
  wall.distance_m = 1.0;
  plant.setWallPose(wall);
  InitialState start;
  const double x_contact = wall.distance_m - geometry.eeTipX_m();
  start.p_WB_W = Eigen::Vector3d(x_contact - 0.01, 0.0, wall.pivot_height_m);
  plant.reset(start);
  ref.p_W = Eigen::Vector3d(x_contact + kPushDeltaP_m, 0.0, wall.pivot_height_m);
  while (plant.time_s() < kSettle_s) {
    plant.step(ctl.update(plant.state(), ref, plant.controlPeriod_s()));
  }
}

void BM_MujocoStepFree(benchmark::State& state) {
  ModelPtr m = loadModel(defaultScenePath());
  DataPtr d = makeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "test"));
  const double hover_N = mj_getTotalmass(m.get()) * controller::kGravity_m_s2 / 8.0;
  for (int i = 0; i < 8; ++i) d->ctrl[i] = hover_N;
  for (auto _ : state) mj_step(m.get(), d.get());
  setCounters(state, 1.0, m->opt.timestep);
}
BENCHMARK(BM_MujocoStepFree);

void BM_MujocoStepContact(benchmark::State& state) {
  Plant plant(defaultScenePath());
  controller::Controller ctl;
  controller::Reference ref;
  pressOnWall(plant, ctl, ref);
  // the same contact state stepped by MuJoCo alone, ctrl frozen
  for (auto _ : state) mj_step(plant.model(), PlantTestAccess::data(plant));
  setCounters(state, 1.0, plant.physicsStep_s());
}
BENCHMARK(BM_MujocoStepContact);

void BM_PlantStepFree(benchmark::State& state) {
  Plant plant(defaultScenePath());
  controller::Controller ctl;
  controller::Reference ref;
  ref.p_W = plant.trueState().p_WB_W;
  const controller::ActuatorCommand hover = ctl.update(plant.state(), ref, plant.controlPeriod_s());
  // open loop drifts: restart before the vehicle could reach the floor, so every step measured
  // is a free-flight step
  constexpr double kOpenLoopHorizon_s = 1.0;
  for (auto _ : state) {
    plant.step(hover);
    if (plant.time_s() > kOpenLoopHorizon_s) {
      state.PauseTiming();
      plant.reset(InitialState{});
      state.ResumeTiming();
    }
  }
  setCounters(state, plant.substepsPerControlPeriod(), plant.physicsStep_s());
}
BENCHMARK(BM_PlantStepFree);

void BM_ClosedLoopFree(benchmark::State& state) {
  Plant plant(defaultScenePath());
  controller::Controller ctl;
  controller::Reference ref;
  ref.p_W = plant.trueState().p_WB_W;
  for (auto _ : state) plant.step(ctl.update(plant.state(), ref, plant.controlPeriod_s()));
  setCounters(state, plant.substepsPerControlPeriod(), plant.physicsStep_s());
}
BENCHMARK(BM_ClosedLoopFree);

void BM_ClosedLoopContact(benchmark::State& state) {
  Plant plant(defaultScenePath());
  controller::Controller ctl;
  controller::Reference ref;
  pressOnWall(plant, ctl, ref);
  for (auto _ : state) plant.step(ctl.update(plant.state(), ref, plant.controlPeriod_s()));
  if (!plant.eeContact().in_contact) state.SkipWithError("lost contact");
  setCounters(state, plant.substepsPerControlPeriod(), plant.physicsStep_s());
}
BENCHMARK(BM_ClosedLoopContact);

}  // namespace
}  // namespace aerobull::sim

BENCHMARK_MAIN();
