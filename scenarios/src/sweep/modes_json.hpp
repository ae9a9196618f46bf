// A sweep point's modes as JSON, for the shard files (sweep_result.cpp) and sweep.json
// (sweep_outputs.cpp); defined in sweep_result.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {

/// micro: rounded to 1e-6 (sweep.json), else every bit (shard files); non-finite numbers null.
nlohmann::ordered_json modesJson(const std::vector<ModeFigures>& modes, bool micro);
/// The inverse; a null growth rate is a deadbeat mode's -inf.
std::vector<ModeFigures> modesFromJson(const nlohmann::ordered_json& j);

}  // namespace aerobull::scenarios::sweep
