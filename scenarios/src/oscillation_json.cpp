#include "oscillation_json.hpp"

#include <string>

#include "phase_metrics_json.hpp"

namespace aerobull::scenarios {
namespace {

using nlohmann::ordered_json;

// every field of a window but `samples`, in file order: (key, member), shared = also a field of
// the original set for the settled window (written flat there already)
struct NumberField {
  const char* key;
  double WindowFigures::*member;
  bool shared;
};
const NumberField kStatistics[] = {
    {"force_mean_N", &WindowFigures::force_mean_N, true},
    {"force_std_N", &WindowFigures::force_std_N, true},
    {"force_min_N", &WindowFigures::force_min_N, false},
    {"force_max_N", &WindowFigures::force_max_N, true},
    {"force_p99_N", &WindowFigures::force_p99_N, false},
    {"omega_ratio_max_back", &WindowFigures::omega_ratio_max_back, true},
    {"omega_ratio_max_front", &WindowFigures::omega_ratio_max_front, true},
    {"omega_ratio_p99_back", &WindowFigures::omega_ratio_p99_back, false},
    {"omega_ratio_p99_front", &WindowFigures::omega_ratio_p99_front, false},
};
const char* const kAxes[] = {"roll", "pitch", "yaw"};
struct Signal {
  const char* name;
  const char* unit;
  OscillationFigures WindowFigures::*member;
};
const Signal kSignals[] = {{"force", "N", &WindowFigures::force},
                           {"pitch", "deg", &WindowFigures::pitch},
                           {"yaw", "deg", &WindowFigures::yaw}};

std::string axisKey(const char* axis) { return std::string("attitude_error_max_") + axis + "_deg"; }

struct SignalKeys {
  std::string freq, amplitude, growth;
};
SignalKeys keysOf(const Signal& s) {
  const std::string n = s.name;
  return {n + "_oscillation_freq_Hz", n + "_oscillation_amplitude_" + s.unit,
          n + "_envelope_growth_per_s"};
}

// `with_shared`: also the fields the original set already has for the settled window
void writeWindow(ordered_json& j, const WindowFigures& w, bool with_shared, bool micro) {
  const auto number = [micro](double v) { return micro ? roundedToMicro(v) : exactOrNull(v); };
  if (with_shared) j["samples"] = w.samples;
  for (const NumberField& f : kStatistics) {
    if (with_shared || !f.shared) j[f.key] = number(w.*f.member);
  }
  for (std::size_t a = 0; a < 3; ++a)
    j[axisKey(kAxes[a])] = number(w.attitude_error_max_axis_deg[a]);
  for (const Signal& s : kSignals) {
    const OscillationFigures& o = w.*s.member;
    const SignalKeys k = keysOf(s);
    j[k.freq] = number(o.freq_Hz);
    j[k.amplitude] = number(o.amplitude);
    j[k.growth] = number(o.envelope_growth_per_s);
  }
}

void readWindow(const ordered_json& j, WindowFigures& w, bool with_shared) {
  if (with_shared) w.samples = j.at("samples");
  for (const NumberField& f : kStatistics) {
    if (with_shared || !f.shared) w.*f.member = numberOrNan(j.at(f.key));
  }
  for (std::size_t a = 0; a < 3; ++a) {
    w.attitude_error_max_axis_deg[a] = numberOrNan(j.at(axisKey(kAxes[a])));
  }
  for (const Signal& s : kSignals) {
    OscillationFigures& o = w.*s.member;
    const SignalKeys k = keysOf(s);
    o.freq_Hz = numberOrNan(j.at(k.freq));
    o.amplitude = numberOrNan(j.at(k.amplitude));
    o.envelope_growth_per_s = numberOrNan(j.at(k.growth));
  }
}

}  // namespace

void writeOscillationFields(ordered_json& phase, const PhaseMetrics& p, bool micro) {
  writeWindow(phase, p.settled, false, micro);
  phase["oscillation_verdict"] = p.oscillation_verdict;
  phase["oscillation_verdict_reason"] = p.oscillation_verdict_reason;
  ordered_json whole;
  writeWindow(whole, p.whole_phase, true, micro);
  phase["whole_phase"] = whole;
}

void readOscillationFields(const ordered_json& phase, PhaseMetrics& p) {
  readWindow(phase, p.settled, false);
  p.oscillation_verdict = phase.at("oscillation_verdict");
  p.oscillation_verdict_reason = phase.at("oscillation_verdict_reason");
  readWindow(phase.at("whole_phase"), p.whole_phase, true);
}

}  // namespace aerobull::scenarios
