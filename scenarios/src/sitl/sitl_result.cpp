#include "aerobull/scenarios/sitl/sitl_result.hpp"

#include <cmath>
#include <cstdio>

namespace aerobull::scenarios::sitl {
namespace {

std::string stamped(const SitlEvent& event) {
  char prefix[64];
  std::snprintf(prefix, sizeof(prefix), "[cycle %llu, t = %.3f s] ",
                static_cast<unsigned long long>(event.cycle), event.time_s);
  return prefix + event.text;
}

}  // namespace

double meanNormalForce_N(const std::vector<ContactForceSample>& samples, double from_s,
                         double to_s) {
  double sum_N = 0.0;
  std::size_t n = 0;
  for (const ContactForceSample& sample : samples) {
    if (sample.time_s < from_s || sample.time_s > to_s) continue;
    sum_N += sample.normal_force_N;
    ++n;
  }
  return n > 0 ? sum_N / static_cast<double>(n) : std::nan("");
}

std::string SitlResult::summary() const {
  std::string text;
  char line[256];
  if (failure == Failure::kNone) {
    text += "sitl: flight completed\n";
  } else {
    text +=
        std::string("sitl: flight FAILED: ") + failureName(failure) + ": " + failure_detail + "\n";
  }
  std::snprintf(line, sizeof(line),
                "sitl: max position error %.2f mm (hover, or settled waypoints), max attitude "
                "error %.3f deg\n",
                max_position_error_m * 1e3, max_attitude_error_deg);
  text += line;
  if (plate_arrival_s) {
    std::snprintf(line, sizeof(line),
                  "sitl: plate target %.2f mm, at %.2f mm at the end, arrived at t = %.2f s\n",
                  plate_target_m * 1e3, final_plate_m * 1e3, *plate_arrival_s);
  } else {
    std::snprintf(line, sizeof(line),
                  "sitl: plate target %.2f mm, at %.2f mm at the end, not arrived (the lead "
                  "screw moves ~1 mm/s)\n",
                  plate_target_m * 1e3, final_plate_m * 1e3);
  }
  text += line;
  std::snprintf(line, sizeof(line), "sitl: plant %.3f s simulated in %llu steps (%llu catch-up)\n",
                sim_time_s, static_cast<unsigned long long>(plant_steps),
                static_cast<unsigned long long>(catch_up_steps));
  text += line;
  std::snprintf(line, sizeof(line), "sitl: device faults: %zu during the run, %zu at the end\n",
                device_faults.size(), devices_faulty_at_end.size());
  text += line;
  for (const SitlEvent& fault : device_faults) text += "sitl:   " + stamped(fault) + "\n";
  for (const std::string& fault : devices_faulty_at_end) {
    text += "sitl:   still at the end: " + fault + "\n";
  }
  return text + loop.summary();
}

}  // namespace aerobull::scenarios::sitl
