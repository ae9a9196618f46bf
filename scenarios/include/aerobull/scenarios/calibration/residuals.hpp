// What a calibration compares: per-phase metrics of runs against targets, as residuals
//   value target:  r = (model - value) / scale
//   trend target:  s = least-squares slope of the metric over the phases vs their delta_p [unit/m]
//                  r = max(0, -sign x s) / scale   (sign +1 increasing, -1 decreasing)
//                  i.e. zero when the slope has the asked sign (or is zero), else its size
//   cost = sum over targets of weight x r^2
// A metric that could not be measured (failed or unstable run, phase not reached: NaN) gives
// r = kFailedResidual instead, so the optimizer sees a large finite cost and backs away.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios::calibration {

/// Residual of a target whose metric is NaN: 1e3 scales, a cost contribution of 1e6 x weight,
/// far above any residual a run that completed gives (a 1 N force miss at scale 1 is 1).
inline constexpr double kFailedResidual = 1e3;

/// A numeric per-phase metric, by its summary.json name (a field of the phase, or of its
/// settled window: the per-axis attitude errors).
struct MetricSpec {
  const char* name;
  double (*value)(const PhaseMetrics&);
  const char* unit;
};

/// Every metric a target may name, in the order messages list them.
const std::vector<MetricSpec>& calibrationMetrics();
/// The spec of `name`, or nullptr.
const MetricSpec* findMetric(const std::string& name);
/// "force_mean_N, force_std_N, ..." for messages.
std::string metricNamesText();

enum class TargetKind { kValue, kTrend };

struct Target {
  TargetKind kind = TargetKind::kValue;
  std::string scenario;             ///< as the calibration file names it
  std::vector<std::string> phases;  ///< one for a value target, >= 2 for a trend
  std::string metric;               ///< a name of calibrationMetrics()
  double value = 0.0;               ///< value target only
  int trend_sign = 0;               ///< trend only: +1 increasing, -1 decreasing
  double scale = 1.0;               ///< > 0, in the metric's unit (per m for a trend)
  double weight = 1.0;              ///< >= 0
  std::string source;               ///< where the value comes from
  int line = 0;                     ///< line in the calibration file
};

/// "case1 push_0.8 force_mean_N", "case1 push_0.8..push_1.2 omega_ratio_max_front trend".
std::string describeTarget(const Target& t);

/// Least-squares slope of y over x; NaN when fewer than 2 points, any point is not finite, or
/// every x is the same.
double leastSquaresSlope(const std::vector<double>& x, const std::vector<double>& y);

/// (model - value) / scale, or kFailedResidual when model is not finite.
double valueResidual(double model, double value, double scale);

/// max(0, -sign x slope) / scale, or kFailedResidual when slope is not finite.
double trendResidual(double slope, int sign, double scale);

/// What one target gave at one evaluation.
struct TargetOutcome {
  double model = 0.0;  ///< the metric (value target) or its slope (trend); NaN if unmeasured
  double residual = 0.0;
};

/// The metric of `phase` in `phases`, NaN when the phase is absent.
double phaseMetric(const std::vector<PhaseMetrics>& phases, const std::string& phase,
                   const MetricSpec& metric);

/// The outcome of `target` on the phases of its scenario's run; `measured` false (a failed or
/// unstable run) makes every metric NaN.
TargetOutcome evaluateTarget(const Target& target, const std::vector<PhaseMetrics>& phases,
                             bool measured);

/// sum weight x residual^2.
double totalCost(const std::vector<Target>& targets, const std::vector<TargetOutcome>& outcomes);

}  // namespace aerobull::scenarios::calibration
