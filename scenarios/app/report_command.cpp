// `aerobull report`: the reproduction table, paper vs simulation, from runs' summary.json.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "commands.hpp"

namespace aerobull::app {
namespace {

constexpr const char* kBegin = "<!-- results:begin (scripts/demo writes this table) -->";
constexpr const char* kEnd = "<!-- results:end -->";

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  // a value that rounds to zero prints as 0, not "-0.00" (the measured l at rest is ~-1e-5 m)
  return std::strtod(b, nullptr) == 0.0 ? std::string(b + (b[0] == '-' ? 1 : 0)) : b;
}

// a number field of summary.json; NaN when absent or null (not measured)
double numberOf(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

int reportCommand(const Paths& paths, const std::vector<std::string>& run_dirs,
                  const std::string& readme) {
  std::ostringstream t;
  // The paper's peak rotor speeds (0.85, 0.9 of max) cannot be steady values by statics: they
  // are compared with the whole phase's max / p99, the step's transient included.
  t << "| case | phase | delta_p [m] | l [m] | paper force [N] | sim force [N] (mean +- std) "
       "| sim force p99 / max [N] | force oscillation amplitude [N] | paper max speed ratio "
       "| sim back ratio, whole phase max / p99 | sim back / front ratio (settled max) | paper "
       "| simulation (verdict / oscillation verdict) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& dir : run_dirs) {
    nlohmann::json summary;
    std::ifstream in(dir + "/summary.json");
    if (!in) {
      std::cerr << dir << "/summary.json: cannot open (run aerobull run first)\n";
      return kExitInvalidInput;
    }
    try {
      in >> summary;
    } catch (const std::exception& e) {
      std::cerr << dir << "/summary.json: malformed: " << e.what() << "\n";
      return kExitInvalidInput;
    }
    const std::string name = summary.value("scenario", "");
    scenarios::Scenario scenario;
    try {
      scenario = scenarios::loadScenario(resolveScenarioPath(paths, name), paths.models_dir);
    } catch (const scenarios::ScenarioError& e) {
      std::cerr << e.messages().front() << "\n";
      return kExitInvalidInput;
    }
    for (const auto& p : summary.at("phases")) {
      const std::string phase = p.at("name");
      const scenarios::PaperPoint* paper = nullptr;
      for (const auto& pt : scenario.paper_points) {
        if (pt.phase == phase) paper = &pt;
      }
      if (!paper) continue;  // only phases the paper reports
      const bool done = p.value("completed", false);
      const nlohmann::json whole = p.value("whole_phase", nlohmann::json::object());
      // the whole phase also where a failure ended it: its peaks are what the paper compares
      const auto pair = [](const nlohmann::json& j, const char* a, const char* b, int decimals) {
        const double x = numberOf(j, a), y = numberOf(j, b);
        return std::isfinite(x) ? num(x, decimals) + " / " + num(y, decimals) : std::string("-");
      };
      // the frequency only of an oscillation: at noise level the FFT's peak is noise
      std::string oscillation = done ? num(numberOf(p, "force_oscillation_amplitude_N"), 2) : "-";
      const std::string verdict = p.value("oscillation_verdict", "-");
      const double f = numberOf(p, "force_oscillation_freq_Hz");
      if (done && verdict != "stable" && std::isfinite(f))
        oscillation += " at " + num(f, 2) + " Hz";
      t << "| " << name << " | " << phase << " | " << num(paper->delta_p_m, 1) << " | "
        << num(p.value("l_m", 0.0), 2) << " | " << num(paper->force_N, 0) << " | "
        << (done ? num(numberOf(p, "force_mean_N"), 1) + " +- " + num(numberOf(p, "force_std_N"), 2)
                 : "-")
        << " | " << (done ? pair(p, "force_p99_N", "force_max_N", 1) : "-") << " | " << oscillation
        << " | " << num(paper->max_speed_ratio, 2) << " | "
        << pair(whole, "omega_ratio_max_back", "omega_ratio_p99_back", 2) << " | "
        << (done ? pair(p, "omega_ratio_max_back", "omega_ratio_max_front", 2) : "-") << " | "
        << paper->behaviour << " | " << p.value("verdict", "") << " / " << verdict << " |\n";
    }
  }
  std::cout << t.str();
  if (readme.empty()) return kExitOk;

  std::ifstream rin(readme);
  std::stringstream text;
  text << rin.rdbuf();
  std::string s = text.str();
  const auto a = s.find(kBegin), b = s.find(kEnd);
  if (a == std::string::npos || b == std::string::npos || b < a) {
    std::cerr << readme << ": no results markers (" << kBegin << " ... " << kEnd << ")\n";
    return kExitInvalidInput;
  }
  s.replace(a, b - a, std::string(kBegin) + "\n" + t.str());
  scenarios::writeFileAtomically(readme, s);
  std::cerr << "updated the results table in " << readme << "\n";
  return kExitOk;
}

}  // namespace

CommandRunner registerReportCommand(CLI::App& app, const Paths& paths) {
  struct ReportArgs {
    std::vector<std::string> run_dirs;
    std::string readme;
  };
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report", "paper-vs-simulation table from run folders (markdown), optionally into a README");
  cmd->add_option("runs", args->run_dirs, "run output folders (with summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--readme", args->readme, "replace the results table in this file")
      ->check(CLI::ExistingFile);
  return [cmd, args, &paths] {
    return *cmd ? reportCommand(paths, args->run_dirs, args->readme) : -1;
  };
}

}  // namespace aerobull::app
