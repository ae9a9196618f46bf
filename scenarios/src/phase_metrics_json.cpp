#include "phase_metrics_json.hpp"

#include "oscillation_json.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace aerobull::scenarios {

using nlohmann::ordered_json;

ordered_json roundedToMicro(double v) {
  // + 0.0 turns a -0.0 (a value that rounds to zero from below) into 0.0: never "-0.0"
  return std::isfinite(v) ? ordered_json(std::round(v * 1e6) / 1e6 + 0.0) : ordered_json(nullptr);
}

ordered_json exactOrNull(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

ordered_json phaseMetricsJson(const PhaseMetrics& p, PhaseJsonPrecision precision) {
  const auto number = [precision](double v) {
    return precision == PhaseJsonPrecision::kMicro ? roundedToMicro(v) : exactOrNull(v);
  };
  ordered_json r = {{"name", p.name},
                    {"delta_p_m", number(p.delta_p_m)},
                    {"l_m", number(p.l_m)},
                    {"force_mean_N", number(p.force_mean_N)},
                    {"force_std_N", number(p.force_std_N)},
                    {"force_max_N", number(p.force_max_N)},
                    {"omega_ratio_max_back", number(p.omega_ratio_max_back)},
                    {"omega_ratio_max_front", number(p.omega_ratio_max_front)},
                    {"attitude_error_max_deg", number(p.attitude_error_max_deg)},
                    {"contact_fraction", number(p.contact_fraction)},
                    {"samples", p.samples},
                    {"completed", p.completed},
                    {"failure", failureName(p.failure)},
                    {"stable", p.stable},
                    {"verdict", p.verdict}};
  if (precision == PhaseJsonPrecision::kFull) r["push"] = p.push;
  writeOscillationFields(r, p, precision == PhaseJsonPrecision::kMicro);
  return r;
}

Failure failureFromName(const std::string& name) {
  for (Failure f : {Failure::kNone, Failure::kNanState, Failure::kFlip, Failure::kCrash,
                    Failure::kContactLost, Failure::kSimulatorWarning}) {
    if (name == failureName(f)) return f;
  }
  throw std::runtime_error("unknown failure '" + name + "'");
}

double numberOrNan(const ordered_json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

PhaseMetrics phaseMetricsFromJson(const ordered_json& j) {
  PhaseMetrics p;
  p.name = j.at("name");
  p.push = j.at("push");
  p.delta_p_m = numberOrNan(j.at("delta_p_m"));
  p.l_m = numberOrNan(j.at("l_m"));
  p.force_mean_N = numberOrNan(j.at("force_mean_N"));
  p.force_std_N = numberOrNan(j.at("force_std_N"));
  p.force_max_N = numberOrNan(j.at("force_max_N"));
  p.omega_ratio_max_back = numberOrNan(j.at("omega_ratio_max_back"));
  p.omega_ratio_max_front = numberOrNan(j.at("omega_ratio_max_front"));
  p.attitude_error_max_deg = numberOrNan(j.at("attitude_error_max_deg"));
  p.contact_fraction = numberOrNan(j.at("contact_fraction"));
  p.samples = j.at("samples");
  p.failure = failureFromName(j.at("failure"));
  p.completed = j.at("completed");
  p.stable = j.at("stable");
  p.verdict = j.at("verdict");
  readOscillationFields(j, p);
  return p;
}

}  // namespace aerobull::scenarios
