#include "aerobull/scenarios/scenario_plant.hpp"

namespace aerobull::scenarios {

sim::PlantConfig plantConfigFor(const Scenario& scenario, std::uint64_t seed) {
  sim::PlantConfig config;
  config.vehicle = scenario.controller.vehicle;  // plant and controller share one vehicle
  config.estimator.seed = seed;
  const PlantOverrides& o = scenario.plant;
  if (o.motor_lag) config.motor.lag_enabled = *o.motor_lag;
  if (o.servo_rate_limits) {
    config.tilt_servo.rate_limit_enabled = *o.servo_rate_limits;
    config.plate_servo.rate_limit_enabled = *o.servo_rate_limits;
  }
  if (o.estimator_noise) config.estimator.noise_enabled = *o.estimator_noise;
  if (o.estimator_latency_s) {
    config.estimator.latency_enabled = *o.estimator_latency_s > 0.0;
    config.estimator.pose_latency_s = *o.estimator_latency_s;
  }
  config.model = o.model;
  config.model.wall = scenario.wall;
  return config;
}

sim::Plant makePlant(const Scenario& scenario, std::uint64_t seed) {
  return makePlant(scenario, plantConfigFor(scenario, seed));
}

sim::Plant makePlant(const Scenario& scenario, const sim::PlantConfig& config) {
  return sim::Plant(scenario.scene_path, config);
}

}  // namespace aerobull::scenarios
