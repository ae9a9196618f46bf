// `aerobull stability --json`: the linearization point and its modes as one JSON object.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "aerobull/scenarios/stability/linearize.hpp"

namespace aerobull::scenarios::stability {

/// {"scenario", "phase", "time_s", "period_s", "states": [{"name", "step", "typical"}],
///  "modes": [{"frequency_Hz", "damping_ratio", "time_constant_s", "growth_rate_per_s",
///  "s_re_per_s", "s_im_per_s", "z_re", "z_im", "pair", "nyquist", "deadbeat",
///  "dominant": [{"name", "share"}]}], "linearization_wall_time_s"}, modes least damped first;
/// non-finite numbers are null.
nlohmann::ordered_json linearizationJson(const std::string& scenario, const Linearization& lin);

}  // namespace aerobull::scenarios::stability
