// The JSON fields of a phase beyond the original set: the settled window's percentiles,
// per-axis attitude errors and oscillation figures, the four-valued verdict, and the same
// figures over the whole phase. Part of the one PhaseMetrics conversion (phase_metrics_json.hpp),
// which summary.json, sweep.json and the shard files all go through.
#pragma once

#include <nlohmann/json.hpp>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios {

/// Appends to `phase` the fields of PhaseMetrics::settled (flat, beside the original fields of
/// the same window), "oscillation_verdict", "oscillation_verdict_reason" and a "whole_phase"
/// object. Names carry units; a value not measured (NaN) is null; `micro` rounds every number
/// to 1e-6 (outputs people read), else every bit is kept (files a merge reads back).
void writeOscillationFields(nlohmann::ordered_json& phase, const PhaseMetrics& p, bool micro);

/// The inverse of writeOscillationFields(): fills p.settled (except the fields the original set
/// carries for the same window: samples, force mean, std and max, the rotor maxima, which stay
/// NaN), p.whole_phase and the verdict. Throws nlohmann::json exceptions on a missing or
/// mistyped key.
void readOscillationFields(const nlohmann::ordered_json& phase, PhaseMetrics& p);

}  // namespace aerobull::scenarios
