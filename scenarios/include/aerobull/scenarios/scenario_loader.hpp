// Reads and validates a scenario file. Every problem becomes one line
//   file:line: field: what is wrong (allowed: ...)
// and nothing runs when there is any.
#pragma once

#include <string>

#include "aerobull/scenarios/multi_message_error.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// Loads path; relative scene paths are resolved against the file's folder, then against
/// models_dir. Throws ScenarioError (multi_message_error.hpp) on any invalid, unknown, missing or
/// out-of-range field.
Scenario loadScenario(const std::string& path, const std::string& models_dir);

/// The same from text (name stands in for the file in messages); for tests and sweeps.
Scenario parseScenario(const std::string& yaml_text, const std::string& name,
                       const std::string& base_dir, const std::string& models_dir);

}  // namespace aerobull::scenarios
