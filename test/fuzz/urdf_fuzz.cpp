// Fuzz target: the URDF reader and the summary the URDF <-> MJCF check computes, on arbitrary
// text. Any input either gives a summary or throws InvalidModelError; anything else is a finding.
#include "aerobull/model_tools/description_summary.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "aerobull/model_tools/urdf_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aerobull::model_tools;
  static const SummaryRequest request = vehicleCheckRequest();
  try {
    const auto model = readUrdfString(aerobull::fuzz::text(data, size), "fuzz.urdf");
    summarizeUrdf(*model, request, "fuzz.urdf");
  } catch (const InvalidModelError&) {
  }
  return 0;
}
