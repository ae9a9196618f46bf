// Per-phase metrics and the stability verdict (rule documented in the README).
#pragma once

#include <functional>
#include <vector>

#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// The noise scales of a StabilityRule built without a scenario (the metrics' own tests). A run
/// judges against its scenario's (verdict_noise.hpp: stabilityRuleFor, which the runner uses).
/// Force: the std of the contact force that the ideal plant's estimator noise makes, measured
/// over its steady push phases (+- 0.05 N). The four-valued verdict's noise threshold is 6 x the
/// noise std (analysis/verdict.hpp).
inline constexpr double kForceNoiseStdIdealPlantN = 0.05;
/// Attitude noise of the estimator per axis [deg] (sim::EstimatorParams::attitude_noise_rad =
/// 0.0017 rad): the pitch and yaw the controller flies are the estimate's, so an attitude motion
/// of this size is one it cannot see. The verdict's pitch and yaw threshold is 6 x this, 0.6 deg.
inline constexpr double kAttitudeNoiseStdDeg = 0.1;

/// Thresholds of the stability verdict.
struct StabilityRule {
  double attitude_error_max_deg = 10.0;  ///< beyond it the vehicle is not "holding attitude"
  double contact_fraction_min = 0.98;    ///< a push phase must keep the EE on the wall
  /// Force oscillation bound: std <= max(abs_N, rel x mean). 1 N is ~3 x the std that sensor-
  /// free simulated noise makes; 15 % of the mean separates "steady" from "explicit
  /// oscillation" as the paper describes Case 2 at delta_p = 0.6 m.
  double force_std_max_abs_N = 1.0;
  double force_std_max_rel = 0.15;
  /// Sensor noise std of the force for the oscillation verdict (analysis::VerdictRule); a run's
  /// comes from its estimator (stabilityRuleFor).
  double force_noise_std_N = kForceNoiseStdIdealPlantN;
  /// Sensor noise std of the measured pitch and yaw for the oscillation verdict.
  double attitude_noise_std_deg = kAttitudeNoiseStdDeg;
};

/// Calls its argument with every sample of a run (or of one phase), in time order; may be
/// called several times, each time with the same samples (a SampleSpool read back).
using SampleSource = std::function<void(const std::function<void(const Sample&)>&)>;

/// Metrics of phase `index` over samples with time >= phase start + settle_s (the samples of
/// other phases are skipped).
PhaseMetrics computePhaseMetrics(const Scenario& scenario, int index, const SampleSource& samples,
                                 double phase_start_s, Failure failure, bool completed,
                                 const StabilityRule& rule = {});
/// The same over samples in memory.
PhaseMetrics computePhaseMetrics(const Scenario& scenario, int index,
                                 const std::vector<Sample>& samples, double phase_start_s,
                                 Failure failure, bool completed, const StabilityRule& rule = {});

}  // namespace aerobull::scenarios
