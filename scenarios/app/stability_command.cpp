// `aerobull stability SCENARIO [--phase NAME | --at T]`: runs the scenario to the settled point
// of a phase (or to a time), linearizes the closed loop over one control period there
// (scenarios/stability/linearize.hpp) and prints its modes, least damped first.
// Exit 0: every mode decays; 1: a mode grows (Re s > 0); 2: invalid input; 3: could not run.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerobull/scenarios/closed_loop.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/stability/linearize.hpp"
#include "aerobull/scenarios/stability/stability_json.hpp"
#include "commands.hpp"

namespace aerobull::app {
namespace {

struct StabilityArgs {
  std::string scenario;
  std::string phase;
  std::optional<double> at_s;
  std::optional<std::uint64_t> seed;
  double step_scale = 1.0;
  int top_components = 3;
  int max_modes = 0;  ///< 0: all
  bool json = false;
  bool benchmark = false;
};

int stability(const Paths& paths, const StabilityArgs& args) {
  scenarios::Scenario scenario;
  try {
    scenario = scenarios::loadScenario(resolveScenarioPath(paths, args.scenario), paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  scenarios::stability::LinearizableScenario smooth =
      scenarios::stability::linearizable(std::move(scenario));
  scenarios::RunOptions run_options;
  run_options.seed = args.seed;
  scenarios::ClosedLoop loop(std::move(smooth.scenario), run_options);

  double target_s = 0.0;
  int phase = 0;
  try {
    if (!args.phase.empty()) {
      phase = scenarios::stability::phaseIndex(loop.scenario(), args.phase);
      target_s = scenarios::stability::settledPoint_s(loop, phase);
    } else if (args.at_s) {
      target_s = *args.at_s;
      const double end_s = loop.phaseStart_s(static_cast<int>(loop.scenario().phases.size()));
      if (!(target_s >= 0.0) || target_s >= end_s) {
        std::cerr << "--at: " << target_s << " s is not within the scenario (allowed: [0, " << end_s
                  << ") s)\n";
        return kExitInvalidInput;
      }
    } else {
      std::cerr << "aerobull stability: give --phase NAME or --at T\n";
      return kExitInvalidInput;
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "aerobull stability: " << e.what() << "\n";
    return kExitInvalidInput;
  }

  // with --benchmark, keep the start of the phase the point lies in to time its nonlinear run
  std::optional<scenarios::ClosedLoopSnapshot> phase_start;
  int bench_phase = -1;
  if (args.benchmark) {
    bench_phase = 0;
    while (bench_phase + 1 < static_cast<int>(loop.scenario().phases.size()) &&
           loop.phaseStart_s(bench_phase + 1) <= target_s + 1e-9) {
      ++bench_phase;
    }
    if (!loop.runUntil(loop.phaseStart_s(bench_phase))) {
      std::cerr << "aerobull stability: the run ended (" << loop.monitor().detail()
                << ") before the phase started\n";
      return kExitCouldNotRun;
    }
    phase_start = loop.snapshot();
  }
  if (!loop.runUntil(target_s)) {
    std::cerr << "aerobull stability: the run ended at t = " << loop.time_s() << " s ("
              << loop.monitor().detail() << ") before the linearization point " << target_s
              << " s\n";
    return kExitCouldNotRun;
  }

  scenarios::stability::LinearizationOptions options;
  options.step_scale = args.step_scale;
  options.modal.top_components = args.top_components;
  const scenarios::stability::Linearization lin = scenarios::stability::linearize(loop, options);

  double run_wall_s = -1.0;
  int run_steps = 0;
  if (phase_start) {
    loop.restore(*phase_start);
    const auto start = std::chrono::steady_clock::now();
    for (run_steps = 0; run_steps < loop.phaseSteps(bench_phase) && loop.step(); ++run_steps) {
    }
    run_wall_s = secondsSince(start);
  }

  scenarios::stability::Linearization shown = lin;
  if (args.max_modes > 0 && static_cast<int>(shown.modes.size()) > args.max_modes) {
    shown.modes.resize(static_cast<std::size_t>(args.max_modes));
  }
  const bool unstable = !lin.modes.empty() && lin.modes.front().growth_rate_per_s > 0.0;
  if (args.json) {
    nlohmann::ordered_json j = scenarios::stability::linearizationJson(loop.scenario().name, shown);
    j["replaced_for_linearization"] = smooth.replaced;
    if (phase_start) {
      j["benchmark"] = {
          {"phase", loop.scenario().phases[static_cast<std::size_t>(bench_phase)].name},
          {"nonlinear_run_wall_time_s", run_wall_s},
          {"nonlinear_run_periods", run_steps},
          {"linearization_wall_time_s", lin.wall_time_s},
          {"linearization_periods", 2 * lin.A.cols()}};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "# " << loop.scenario().name << ", phase " << lin.phase_name
              << ", t = " << std::fixed << std::setprecision(3) << lin.time_s
              << " s: " << lin.A.rows() << " states, T = " << lin.period_s * 1000.0
              << " ms, noise off\n";
    for (const std::string& line : smooth.replaced) std::cout << "# replaced: " << line << "\n";
    std::cout << "\n";
    std::cout << scenarios::analysis::formatModeTable(shown.modes);
    std::cout << "\n"
              << (unstable ? "UNSTABLE" : "stable") << ": least-damped mode "
              << std::setprecision(4) << lin.modes.front().frequency_Hz << " Hz, damping ratio "
              << lin.modes.front().damping_ratio << ", growth rate "
              << lin.modes.front().growth_rate_per_s << " 1/s\n";
    if (phase_start) {
      std::cout << "benchmark: linearization " << std::setprecision(3) << lin.wall_time_s << " s ("
                << 2 * lin.A.cols() << " perturbed periods + eigenvalues), nonlinear run "
                << "of phase " << loop.scenario().phases[static_cast<std::size_t>(bench_phase)].name
                << " " << run_wall_s << " s (" << run_steps << " periods)\n";
    }
  }
  return unstable ? kExitUnstable : kExitOk;
}

}  // namespace

CommandRunner registerStabilityCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<StabilityArgs>();
  auto* cmd = app.add_subcommand(
      "stability",
      "linearize the closed loop over one control period at a phase's settled point (or at a "
      "time) and print its modes, least damped first; exit 1 when a mode grows");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  auto* phase = cmd->add_option("--phase", args->phase,
                                "phase whose settled point (start + settle_s) to linearize at");
  cmd->add_option("--at", args->at_s, "sim time of the linearization point [s]")
      ->excludes(phase)
      ->check(finiteIn(0.0, std::numeric_limits<double>::infinity(), "s"));
  cmd->add_option("--seed", args->seed, "noise seed of the run up to the point")
      ->check(seedValidator());
  cmd->add_option("--step-scale", args->step_scale,
                  "multiplies the finite-difference steps (default 1: 1e-6 m, rad; 1e-5 m/s)")
      ->check(finiteIn(1e-3, 1e3, ""));
  cmd->add_option("--components", args->top_components, "dominant states named per mode")
      ->check(CLI::Range(1, 20));
  cmd->add_option("--modes", args->max_modes, "print only the N least-damped modes")
      ->check(CLI::Range(1, 10000));
  cmd->add_flag("--json", args->json, "JSON on stdout instead of the table");
  cmd->add_flag("--benchmark", args->benchmark,
                "also time one nonlinear run of the phase against the linearization");
  return [cmd, args, &paths] { return *cmd ? stability(paths, *args) : -1; };
}

}  // namespace aerobull::app
