#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../yaml_diagnostics.hpp"
#include "aerobull/scenarios/calibration/calibration.hpp"
#include "aerobull/scenarios/calibration/evaluator.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"

namespace aerobull::scenarios::calibration {
namespace {

namespace fs = std::filesystem;

// an optimization of more evaluations than this is a typo (each is a full set of runs)
constexpr int kMaxEvals = 100000;

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// "NAME:LINE: field: what (allowed: ...)" -> "what (allowed: ...)"
std::string whatOf(const std::string& message) {
  std::string rest = message;
  for (int i = 0; i < 2; ++i) {
    const auto colon = rest.find(": ");
    if (colon == std::string::npos) return rest;
    rest = rest.substr(colon + 2);
  }
  return rest;
}

class CalibrationReader : public YamlDiagnostics {
 public:
  using YamlDiagnostics::YamlDiagnostics;

  std::string text(const YAML::Node& n, const std::string& field, bool required, int line) {
    if (!n.IsDefined()) {
      if (required) error(line, field, "missing", "a non-empty string");
      return "";
    }
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n, field, "must be a non-empty string", "");
      return "";
    }
    return n.Scalar();
  }
};

std::string resolveScenario(const std::string& name, const std::string& base_dir,
                            const std::string& scenarios_dir) {
  const fs::path p(name);
  std::error_code ec;
  if (p.is_absolute()) return fs::exists(p) ? p.string() : "";
  if (fs::exists(fs::path(base_dir) / p)) return fs::absolute(fs::path(base_dir) / p, ec).string();
  const fs::path shipped = fs::path(scenarios_dir) / (name + ".yaml");
  return fs::exists(shipped) ? fs::absolute(shipped, ec).string() : "";
}

}  // namespace

std::string valueText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // %.17g is exact but noisy; the shortest of 10..17 digits that reads back the same is kept
  for (int digits = 10; digits < 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, v);
    if (std::strtod(shorter, nullptr) == v) return shorter;
  }
  return buf;
}

double toNormalized(const Parameter& p, double value) { return (value - p.min) / (p.max - p.min); }
double fromNormalized(const Parameter& p, double u) {
  // the bounds themselves come back exactly (u = 0 or 1), not up to rounding
  if (u <= 0.0) return p.min;
  if (u >= 1.0) return p.max;
  // 12 significant digits: 0.8, not 0.7999999999999999, in every output, and the run uses the
  // rounded value, so fitted.yaml re-runs bit for bit; 1e-12 of a value is far below any
  // optimizer step
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", p.min + u * (p.max - p.min));
  return std::strtod(buf, nullptr);
}

std::vector<std::string> scalarParameterNames(const Scenario& probe,
                                              const std::string& scenarios_dir,
                                              const std::string& models_dir) {
  // a list where a scalar parameter takes a number is refused with "not a finite number": the
  // grid's own word for "this parameter takes one real number" (vectors accept it, and the
  // seed wants an integer)
  std::vector<std::string> out;
  for (const std::string& name : sweep::sweepParameterNames()) {
    if (name == "seed") continue;  // the noise seed is the calibration's `seed`, not a fit
    try {
      pointGrid(probe.source_path, 1, {{name, "[1, 1, 1]"}}, scenarios_dir, models_dir);
    } catch (const ScenarioError& e) {
      if (e.messages().front().find("not a finite number") != std::string::npos) {
        out.push_back(name);
      }
    }
  }
  return out;
}

Calibration parseCalibration(const std::string& yaml_text, const std::string& name,
                             const std::string& base_dir, const std::string& scenarios_dir,
                             const std::string& models_dir) {
  std::vector<std::string> errors;
  CalibrationReader r(name, errors);
  YAML::Node root = parseYamlDocument(yaml_text, name);
  if (!root.IsMap()) throw ScenarioError({name + ":1: (file): expected a mapping of keys"});
  r.checkKeys(root, "",
              {"name", "description", "seed", "optimizer", "parameters", "scenarios", "targets"});
  Calibration c;
  c.source_path = name;
  c.name = r.text(root["name"], "name", true, 1);
  if (root["description"].IsDefined())
    c.description = r.text(root["description"], "description", false, 1);
  if (root["seed"].IsDefined()) {
    if (auto seed = r.seed(root["seed"], "seed")) c.seed = *seed;
  }

  // optimizer
  if (YAML::Node o = root["optimizer"]; o.IsDefined()) {
    if (!o.IsMap()) {
      r.error(o, "optimizer", "expected a mapping",
              "{algorithm, max_evals, rel_tol, initial_step}");
    } else {
      r.checkKeys(o, "optimizer", {"algorithm", "max_evals", "rel_tol", "initial_step"});
      if (o["algorithm"].IsDefined()) {
        const std::string a = o["algorithm"].IsScalar() ? o["algorithm"].Scalar() : "";
        if (a == "bobyqa") {
          c.optimizer.algorithm = Algorithm::kBobyqa;
        } else if (a == "sbplx") {
          c.optimizer.algorithm = Algorithm::kSbplx;
        } else {
          r.error(o["algorithm"], "optimizer.algorithm", "unknown algorithm '" + a + "'",
                  "bobyqa, sbplx");
        }
      }
      if (o["max_evals"].IsDefined()) {
        int m = 0;
        if (!o["max_evals"].IsScalar() || !YAML::convert<int>::decode(o["max_evals"], m) || m < 1 ||
            m > kMaxEvals) {
          r.error(o["max_evals"], "optimizer.max_evals", "not a whole number in range",
                  "1 .. " + std::to_string(kMaxEvals));
        } else {
          c.optimizer.max_evals = m;
        }
      }
      auto fraction = [&](const char* key, double& into) {
        if (!o[key].IsDefined()) return;
        const std::string field = std::string("optimizer.") + key;
        if (const auto v = r.finiteNumber(o[key], field)) {
          if (*v <= 0.0 || *v > 0.5) {
            r.error(o[key], field, shortest(*v) + " is out of range", "(0, 0.5] (normalized)");
          } else {
            into = *v;
          }
        }
      };
      fraction("rel_tol", c.optimizer.rel_tol);
      fraction("initial_step", c.optimizer.initial_step);
    }
  }

  // scenarios: loaded first, the other sections refer to them
  const YAML::Node scen = root["scenarios"];
  if (!scen.IsDefined() || !scen.IsSequence() || scen.size() == 0) {
    r.error(scen.IsDefined() ? CalibrationReader::lineOf(scen) : 1, "scenarios",
            scen.IsDefined() ? "must be a non-empty list" : "missing",
            "a list of scenario files or shipped scenario names");
  }
  for (std::size_t i = 0; scen.IsSequence() && i < scen.size(); ++i) {
    const std::string field = "scenarios[" + std::to_string(i) + "]";
    const std::string s = r.text(scen[i], field, true, CalibrationReader::lineOf(scen));
    if (s.empty()) continue;
    if (std::any_of(c.scenarios.begin(), c.scenarios.end(),
                    [&](const CalibrationScenario& x) { return x.name == s; })) {
      r.error(scen[i], field, "listed twice: " + s, "each scenario once");
      continue;
    }
    const std::string path = resolveScenario(s, base_dir, scenarios_dir);
    if (path.empty()) {
      r.error(scen[i], field, "no such scenario: " + s,
              "a scenario file relative to the calibration file, or a shipped scenario name");
      continue;
    }
    try {
      c.scenarios.push_back({s, path, loadScenario(path, models_dir)});
    } catch (const ScenarioError& e) {
      // the scenario's own problems name its own file and line
      for (const std::string& m : e.messages()) errors.push_back(m);
    }
  }
  if (!errors.empty()) throw ScenarioError(errors);

  // parameters
  const std::vector<std::string> scalars =
      scalarParameterNames(c.scenarios.front().base, scenarios_dir, models_dir);
  const YAML::Node params = root["parameters"];
  if (!params.IsDefined() || !params.IsSequence() || params.size() == 0) {
    r.error(params.IsDefined() ? CalibrationReader::lineOf(params) : 1, "parameters",
            params.IsDefined() ? "must be a non-empty list" : "missing",
            "a list of {name, initial, min, max, source}");
  }
  for (std::size_t i = 0; params.IsSequence() && i < params.size(); ++i) {
    const std::string path = "parameters[" + std::to_string(i) + "]";
    const YAML::Node p = params[i];
    if (!p.IsMap()) {
      r.error(p, path, "expected a mapping", "{name, initial, min, max, source}");
      continue;
    }
    r.checkKeys(p, path, {"name", "initial", "min", "max", "source"});
    Parameter par;
    par.line = CalibrationReader::lineOf(p);
    par.name = r.text(p["name"], path + ".name", true, par.line);
    if (!par.name.empty() && std::find(scalars.begin(), scalars.end(), par.name) == scalars.end()) {
      r.error(p["name"], path + ".name", "not a scalar sweep parameter: " + par.name,
              YamlDiagnostics::joinList(scalars));
      continue;
    }
    if (std::any_of(c.parameters.begin(), c.parameters.end(),
                    [&](const Parameter& x) { return x.name == par.name; })) {
      r.error(p["name"], path + ".name", "listed twice: " + par.name, "each parameter once");
      continue;
    }
    if (p["source"].IsDefined())
      par.source = r.text(p["source"], path + ".source", false, par.line);
    // bounds: both present and finite, min < max, initial inside
    bool bounds_ok = !par.name.empty();
    for (const char* key : {"min", "max"}) {
      const std::string field = path + "." + key;
      if (!p[key].IsDefined()) {
        r.error(par.line, field, "missing", "a number");
        bounds_ok = false;
      } else if (const auto v = r.finiteNumber(p[key], field)) {
        (std::string(key) == "min" ? par.min : par.max) = *v;
      } else {
        bounds_ok = false;
      }
    }
    if (!bounds_ok) continue;
    if (!(par.min < par.max)) {
      r.error(p["max"], path + ".max",
              "empty bounds: max " + shortest(par.max) + " is not above min " + shortest(par.min),
              "min < max");
      continue;
    }
    par.initial = 0.5 * (par.min + par.max);
    if (p["initial"].IsDefined()) {
      const auto v = r.finiteNumber(p["initial"], path + ".initial");
      if (!v) continue;
      if (*v < par.min || *v > par.max) {
        r.error(p["initial"], path + ".initial", shortest(*v) + " is outside the bounds",
                shortest(par.min) + " .. " + shortest(par.max));
        continue;
      }
      par.initial = *v;
    }
    // each bound must make a loadable scenario of each listed one: the scenario loader's range
    // is the parameter's allowed range
    for (const char* key : {"min", "max"}) {
      const double v = std::string(key) == "min" ? par.min : par.max;
      for (const CalibrationScenario& s : c.scenarios) {
        try {
          pointGrid(s.path, c.seed, {{par.name, valueText(v)}}, scenarios_dir, models_dir);
        } catch (const ScenarioError& e) {
          for (const std::string& m : e.messages()) {
            r.error(p[key], path + "." + key, whatOf(m) + " in " + s.name, "");
          }
        }
      }
    }
    c.parameters.push_back(par);
  }

  // targets
  const YAML::Node targets = root["targets"];
  if (!targets.IsDefined() || !targets.IsSequence() || targets.size() == 0) {
    r.error(targets.IsDefined() ? CalibrationReader::lineOf(targets) : 1, "targets",
            targets.IsDefined() ? "must be a non-empty list" : "missing",
            "a list of {scenario, phase, metric, value, scale, weight} or trend targets");
  }
  std::vector<std::string> scenario_names;
  for (const CalibrationScenario& s : c.scenarios) scenario_names.push_back(s.name);
  for (std::size_t i = 0; targets.IsSequence() && i < targets.size(); ++i) {
    const std::string path = "targets[" + std::to_string(i) + "]";
    const YAML::Node t = targets[i];
    if (!t.IsMap()) {
      r.error(t, path, "expected a mapping", "{scenario, phase, metric, value, scale, weight}");
      continue;
    }
    r.checkKeys(
        t, path,
        {"scenario", "phase", "phases", "metric", "value", "trend", "scale", "weight", "source"});
    Target target;
    target.line = CalibrationReader::lineOf(t);
    bool ok = true;
    // the scenario: optional when only one is listed
    const CalibrationScenario* sc = nullptr;
    if (t["scenario"].IsDefined()) {
      target.scenario = r.text(t["scenario"], path + ".scenario", true, target.line);
      for (const CalibrationScenario& s : c.scenarios) {
        if (s.name == target.scenario) sc = &s;
      }
      if (!sc && !target.scenario.empty()) {
        r.error(t["scenario"], path + ".scenario", "not in scenarios: " + target.scenario,
                YamlDiagnostics::joinList(scenario_names));
      }
    } else if (c.scenarios.size() == 1) {
      sc = &c.scenarios.front();
      target.scenario = sc->name;
    } else {
      r.error(target.line, path + ".scenario", "missing",
              YamlDiagnostics::joinList(scenario_names));
    }
    // the metric
    target.metric = r.text(t["metric"], path + ".metric", true, target.line);
    if (!target.metric.empty() && !findMetric(target.metric)) {
      r.error(t["metric"], path + ".metric", "unknown metric " + target.metric, metricNamesText());
      ok = false;
    }
    // value or trend
    const bool has_value = t["value"].IsDefined(), has_trend = t["trend"].IsDefined();
    if (has_value == has_trend) {
      r.error(target.line, path, has_value ? "both value and trend" : "neither value nor trend",
              "value: NUMBER with phase:, or trend: increasing | decreasing with phases:");
      continue;
    }
    target.kind = has_value ? TargetKind::kValue : TargetKind::kTrend;
    std::vector<std::string> phase_names;
    if (sc) {
      for (const Phase& ph : sc->base.phases) phase_names.push_back(ph.name);
    }
    auto phaseOf = [&](const YAML::Node& n, const std::string& field) -> const Phase* {
      const std::string s = r.text(n, field, true, target.line);
      if (s.empty() || !sc) return nullptr;
      for (const Phase& ph : sc->base.phases) {
        if (ph.name == s) return &ph;
      }
      r.error(n, field, "no such phase in " + sc->name + ": " + s,
              YamlDiagnostics::joinList(phase_names));
      return nullptr;
    };
    if (target.kind == TargetKind::kValue) {
      if (t["phases"].IsDefined()) {
        r.error(t["phases"], path + ".phases", "a value target has one phase", "phase: NAME");
        ok = false;
      }
      if (const Phase* ph = phaseOf(t["phase"], path + ".phase")) {
        target.phases.push_back(ph->name);
      } else {
        ok = false;
      }
      if (const auto v = r.finiteNumber(t["value"], path + ".value")) {
        target.value = *v;
      } else {
        ok = false;
      }
    } else {
      const std::string trend = t["trend"].IsScalar() ? t["trend"].Scalar() : "";
      if (trend == "increasing") {
        target.trend_sign = 1;
      } else if (trend == "decreasing") {
        target.trend_sign = -1;
      } else {
        r.error(t["trend"], path + ".trend", "unknown trend '" + trend + "'",
                "increasing, decreasing");
        ok = false;
      }
      if (t["phase"].IsDefined()) {
        r.error(t["phase"], path + ".phase", "a trend target has a list of phases",
                "phases: [A, B, ...]");
        ok = false;
      }
      const YAML::Node ps = t["phases"];
      if (!ps.IsDefined() || !ps.IsSequence() || ps.size() < 2) {
        r.error(ps.IsDefined() ? CalibrationReader::lineOf(ps) : target.line, path + ".phases",
                ps.IsDefined() ? "needs at least 2 phases" : "missing",
                "a list of 2 or more push phases with different delta_p");
        ok = false;
      }
      std::vector<double> dps;
      for (std::size_t k = 0; ps.IsSequence() && k < ps.size(); ++k) {
        const std::string field = path + ".phases[" + std::to_string(k) + "]";
        const Phase* ph = phaseOf(ps[k], field);
        if (!ph) {
          ok = false;
          continue;
        }
        if (!ph->delta_p_m) {
          r.error(ps[k], field, ph->name + " is a waypoint phase (no delta_p)", "push phases");
          ok = false;
          continue;
        }
        target.phases.push_back(ph->name);
        dps.push_back(*ph->delta_p_m);
      }
      if (ok && std::all_of(dps.begin(), dps.end(), [&](double d) { return d == dps.front(); })) {
        r.error(ps, path + ".phases", "every phase has the same delta_p: no slope",
                "push phases with different delta_p");
        ok = false;
      }
    }
    if (t["scale"].IsDefined()) {
      if (const auto v = r.finiteNumber(t["scale"], path + ".scale")) {
        if (*v <= 0.0) {
          r.error(t["scale"], path + ".scale", shortest(*v) + " is not positive", "> 0");
          ok = false;
        }
        target.scale = *v;
      }
    }
    if (t["weight"].IsDefined()) {
      if (const auto v = r.finiteNumber(t["weight"], path + ".weight")) {
        if (*v < 0.0) {
          r.error(t["weight"], path + ".weight", shortest(*v) + " is negative", ">= 0");
          ok = false;
        }
        target.weight = *v;
      }
    }
    if (t["source"].IsDefined())
      target.source = r.text(t["source"], path + ".source", false, target.line);
    if (ok && sc) c.targets.push_back(target);
  }
  if (!errors.empty()) throw ScenarioError(errors);
  return c;
}

Calibration loadCalibration(const std::string& path, const std::string& scenarios_dir,
                            const std::string& models_dir) {
  std::ifstream in(path);
  if (!in) throw ScenarioError({path + ":0: (file): cannot open the calibration file"});
  std::stringstream text;
  text << in.rdbuf();
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  return parseCalibration(text.str(), path, dir.string(), scenarios_dir, models_dir);
}

}  // namespace aerobull::scenarios::calibration
