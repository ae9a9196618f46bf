// Per-phase metrics and the stability verdict (rule documented in the README).
#pragma once

#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// Standard deviation of the contact force that the estimator noise alone makes: the force std
/// measured over the steady push phases of the shipped model (README results table, +- 0.05 N).
/// The four-valued verdict's noise threshold is 6 x this (analysis/verdict.hpp).
inline constexpr double kForceNoiseStdShippedModelN = 0.05;
/// Attitude noise of the shipped estimator per axis [deg] (sim::EstimatorParams::
/// attitude_noise_rad = 0.0017 rad): the pitch and yaw the controller flies are the estimate's,
/// so an attitude motion of this size is one it cannot see. The verdict's pitch and yaw noise
/// threshold is 6 x this, 0.6 deg; the shipped runs' pitch and yaw amplitudes are 0.02-0.23 deg.
inline constexpr double kAttitudeNoiseStdShippedModelDeg = 0.1;

/// Thresholds of the stability verdict.
struct StabilityRule {
  double attitude_error_max_deg = 10.0;  ///< beyond it the vehicle is not "holding attitude"
  double contact_fraction_min = 0.98;    ///< a push phase must keep the EE on the wall
  /// Force oscillation bound: std <= max(abs_N, rel x mean). 1 N is ~3 x the std that sensor-
  /// free simulated noise makes; 15 % of the mean separates "steady" from "explicit
  /// oscillation" as the paper describes Case 2 at delta_p = 0.6 m.
  double force_std_max_abs_N = 1.0;
  double force_std_max_rel = 0.15;
  /// Sensor noise std of the force for the oscillation verdict (analysis::VerdictRule).
  double force_noise_std_N = kForceNoiseStdShippedModelN;
  /// Sensor noise std of the measured pitch and yaw for the oscillation verdict.
  double attitude_noise_std_deg = kAttitudeNoiseStdShippedModelDeg;
};

/// Metrics of phase `index` over samples with time >= phase start + settle_s.
PhaseMetrics computePhaseMetrics(const Scenario& scenario, int index,
                                 const std::vector<Sample>& samples, double phase_start_s,
                                 Failure failure, bool completed, const StabilityRule& rule = {});

}  // namespace aerobull::scenarios
