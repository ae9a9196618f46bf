// Fuzz target: the scenario loader on arbitrary text. Any input either loads or throws
// ScenarioError (one message per problem); anything else (another exception, a crash, a
// sanitizer report, a hang) is a finding. Scene paths resolve against the shipped scenarios/ and
// models/ folders, so the seeds (scenarios/*.yaml) load.
#include "aerobull/scenarios/scenario_loader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    aerobull::scenarios::parseScenario(aerobull::fuzz::text(data, size), "fuzz.yaml",
                                       AEROBULL_SOURCE_DIR "/scenarios",
                                       AEROBULL_SOURCE_DIR "/models");
  } catch (const aerobull::scenarios::ScenarioError&) {
  }
  return 0;
}
