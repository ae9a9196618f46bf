#include "aerobull/scenarios/calibration/residuals.hpp"

#include <cmath>
#include <limits>

namespace aerobull::scenarios::calibration {

const std::vector<MetricSpec>& calibrationMetrics() {
  // the numeric per-phase fields of summary.json (DESIGN.md, "Outputs of one run")
  static const std::vector<MetricSpec> table = {
      {"force_mean_N", [](const PhaseMetrics& p) { return p.force_mean_N; }, "N"},
      {"force_std_N", [](const PhaseMetrics& p) { return p.force_std_N; }, "N"},
      {"force_max_N", [](const PhaseMetrics& p) { return p.force_max_N; }, "N"},
      {"omega_ratio_max_back", [](const PhaseMetrics& p) { return p.omega_ratio_max_back; }, "1"},
      {"omega_ratio_max_front", [](const PhaseMetrics& p) { return p.omega_ratio_max_front; }, "1"},
      {"attitude_error_max_deg", [](const PhaseMetrics& p) { return p.attitude_error_max_deg; },
       "deg"},
      // the settled window's largest |measured - reference| per axis (the paper: pitch and yaw
      // errors grow with delta_p)
      {"attitude_error_max_pitch_deg",
       [](const PhaseMetrics& p) { return p.settled.attitude_error_max_axis_deg[1]; }, "deg"},
      {"attitude_error_max_yaw_deg",
       [](const PhaseMetrics& p) { return p.settled.attitude_error_max_axis_deg[2]; }, "deg"},
      // the settled window's oscillation amplitudes (half peak-to-peak, detrended: the figures
      // the oscillation verdict judges), so that a fit can ask for Case 1's stable pushes
      {"force_oscillation_amplitude_N",
       [](const PhaseMetrics& p) { return p.settled.force.amplitude; }, "N"},
      {"pitch_oscillation_amplitude_deg",
       [](const PhaseMetrics& p) { return p.settled.pitch.amplitude; }, "deg"},
      {"yaw_oscillation_amplitude_deg",
       [](const PhaseMetrics& p) { return p.settled.yaw.amplitude; }, "deg"},
      {"contact_fraction", [](const PhaseMetrics& p) { return p.contact_fraction; }, "1"},
      {"l_m", [](const PhaseMetrics& p) { return p.l_m; }, "m"},
  };
  return table;
}

const MetricSpec* findMetric(const std::string& name) {
  for (const MetricSpec& m : calibrationMetrics()) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

std::string metricNamesText() {
  std::string out;
  for (const MetricSpec& m : calibrationMetrics())
    out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

std::string describeTarget(const Target& t) {
  if (t.kind == TargetKind::kValue) return t.scenario + " " + t.phases.front() + " " + t.metric;
  return t.scenario + " " + t.phases.front() + ".." + t.phases.back() + " " + t.metric + " " +
         (t.trend_sign > 0 ? "increasing" : "decreasing");
}

double leastSquaresSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() != y.size() || x.size() < 2) return nan;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) return nan;
    mx += x[i];
    my += y[i];
  }
  const double n = static_cast<double>(x.size());
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0.0 ? sxy / sxx : nan;
}

double valueResidual(double model, double value, double scale) {
  return std::isfinite(model) ? (model - value) / scale : kFailedResidual;
}

double trendResidual(double slope, int sign, double scale) {
  if (!std::isfinite(slope)) return kFailedResidual;
  return std::max(0.0, -static_cast<double>(sign) * slope) / scale;
}

double phaseMetric(const std::vector<PhaseMetrics>& phases, const std::string& phase,
                   const MetricSpec& metric) {
  for (const PhaseMetrics& p : phases) {
    // a phase with no sample in its window (run ended before it) has no metric
    if (p.name == phase) return p.samples > 0 ? metric.value(p) : std::nan("");
  }
  return std::nan("");
}

TargetOutcome evaluateTarget(const Target& target, const std::vector<PhaseMetrics>& phases,
                             bool measured) {
  const MetricSpec* metric = findMetric(target.metric);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TargetOutcome out;
  if (target.kind == TargetKind::kValue) {
    out.model = measured && metric ? phaseMetric(phases, target.phases.front(), *metric) : nan;
    out.residual = valueResidual(out.model, target.value, target.scale);
    return out;
  }
  std::vector<double> x, y;
  for (const std::string& name : target.phases) {
    double dp = nan;
    for (const PhaseMetrics& p : phases) {
      if (p.name == name) dp = p.delta_p_m;
    }
    x.push_back(dp);
    y.push_back(measured && metric ? phaseMetric(phases, name, *metric) : nan);
  }
  out.model = leastSquaresSlope(x, y);
  out.residual = trendResidual(out.model, target.trend_sign, target.scale);
  return out;
}

double totalCost(const std::vector<Target>& targets, const std::vector<TargetOutcome>& outcomes) {
  double cost = 0.0;
  for (std::size_t i = 0; i < targets.size() && i < outcomes.size(); ++i) {
    cost += targets[i].weight * outcomes[i].residual * outcomes[i].residual;
  }
  return cost;
}

}  // namespace aerobull::scenarios::calibration
