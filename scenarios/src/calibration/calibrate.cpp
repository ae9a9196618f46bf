#include "aerobull/scenarios/calibration/calibrate.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "aerobull/scenarios/gnuplot.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/plots.hpp"

namespace aerobull::scenarios::calibration {
namespace {

namespace fs = std::filesystem;

std::string num(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// YAML double-quoted string
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

nlohmann::json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string targetValueText(const Target& t) {
  if (t.kind == TargetKind::kTrend) return t.trend_sign > 0 ? "increasing" : "decreasing";
  return num(t.value);
}

std::string phasesText(const Target& t) {
  std::string out;
  for (const std::string& p : t.phases) out += (out.empty() ? "" : ", ") + p;
  return out;
}

// a grid resolves a bare name as a shipped scenario; anything else goes in as its full path
std::string gridBase(const CalibrationScenario& s) {
  const bool shipped_name = s.name.find('/') == std::string::npos &&
                            fs::path(s.name).extension() != ".yaml" &&
                            fs::path(s.path).stem() == s.name;
  return shipped_name ? s.name : s.path;
}

nlohmann::json outcomeJson(const Calibration& c, const EvaluationOutcome& e) {
  nlohmann::json j;
  j["cost"] = e.cost;
  for (std::size_t i = 0; i < c.parameters.size(); ++i)
    j["values"][c.parameters[i].name] = e.values[i];
  for (const ScenarioOutcome& r : e.runs) {
    nlohmann::json run{{"scenario", r.scenario}, {"measured", r.measured}, {"problem", r.problem}};
    for (const PhaseMetrics& p : r.phases) {
      nlohmann::json ph{{"name", p.name},
                        {"delta_p_m", jsonNumber(p.delta_p_m)},
                        {"samples", p.samples},
                        {"stable", p.stable},
                        {"verdict", p.verdict}};
      for (const MetricSpec& m : calibrationMetrics()) ph[m.name] = jsonNumber(m.value(p));
      run["phases"].push_back(ph);
    }
    j["runs"].push_back(run);
  }
  for (std::size_t i = 0; i < c.targets.size(); ++i) {
    j["targets"].push_back({{"target", describeTarget(c.targets[i])},
                            {"model", jsonNumber(e.targets[i].model)},
                            {"residual", e.targets[i].residual}});
  }
  return j;
}

std::string convergenceScript(const CalibrationRun& run, const std::string& png) {
  // costs can be 0 (every target met): a log axis then leaves those points out
  bool all_positive = true;
  for (const EvaluationOutcome& e : run.evaluations) all_positive = all_positive && e.cost > 0.0;
  std::ostringstream g;
  g << "set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'\n"
    << "set output '" << png << "'\nset grid\nset key top right\n"
    << "set title 'calibration: cost per evaluation and best so far'\n"
    << "set xlabel 'evaluation'\nset ylabel 'cost = sum w r^2'\n"
    << (all_positive ? "set logscale y\n" : "") << "$c << EOD\n";
  for (std::size_t i = 0; i < run.evaluations.size(); ++i) {
    double best = run.evaluations[0].cost;
    for (std::size_t k = 0; k <= i; ++k) best = std::min(best, run.evaluations[k].cost);
    g << i << " " << num(run.evaluations[i].cost, "%.10g") << " " << num(best, "%.10g") << "\n";
  }
  g << "EOD\nplot $c using 1:2 with points pt 7 ps 0.8 title 'cost', "
    << "'' using 1:3 with steps lw 2 title 'best so far'\n";
  return g.str();
}

}  // namespace

CalibrationRun runCalibration(const Calibration& calibration, const Evaluator& evaluator,
                              const OptimizerOptions& options,
                              const CalibrationProgress& progress) {
  CalibrationRun run;
  run.options = options;
  std::vector<double> x0;
  for (const Parameter& p : calibration.parameters) x0.push_back(toNormalized(p, p.initial));
  double best = 0.0;
  const Objective cost = [&](const std::vector<double>& x) {
    std::vector<double> values;
    for (std::size_t i = 0; i < x.size(); ++i) {
      // the initial point runs at its value as written, not through the round trip
      values.push_back(run.evaluations.empty() && x[i] == x0[i]
                           ? calibration.parameters[i].initial
                           : fromNormalized(calibration.parameters[i], x[i]));
    }
    run.evaluations.push_back(evaluator.evaluate(values));
    const double c = run.evaluations.back().cost;
    if (run.evaluations.size() == 1 || c < best) {
      best = c;
      run.best = run.evaluations.size() - 1;
    }
    if (progress) progress(static_cast<int>(run.evaluations.size()), options.max_evals, best);
    return c;
  };
  run.stop_reason = minimizeNormalized(cost, x0, options).stop_reason;
  return run;
}

std::string planText(const Calibration& c, const OptimizerOptions& o) {
  std::ostringstream s;
  s << "calibration " << c.name << " (" << c.source_path << "), seed " << c.seed << "\n"
    << "optimizer: " << algorithmName(o.algorithm) << ", max_evals " << o.max_evals << ", rel_tol "
    << num(o.rel_tol) << ", initial_step " << num(o.initial_step) << " (normalized)\n"
    << "parameters (" << c.parameters.size() << "):\n";
  for (const Parameter& p : c.parameters) {
    s << "  " << p.name << ": initial " << num(p.initial) << ", bounds [" << num(p.min) << ", "
      << num(p.max) << "]" << (p.source.empty() ? "" : "; " + p.source) << "\n";
  }
  s << "scenarios (" << c.scenarios.size() << ", run in parallel at every evaluation):\n";
  for (const CalibrationScenario& sc : c.scenarios) {
    s << "  " << sc.name << ": " << sc.path << " (" << num(sc.base.duration_s()) << " s)\n";
  }
  s << "targets (" << c.targets.size() << "):\n";
  for (const Target& t : c.targets) {
    s << "  " << describeTarget(t);
    if (t.kind == TargetKind::kValue) s << " = " << num(t.value);
    s << ", scale " << num(t.scale) << ", weight " << num(t.weight)
      << (t.source.empty() ? "" : "; " + t.source) << "\n";
  }
  return s.str();
}

std::string fittedYaml(const Calibration& c, const CalibrationRun& run) {
  const EvaluationOutcome& f = run.fitted();
  const CalibrationScenario& base = c.scenarios.front();
  std::ostringstream y;
  y << "# aerobull calibrate: fitted parameters of " << c.name << " (" << c.source_path
    << "),\n# cost " << num(f.cost) << " at evaluation " << run.best << " of "
    << run.evaluations.size() << " (initial cost " << num(run.initial().cost) << "; "
    << run.stop_reason << ").\n"
    << "# A sweep grid file: `aerobull sweep fitted.yaml` re-runs " << base.name
    << " at the fitted values with the\n# calibration's seed. Its `points:` entry (sweep "
       "parameter names) fits any grid.\n";
  if (c.scenarios.size() > 1) {
    y << "# The calibration also ran:";
    for (std::size_t i = 1; i < c.scenarios.size(); ++i) y << " " << c.scenarios[i].name;
    y << " (a grid has one base).\n";
  }
  y << "name: " << quoted(c.name + "_fitted") << "\n"
    << "description: " << quoted("fitted by aerobull calibrate from " + c.name) << "\n"
    << "base: " << quoted(gridBase(base)) << "\n"
    << "points:\n";
  for (const Parameter& p : c.parameters) {
    y << "  # " << p.name << ": bounds [" << valueText(p.min) << ", " << valueText(p.max)
      << "], initial " << valueText(p.initial) << (p.source.empty() ? "" : "; source: " + p.source)
      << "\n";
  }
  y << "  - {seed: " << c.seed;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    y << ", " << c.parameters[i].name << ": " << valueText(f.values[i]);
  }
  y << "}\n";
  return y.str();
}

std::string residualsMarkdown(const Calibration& c, const CalibrationRun& run) {
  const EvaluationOutcome& i0 = run.initial();
  const EvaluationOutcome& f = run.fitted();
  std::ostringstream m;
  m << "# Calibration " << c.name << "\n\n"
    << "Cost sum w r^2: initial " << num(i0.cost) << ", fitted " << num(f.cost) << " (evaluation "
    << run.best << " of " << run.evaluations.size() << ", " << run.stop_reason << ").\n"
    << "Residual r = (model - target) / scale; for a trend, model is the least-squares slope "
       "over delta_p [unit/m] and r = max(0, -sign x slope) / scale. A failed or unstable run "
       "gives r = "
    << num(kFailedResidual) << ".\n\n"
    << "| parameter | initial | fitted | min | max | source |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < c.parameters.size(); ++k) {
    const Parameter& p = c.parameters[k];
    m << "| " << p.name << " | " << num(i0.values[k]) << " | " << num(f.values[k]) << " | "
      << num(p.min) << " | " << num(p.max) << " | " << p.source << " |\n";
  }
  m << "\n| target | scenario | phase(s) | metric | target value | initial model | initial r | "
       "fitted model | fitted r | weight | source |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < c.targets.size(); ++k) {
    const Target& t = c.targets[k];
    m << "| " << k << " | " << t.scenario << " | " << phasesText(t) << " | " << t.metric
      << (t.kind == TargetKind::kTrend ? " (slope)" : "") << " | " << targetValueText(t) << " | "
      << num(i0.targets[k].model, "%.4g") << " | " << num(i0.targets[k].residual, "%.3g") << " | "
      << num(f.targets[k].model, "%.4g") << " | " << num(f.targets[k].residual, "%.3g") << " | "
      << num(t.weight) << " | " << t.source << " |\n";
  }
  for (const ScenarioOutcome& r : f.runs) {
    if (!r.measured)
      m << "\nFitted run of " << r.scenario << " not measured: " << r.problem << "\n";
  }
  return m.str();
}

std::string convergenceCsv(const Calibration& c, const CalibrationRun& run) {
  std::ostringstream s;
  s << "evaluation,cost,best_cost";
  for (const Parameter& p : c.parameters) s << "," << p.name;
  s << "\n";
  double best = 0.0;
  for (std::size_t i = 0; i < run.evaluations.size(); ++i) {
    const EvaluationOutcome& e = run.evaluations[i];
    best = i == 0 ? e.cost : std::min(best, e.cost);
    s << i << "," << num(e.cost, "%.10g") << "," << num(best, "%.10g");
    for (double v : e.values) s << "," << valueText(v);
    s << "\n";
  }
  return s.str();
}

std::string calibrationJson(const Calibration& c, const CalibrationRun& run,
                            const std::map<std::string, std::string>& scene_hashes,
                            const std::string& command) {
  nlohmann::json j;
  j["name"] = c.name;
  j["description"] = c.description;
  j["source"] = c.source_path;
  j["command"] = command;
  j["seed"] = c.seed;
  j["optimizer"] = {{"algorithm", algorithmName(run.options.algorithm)},
                    {"max_evals", run.options.max_evals},
                    {"rel_tol", run.options.rel_tol},
                    {"initial_step", run.options.initial_step},
                    {"normalized", "each parameter u = (v - min) / (max - min) in [0, 1]"}};
  j["stop_reason"] = run.stop_reason;
  j["failed_residual"] = kFailedResidual;
  for (const Parameter& p : c.parameters) {
    j["parameters"].push_back({{"name", p.name},
                               {"initial", p.initial},
                               {"min", p.min},
                               {"max", p.max},
                               {"source", p.source}});
  }
  for (const CalibrationScenario& s : c.scenarios) {
    j["scenarios"].push_back(
        {{"name", s.name},
         {"path", s.path},
         {"model_hash",
          scene_hashes.count(s.base.scene_path) ? scene_hashes.at(s.base.scene_path) : ""}});
  }
  for (const Target& t : c.targets) {
    nlohmann::json tj{{"scenario", t.scenario}, {"phases", t.phases}, {"metric", t.metric},
                      {"scale", t.scale},       {"weight", t.weight}, {"source", t.source}};
    if (t.kind == TargetKind::kValue) {
      tj["value"] = t.value;
    } else {
      tj["trend"] = t.trend_sign > 0 ? "increasing" : "decreasing";
    }
    j["targets"].push_back(tj);
  }
  j["best_evaluation"] = run.best;
  j["initial"] = outcomeJson(c, run.initial());
  j["fitted"] = outcomeJson(c, run.fitted());
  for (const EvaluationOutcome& e : run.evaluations) {
    nlohmann::json ej{{"cost", e.cost}};
    for (std::size_t i = 0; i < c.parameters.size(); ++i)
      ej["values"][c.parameters[i].name] = e.values[i];
    for (const TargetOutcome& t : e.targets) ej["residuals"].push_back(t.residual);
    j["evaluations"].push_back(ej);
  }
  return j.dump(2) + "\n";
}

std::vector<std::string> writeCalibrationOutputs(
    const std::string& out_dir, const Calibration& calibration, const CalibrationRun& run,
    const std::map<std::string, std::string>& scene_hashes, const std::string& command,
    bool plots) {
  const fs::path dir(out_dir);
  // every text first, so nothing is half-done when one of them throws
  const std::vector<std::pair<std::string, std::string>> texts = {
      {"fitted.yaml", fittedYaml(calibration, run)},
      {"residuals.md", residualsMarkdown(calibration, run)},
      {"convergence.csv", convergenceCsv(calibration, run)},
      {"calibration.json", calibrationJson(calibration, run, scene_hashes, command)},
  };
  // the plot into a temporary file: a missing gnuplot stops here, before any file goes in
  const fs::path tmp_png = dir / ".convergence.png.tmp.png";
  std::error_code ec;
  if (plots) {
    // drawn under the hidden name, renamed with the texts below
    drawWithGnuplot(dir.string(), tmp_png.filename().string(),
                    [&run](const std::string& png) { return convergenceScript(run, png); });
  }
  // each text complete in its temporary file before any takes its name
  std::vector<std::string> written;
  for (const auto& [file, text] : texts) {
    try {
      writeFileAtomically((dir / ("." + file + ".tmp")).string(), text);
    } catch (...) {
      for (const auto& [f, t] : texts) fs::remove(dir / ("." + f + ".tmp"), ec);
      fs::remove(tmp_png, ec);
      throw;
    }
  }
  for (const auto& [file, text] : texts) {
    fs::rename(dir / ("." + file + ".tmp"), dir / file, ec);
    if (ec) throw std::runtime_error((dir / file).string() + ": cannot rename into place");
    written.push_back((dir / file).string());
  }
  if (plots) {
    fs::rename(tmp_png, dir / "convergence.png", ec);
    if (ec)
      throw std::runtime_error((dir / "convergence.png").string() + ": cannot rename into place");
    written.push_back((dir / "convergence.png").string());
  }
  return written;
}

}  // namespace aerobull::scenarios::calibration
