// The summary.json fields of a phase beyond the original set: the settled window's percentiles,
// per-axis attitude errors and oscillation figures, the four-valued verdict, and the same
// figures over the whole phase. Kept apart from outputs.cpp so the writers call one function.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios {

/// Appends to `phase` (a phase object of summary.json) the fields of PhaseMetrics::settled (flat,
/// beside the original fields of the same window), "oscillation_verdict",
/// "oscillation_verdict_reason" and a "whole_phase" object. Names carry units; numbers are
/// rounded to 6 decimals; a value not measured (NaN) is null.
void writeOscillationFields(nlohmann::ordered_json& phase, const PhaseMetrics& p);

}  // namespace aerobull::scenarios
