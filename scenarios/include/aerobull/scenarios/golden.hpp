// Regression check of force-vs-delta_p curves against golden files that carry their own
// tolerance band, derived from run-to-run variation across seeds.
#pragma once

#include <string>
#include <vector>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios {

/// Metrics a golden file pins, per phase: the settled window's mean force, largest back and
/// front rotor speed ratios, 99th percentile of the force, and the force oscillation's
/// amplitude (half peak-to-peak of the detrended force: 0.13-0.21 N of estimator noise in the
/// shipped model, within +-0.03 N across seeds; an oscillation shows as an amplitude above the
/// verdict's 0.3 N). The pitch and yaw amplitudes are not pinned: they scatter by up to 40 %
/// across seeds (the lightly damped yaw mode driven by noise).
inline const std::vector<std::string>& goldenMetricNames() {
  static const std::vector<std::string> names = {"force_mean_N", "omega_ratio_max_back",
                                                 "omega_ratio_max_front", "force_p99_N",
                                                 "force_oscillation_amplitude_N"};
  return names;
}

/// Band = max(kSigmas x sample std across seeds, floor): 4 sigma keeps a false alarm below
/// ~1e-4 per metric for normal run-to-run scatter; the floors cover metrics whose scatter
/// across 5 seeds happens to be ~0 (a deterministic phase would otherwise get a zero band):
/// 0.25 N is ~2 % of the 13 N contact force, 0.01 is one percent of Omega_max, 0.05 N of
/// amplitude is the ideal estimator's force noise std (kForceNoiseStdIdealPlantN).
struct BandRule {
  double sigmas = 4.0;
  double floor_force_N = 0.25;
  double floor_ratio = 0.01;
  double floor_amplitude_N = 0.05;
};

struct GoldenValue {
  double value = 0.0;  ///< mean across seeds
  double band = 0.0;   ///< allowed |run - value|
};

struct GoldenPhase {
  std::string name;
  /// in goldenMetricNames() order; a value NaN (null in the file) when a seed did not measure
  /// it (a phase a failure never reached): then not checked
  std::vector<GoldenValue> values;
  bool stable = true;  ///< verdict all seeds agreed on (else not checked)
  bool stable_checked = true;
  /// the oscillation verdict all seeds agreed on; empty: they did not, not checked
  std::string oscillation_verdict;
};

struct Golden {
  std::string scenario;
  std::string regenerate;  ///< the command that regenerates the file
  std::vector<std::uint64_t> seeds;
  std::vector<GoldenPhase> phases;
};

Golden makeGolden(const std::string& scenario, const std::vector<std::uint64_t>& seeds,
                  const std::vector<RunRecord>& runs, const std::string& regenerate,
                  const BandRule& rule = {});
std::string goldenJson(const Golden& golden);
/// Throws std::runtime_error naming the file and field on a malformed golden file.
Golden loadGolden(const std::string& path);

/// One line per violation ("phase push_0.8: force_mean_N 17.1 outside 19.0 +- 0.6 (by 1.3)",
/// "phase push_0.8: oscillation verdict oscillating, golden stable");
/// empty when the run is inside every band.
std::vector<std::string> compareWithGolden(const Golden& golden, const RunRecord& run);

}  // namespace aerobull::scenarios
