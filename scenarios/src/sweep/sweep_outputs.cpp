#include "aerobull/scenarios/sweep/sweep_outputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "../phase_metrics_json.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/sweep/sweep_plots.hpp"
#include "modes_json.hpp"

namespace aerobull::scenarios::sweep {
namespace {

using nlohmann::ordered_json;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::size_t measureIndex(const SweepHeader& h) {
  const auto it = std::find(h.phases.begin(), h.phases.end(), h.measure_phase);
  if (it == h.phases.end()) {
    throw std::runtime_error("sweep: measure phase " + h.measure_phase + " not among the phases");
  }
  return static_cast<std::size_t>(it - h.phases.begin());
}

// the measure phase of a point, when the run got there
const PhaseMetrics* measured(const PointResult& p, std::size_t measure) {
  if (measure >= p.phases.size() || p.phases[measure].samples == 0) return nullptr;
  return &p.phases[measure];
}

void number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  out += buf;
}

std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<MapCell> mapCells(const SweepResults& results) {
  const std::size_t measure = measureIndex(results.header);
  std::map<std::pair<double, double>, MapCell> cells;
  std::map<std::pair<double, double>, int> measured_points;
  for (const PointResult& p : results.points) {
    auto [it, fresh] = cells.try_emplace({p.delta_p_m, p.l_m});
    MapCell& c = it->second;
    if (fresh) c.damping_ratio = c.frequency_Hz = c.growth_rate_per_s = kNan;
    c.delta_p_m = p.delta_p_m;
    c.l_m = p.l_m;
    ++c.points;
    if (p.stable) c.stable_fraction += 1.0;
    if (const PhaseMetrics* m = measured(p, measure)) {
      c.force_mean_N += m->force_mean_N;
      c.omega_ratio_max_back = std::max(c.omega_ratio_max_back, m->omega_ratio_max_back);
      ++measured_points[{p.delta_p_m, p.l_m}];
    }
    // the least-damped mode of the cell (first point on ties: the grid's order)
    if (!p.modes.empty() && !(p.modes.front().damping_ratio >= c.damping_ratio)) {
      c.damping_ratio = p.modes.front().damping_ratio;
      c.frequency_Hz = p.modes.front().frequency_Hz;
      c.growth_rate_per_s = p.modes.front().growth_rate_per_s;
      c.dominant = p.modes.front().dominant;
    }
  }
  std::vector<MapCell> out;
  for (auto& [key, c] : cells) {
    const int n = measured_points[key];
    c.force_mean_N = n > 0 ? c.force_mean_N / n : kNan;
    if (n == 0) c.omega_ratio_max_back = kNan;
    c.stable_fraction /= c.points;
    out.push_back(c);
  }
  return out;
}

std::vector<ForceFactor> forceFactors(const SweepResults& results) {
  const std::size_t measure = measureIndex(results.header);
  const double weight_N = results.header.mass_kg * controller::kGravity_m_s2;
  std::map<double, double> best;  // l -> largest stable force
  for (const PointResult& p : results.points) {
    auto [it, fresh] = best.emplace(p.l_m, kNan);
    (void)fresh;
    const PhaseMetrics* m = measured(p, measure);
    if (p.stable && m && !(m->force_mean_N <= it->second)) it->second = m->force_mean_N;
  }
  std::vector<ForceFactor> out;
  for (const auto& [l, f] : best) out.push_back({l, f, f / weight_N});
  return out;
}

std::string sweepCsv(const SweepResults& results) {
  static const char* kMetrics[] = {"l_m",
                                   "force_mean_N",
                                   "force_std_N",
                                   "force_max_N",
                                   "omega_ratio_max_back",
                                   "omega_ratio_max_front",
                                   "attitude_error_max_deg",
                                   "contact_fraction",
                                   "stable",
                                   "verdict",
                                   "force_p99_N",
                                   "force_oscillation_freq_Hz",
                                   "force_oscillation_amplitude_N",
                                   "force_envelope_growth_per_s",
                                   "pitch_oscillation_amplitude_deg",
                                   "yaw_oscillation_amplitude_deg",
                                   "oscillation_verdict"};
  const SweepHeader& h = results.header;
  std::string out = "point,seed,delta_p_m,l_m";
  for (const std::string& c : h.columns) {
    if (c != "delta_p_m" && c != "l_m" && c != "seed") out += "," + c;
  }
  out += ",stable,failure";
  for (const std::string& phase : h.phases) {
    for (const char* m : kMetrics) out += "," + csvText(phase + "." + m);
  }
  for (int k = 1; k <= h.stability_modes; ++k) {
    for (const char* m : {"frequency_Hz", "damping_ratio", "growth_rate_per_s", "dominant"}) {
      out += ",mode" + std::to_string(k) + "." + m;
    }
  }
  out += "\n";
  for (const PointResult& p : results.points) {
    out += std::to_string(p.index) + "," + std::to_string(p.seed) + ",";
    number(out, p.delta_p_m);
    out += ",";
    number(out, p.l_m);
    for (const std::string& c : h.columns) {
      if (c == "delta_p_m" || c == "l_m" || c == "seed") continue;
      out += ",";
      for (const ParameterValue& v : p.values) {
        if (v.name == c) out += csvText(v.text);
      }
    }
    out += p.stable ? ",1," : ",0,";
    out += failureName(p.failure);
    for (const PhaseMetrics& m : p.phases) {
      for (double v : {m.l_m, m.force_mean_N, m.force_std_N, m.force_max_N, m.omega_ratio_max_back,
                       m.omega_ratio_max_front, m.attitude_error_max_deg, m.contact_fraction}) {
        out += ",";
        number(out, m.samples > 0 ? v : kNan);
      }
      out += m.stable ? ",1," : ",0,";
      out += csvText(m.verdict);
      // the settled window's oscillation figures (NaN when not measured)
      for (double v : {m.settled.force_p99_N, m.settled.force.freq_Hz, m.settled.force.amplitude,
                       m.settled.force.envelope_growth_per_s, m.settled.pitch.amplitude,
                       m.settled.yaw.amplitude}) {
        out += ",";
        number(out, v);
      }
      out += "," + csvText(m.oscillation_verdict);
    }
    // a point not linearized (sweep.json's stability.detail says why) has nan mode columns
    for (std::size_t k = 0; k < static_cast<std::size_t>(h.stability_modes); ++k) {
      const ModeFigures none{kNan, kNan, kNan, ""};
      const ModeFigures& m = k < p.modes.size() ? p.modes[k] : none;
      for (double v : {m.frequency_Hz, m.damping_ratio, m.growth_rate_per_s}) {
        out += ",";
        number(out, v);
      }
      out += "," + csvText(m.dominant);
    }
    out += "\n";
  }
  return out;
}

std::string stabilityMapCsv(const SweepResults& results) {
  std::string out = "delta_p_m,l_m,points,damping_ratio,frequency_Hz,growth_rate_per_s,dominant\n";
  for (const MapCell& c : mapCells(results)) {
    number(out, c.delta_p_m);
    out += ",";
    number(out, c.l_m);
    out += "," + std::to_string(c.points);
    for (double v : {c.damping_ratio, c.frequency_Hz, c.growth_rate_per_s}) {
      out += ",";
      number(out, v);
    }
    out += "," + csvText(c.dominant) + "\n";
  }
  return out;
}

std::string sweepJson(const SweepResults& results) {
  const SweepHeader& h = results.header;
  ordered_json j;
  j["grid"] = h.grid;
  j["description"] = h.description;
  j["base"] = h.base;
  j["seed"] = h.seed;
  j["model_hash"] = h.model_hash;
  j["plan_hash"] = h.plan_hash;
  j["measure_phase"] = h.measure_phase;
  if (h.stability_modes > 0) {
    j["stability"] = {{"phase", h.stability_phase}, {"modes", h.stability_modes}};
  }
  j["mass_kg"] = h.mass_kg;
  j["points_total"] = h.points_total;
  int stable = 0;
  for (const PointResult& p : results.points) stable += p.stable ? 1 : 0;
  j["points_stable"] = stable;
  ordered_json points = ordered_json::array();
  for (const PointResult& p : results.points) {
    ordered_json values = ordered_json::object();
    for (const ParameterValue& v : p.values) values[v.name] = v.text;
    ordered_json phases = ordered_json::array();
    for (const PhaseMetrics& m : p.phases) {
      phases.push_back(phaseMetricsJson(m, PhaseJsonPrecision::kMicro));
    }
    ordered_json r = {{"point", p.index},
                      {"seed", p.seed},
                      {"parameters", values},
                      {"delta_p_m", roundedToMicro(p.delta_p_m)},
                      {"l_m", roundedToMicro(p.l_m)},
                      {"stable", p.stable},
                      {"failure", failureName(p.failure)}};
    if (!p.failure_detail.empty()) r["failure_detail"] = p.failure_detail;
    r["phases"] = phases;
    if (h.stability_modes > 0) {
      r["stability"] = {{"phase", h.stability_phase}, {"modes", modesJson(p.modes, true)}};
      if (!p.stability_detail.empty()) r["stability"]["detail"] = p.stability_detail;
    }
    points.push_back(r);
  }
  j["points"] = points;
  ordered_json map = ordered_json::array();
  for (const MapCell& c : mapCells(results)) {
    map.push_back({{"delta_p_m", roundedToMicro(c.delta_p_m)},
                   {"l_m", roundedToMicro(c.l_m)},
                   {"points", c.points},
                   {"force_mean_N", roundedToMicro(c.force_mean_N)},
                   {"stable_fraction", roundedToMicro(c.stable_fraction)},
                   {"omega_ratio_max_back", roundedToMicro(c.omega_ratio_max_back)}});
    if (h.stability_modes > 0) {
      map.back()["least_damped"] = {{"frequency_Hz", roundedToMicro(c.frequency_Hz)},
                                    {"damping_ratio", roundedToMicro(c.damping_ratio)},
                                    {"growth_rate_per_s", roundedToMicro(c.growth_rate_per_s)},
                                    {"dominant", c.dominant}};
    }
  }
  j["map"] = map;
  ordered_json factors = ordered_json::array();
  for (const ForceFactor& f : forceFactors(results)) {
    factors.push_back({{"l_m", roundedToMicro(f.l_m)},
                       {"force_max_stable_N", roundedToMicro(f.force_max_stable_N)},
                       {"force_generation_factor", roundedToMicro(f.factor)}});
  }
  j["force_generation"] = factors;
  return j.dump(2) + "\n";
}

std::vector<std::string> writeSweepOutputs(const std::string& out_dir, const SweepResults& results,
                                           bool plots, const std::atomic<bool>* stop) {
  const std::filesystem::path dir(out_dir);
  std::vector<std::string> written = {(dir / "sweep.csv").string(), (dir / "sweep.json").string()};
  // every text first: a failure in any leaves none behind
  const std::string csv = sweepCsv(results), json = sweepJson(results);
  const bool stability = results.header.stability_modes > 0;
  const std::string map_csv = stability ? stabilityMapCsv(results) : "";
  writeFileAtomically(written[0], csv);
  writeFileAtomically(written[1], json);
  if (stability) {
    written.push_back((dir / "stability_map.csv").string());
    writeFileAtomically(written.back(), map_csv);
  }
  if (plots) {
    for (const std::string& png : writeSweepPlots(out_dir, results, stop)) written.push_back(png);
  }
  return written;
}

}  // namespace aerobull::scenarios::sweep
