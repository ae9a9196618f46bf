// Fuzz target: the sweep grid loader on arbitrary text. Any input either loads or throws
// ScenarioError; anything else is a finding. The grid's folder is the shipped
// scenarios/sweeps/, so the seeds (scenarios/sweeps/*.yaml) find their base scenarios.
#include "aerobull/scenarios/multi_message_error.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    aerobull::scenarios::sweep::parseGrid(
        aerobull::fuzz::text(data, size), "fuzz_grid.yaml", AEROBULL_SOURCE_DIR "/scenarios/sweeps",
        AEROBULL_SOURCE_DIR "/scenarios", AEROBULL_SOURCE_DIR "/models");
  } catch (const aerobull::scenarios::ScenarioError&) {
  }
  return 0;
}
