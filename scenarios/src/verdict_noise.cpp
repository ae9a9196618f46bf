#include "aerobull/scenarios/verdict_noise.hpp"

#include <cmath>

#include "aerobull/controller/angles.hpp"
#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/sim/estimator_model.hpp"

namespace aerobull::scenarios {

StabilityRule stabilityRuleFor(const Scenario& scenario, StabilityRule base) {
  const sim::EstimatorParams estimator = plantConfigFor(scenario, scenario.seed).estimator;
  const controller::ControlGains& gains = scenario.controller.gains;
  const double stiffness_part_N = gains.K_N_m.x() * estimator.position_noise_m;
  const double damping_part_N = gains.D_N_s_m.x() * sim::velocityNoiseStd_m_s(estimator);
  base.force_noise_std_N = std::hypot(stiffness_part_N, damping_part_N);
  base.attitude_noise_std_deg = estimator.attitude_noise_rad * controller::kRadToDeg;
  return base;
}

}  // namespace aerobull::scenarios
