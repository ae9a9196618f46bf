// PhaseMetrics as JSON, the one conversion for summary.json (outputs.cpp), sweep.json
// (sweep/sweep_outputs.cpp) and the shard files a merge reads back (sweep/sweep_result.cpp),
// with the one rounding rule of the human-facing outputs.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios {

/// Outputs people read round every real number to 1e-6 (metrics carry no more: the force
/// noise alone is ~0.05 N), so they do not change with round-off; JSON has no NaN or inf, so a
/// non-finite value (delta_p of a waypoint phase) is null.
nlohmann::ordered_json roundedToMicro(double v);
/// Files a program reads back keep every bit; non-finite is null as above.
nlohmann::ordered_json exactOrNull(double v);

enum class PhaseJsonPrecision {
  kMicro,  ///< summary.json, sweep.json: roundedToMicro()
  kFull,   ///< shard files: every bit, so that a merge reproduces a one-go run byte for byte
};

/// name, delta_p_m, l_m, force_mean_N, force_std_N, force_max_N, omega_ratio_max_back,
/// omega_ratio_max_front, attitude_error_max_deg, contact_fraction, samples, completed, failure,
/// stable, verdict; kFull adds push (what phaseMetricsFromJson() needs besides); then the
/// oscillation fields (oscillation_json.hpp): the settled window's percentiles and oscillation
/// figures, oscillation_verdict(_reason), whole_phase.
nlohmann::ordered_json phaseMetricsJson(const PhaseMetrics& p, PhaseJsonPrecision precision);

/// The inverse of phaseMetricsJson(..., kFull). Throws nlohmann::json exceptions on a missing
/// or mistyped key, std::runtime_error on an unknown failure name.
PhaseMetrics phaseMetricsFromJson(const nlohmann::ordered_json& j);

/// The Failure whose failureName() is `name`; throws std::runtime_error for any other.
Failure failureFromName(const std::string& name);

/// null for a JSON null, else the number.
double numberOrNan(const nlohmann::ordered_json& j);

}  // namespace aerobull::scenarios
