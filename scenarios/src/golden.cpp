#include "aerobull/scenarios/golden.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aerobull::scenarios {
namespace {

double metricOf(const PhaseMetrics& p, std::size_t i) {
  switch (i) {
    case 0:
      return p.force_mean_N;
    case 1:
      return p.omega_ratio_max_back;
    case 2:
      return p.omega_ratio_max_front;
    case 3:
      return p.settled.force_p99_N;
    default:
      return p.settled.force.amplitude;
  }
}

double floorOf(std::size_t i, const BandRule& rule) {
  switch (i) {
    case 1:
    case 2:
      return rule.floor_ratio;
    case 4:
      return rule.floor_amplitude_N;
    default:
      return rule.floor_force_N;
  }
}

// JSON has no NaN: a value not measured is null
nlohmann::ordered_json rounded4(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * 1e4) / 1e4 + 0.0)
                          : nlohmann::ordered_json(nullptr);
}

double numberOrNan(const nlohmann::json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

}  // namespace

Golden makeGolden(const std::string& scenario, const std::vector<std::uint64_t>& seeds,
                  const std::vector<RunRecord>& runs, const std::string& regenerate,
                  const BandRule& rule) {
  if (runs.empty()) throw std::runtime_error("golden: no runs to make a golden file from");
  Golden g;
  g.scenario = scenario;
  g.regenerate = regenerate;
  g.seeds = seeds;
  const std::size_t phases = runs.front().phases.size();
  for (std::size_t k = 0; k < phases; ++k) {
    GoldenPhase gp;
    gp.name = runs.front().phases[k].name;
    for (std::size_t m = 0; m < goldenMetricNames().size(); ++m) {
      double sum = 0.0, sq = 0.0;
      int n = 0;
      for (const RunRecord& r : runs) {
        if (k >= r.phases.size()) continue;
        const double v = metricOf(r.phases[k], m);
        sum += v;
        sq += v * v;
        ++n;
      }
      const double mean = sum / n;  // NaN when a seed did not measure it
      const double std = n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0;
      gp.values.push_back({mean, std::max(rule.sigmas * std, floorOf(m, rule))});
    }
    int stable = 0;
    for (const RunRecord& r : runs) stable += k < r.phases.size() && r.phases[k].stable ? 1 : 0;
    gp.stable_checked = stable == 0 || stable == static_cast<int>(runs.size());
    gp.stable = stable == static_cast<int>(runs.size());
    gp.oscillation_verdict = runs.front().phases[k].oscillation_verdict;
    for (const RunRecord& r : runs) {
      if (k >= r.phases.size() || r.phases[k].oscillation_verdict != gp.oscillation_verdict) {
        gp.oscillation_verdict.clear();
      }
    }
    g.phases.push_back(gp);
  }
  return g;
}

std::string goldenJson(const Golden& golden) {
  nlohmann::ordered_json j;
  j["scenario"] = golden.scenario;
  j["regenerate"] = golden.regenerate;
  j["band_rule"] =
      "band = max(4 x std across the seeds, floor); floor 0.25 N for forces and the force p99, "
      "0.01 for speed ratios, 0.05 N for the force oscillation amplitude; the verdicts are "
      "checked when every seed agreed (see scenarios/golden/README.md)";
  j["seeds"] = golden.seeds;
  auto phases = nlohmann::ordered_json::array();
  for (const GoldenPhase& p : golden.phases) {
    nlohmann::ordered_json r;
    r["name"] = p.name;
    for (std::size_t m = 0; m < p.values.size(); ++m) {
      r[goldenMetricNames()[m]] = {{"value", rounded4(p.values[m].value)},
                                   {"band", rounded4(p.values[m].band)}};
    }
    if (p.stable_checked) r["stable"] = p.stable;
    if (!p.oscillation_verdict.empty()) r["oscillation_verdict"] = p.oscillation_verdict;
    phases.push_back(r);
  }
  j["phases"] = phases;
  return j.dump(2) + "\n";
}

Golden loadGolden(const std::string& path) {
  // a folder opens as a stream and fails at the first read with the library's words
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(path + ": is a directory, not a golden file (allowed: a JSON file)");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the golden file");
  nlohmann::json j;
  try {
    in >> j;
    Golden g;
    g.scenario = j.at("scenario").get<std::string>();
    g.regenerate = j.value("regenerate", "");
    g.seeds = j.value("seeds", std::vector<std::uint64_t>{});
    for (const auto& p : j.at("phases")) {
      GoldenPhase gp;
      gp.name = p.at("name").get<std::string>();
      for (const std::string& m : goldenMetricNames()) {
        gp.values.push_back({numberOrNan(p.at(m).at("value")), numberOrNan(p.at(m).at("band"))});
      }
      gp.stable_checked = p.contains("stable");
      gp.stable = p.value("stable", true);
      gp.oscillation_verdict = p.value("oscillation_verdict", "");
      g.phases.push_back(gp);
    }
    return g;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": malformed golden file: " + e.what());
  }
}

std::vector<std::string> compareWithGolden(const Golden& golden, const RunRecord& run) {
  std::vector<std::string> out;
  if (run.phases.size() != golden.phases.size()) {
    out.push_back("run has " + std::to_string(run.phases.size()) + " phases, golden has " +
                  std::to_string(golden.phases.size()));
    return out;
  }
  for (std::size_t k = 0; k < golden.phases.size(); ++k) {
    const GoldenPhase& g = golden.phases[k];
    const PhaseMetrics& p = run.phases[k];
    for (std::size_t m = 0; m < g.values.size(); ++m) {
      if (std::isnan(g.values[m].value)) continue;  // a seed never measured it
      const double v = metricOf(p, m), off = std::abs(v - g.values[m].value);
      if (!(off <= g.values[m].band)) {  // a NaN run value is outside too
        out.push_back("phase " + g.name + ": " + goldenMetricNames()[m] + " " + fixed(v, 3) +
                      " outside " + fixed(g.values[m].value, 3) + " +- " +
                      fixed(g.values[m].band, 3) + " (by " + fixed(off - g.values[m].band, 3) +
                      ")");
      }
    }
    if (g.stable_checked && g.stable != p.stable) {
      out.push_back("phase " + g.name + ": verdict " + (p.stable ? "stable" : p.verdict) +
                    ", golden " + (g.stable ? "stable" : "unstable"));
    }
    if (!g.oscillation_verdict.empty() && g.oscillation_verdict != p.oscillation_verdict) {
      out.push_back("phase " + g.name + ": oscillation verdict " + p.oscillation_verdict + " (" +
                    p.oscillation_verdict_reason + "), golden " + g.oscillation_verdict);
    }
  }
  return out;
}

}  // namespace aerobull::scenarios
