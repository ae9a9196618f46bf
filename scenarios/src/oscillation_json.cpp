#include "aerobull/scenarios/oscillation_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace aerobull::scenarios {
namespace {

// JSON has no NaN: a figure not measured is null
nlohmann::ordered_json number6(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * 1e6) / 1e6) : nullptr;
}

void writeOscillation(nlohmann::ordered_json& j, const char* signal, const char* unit,
                      const OscillationFigures& o) {
  const std::string s = signal;
  j[s + "_oscillation_freq_Hz"] = number6(o.freq_Hz);
  j[s + "_oscillation_amplitude_" + unit] = number6(o.amplitude);
  j[s + "_envelope_growth_per_s"] = number6(o.envelope_growth_per_s);
}

// `with_shared`: also the fields the original set already has for the settled window
void writeWindow(nlohmann::ordered_json& j, const WindowFigures& w, bool with_shared) {
  if (with_shared) {
    j["samples"] = w.samples;
    j["force_mean_N"] = number6(w.force_mean_N);
    j["force_std_N"] = number6(w.force_std_N);
  }
  j["force_min_N"] = number6(w.force_min_N);
  if (with_shared) j["force_max_N"] = number6(w.force_max_N);
  j["force_p99_N"] = number6(w.force_p99_N);
  if (with_shared) {
    j["omega_ratio_max_back"] = number6(w.omega_ratio_max_back);
    j["omega_ratio_max_front"] = number6(w.omega_ratio_max_front);
  }
  j["omega_ratio_p99_back"] = number6(w.omega_ratio_p99_back);
  j["omega_ratio_p99_front"] = number6(w.omega_ratio_p99_front);
  j["attitude_error_max_roll_deg"] = number6(w.attitude_error_max_axis_deg[0]);
  j["attitude_error_max_pitch_deg"] = number6(w.attitude_error_max_axis_deg[1]);
  j["attitude_error_max_yaw_deg"] = number6(w.attitude_error_max_axis_deg[2]);
  writeOscillation(j, "force", "N", w.force);
  writeOscillation(j, "pitch", "deg", w.pitch);
  writeOscillation(j, "yaw", "deg", w.yaw);
}

}  // namespace

void writeOscillationFields(nlohmann::ordered_json& phase, const PhaseMetrics& p) {
  writeWindow(phase, p.settled, false);
  phase["oscillation_verdict"] = p.oscillation_verdict;
  phase["oscillation_verdict_reason"] = p.oscillation_verdict_reason;
  nlohmann::ordered_json whole;
  writeWindow(whole, p.whole_phase, true);
  phase["whole_phase"] = whole;
}

}  // namespace aerobull::scenarios
