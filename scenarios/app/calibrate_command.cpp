// `aerobull calibrate FILE.yaml`: fits scalar sweep parameters to per-phase targets (the
// calibration file format is in the README, "Calibration"). The work is in
// scenarios/src/calibration/; this is the command line, the progress line and the exit codes.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "aerobull/scenarios/status_line.hpp"
#include "commands.hpp"

#ifdef AEROBULL_WITH_CALIBRATION
#include "aerobull/scenarios/calibration/calibrate.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#endif

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;

struct CalibrateArgs {
  std::string file;
  std::string out_dir;  ///< default out/calibration/<name>
  int jobs = 0;         ///< 0: the core count
  int max_evals = 0;    ///< 0: the file's optimizer.max_evals
  bool progress = false;
  bool dry_run = false;
  bool no_plots = false;
};

#ifdef AEROBULL_WITH_CALIBRATION
using namespace scenarios::calibration;

/// "calibrate NAME: evaluation 12/60, best cost 1.23e+00, ETA 3m05s" on stderr by the
/// StatusLine rule (a plain line per finished evaluation when not on a terminal, at most every
/// 5 s); the ETA assumes every evaluation left is needed (an upper bound).
class EvaluationProgress {
 public:
  EvaluationProgress(bool enabled, std::string label)
      : line_(enabled, isatty(STDERR_FILENO) != 0), label_(std::move(label)) {}
  void update(int done, int total, double best) {
    if (!line_.due(/*milestone=*/done == total)) return;
    const int eta = static_cast<int>(line_.elapsed_s() / done * (total - done) + 0.5);
    char text[256];
    std::snprintf(text, sizeof text, "%s: evaluation %d/%d, best cost %.4g, ETA %dm%02ds",
                  label_.c_str(), done, total, best, eta / 60, eta % 60);
    line_.draw(text);
  }
  void finish() { line_.finish(); }

 private:
  scenarios::StatusLine line_;
  std::string label_;
};

std::string commandLine(const CalibrateArgs& a, const std::string& out, int max_evals) {
  // the result does not depend on --jobs, so it is left out
  return "aerobull calibrate " + a.file + " --out " + out + " --max-evals " +
         std::to_string(max_evals);
}

int calibrate(const Paths& paths, const CalibrateArgs& args) {
  // the same line the scenario and grid readers give (yaml_diagnostics.hpp), before the reader
  // sees a folder as an empty document
  std::error_code ignored;
  if (std::filesystem::is_directory(args.file, ignored)) {
    std::cerr << args.file
              << ":0: (file): is a directory, not a calibration file (allowed: a YAML file)\n";
    return kExitInvalidInput;
  }
  Calibration c;
  try {
    c = loadCalibration(args.file, paths.scenarios_dir, paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  OptimizerOptions options = c.optimizer;
  if (args.max_evals > 0) options.max_evals = args.max_evals;
  if (args.dry_run) {
    std::cout << planText(c, options);
    return kExitOk;
  }
  const std::string out = args.out_dir.empty() ? "out/calibration/" + c.name : args.out_dir;
  const int jobs = args.jobs > 0
                       ? args.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CalibrationRun run;
  std::map<std::string, std::string> hashes;
  const auto start = std::chrono::steady_clock::now();
  try {
    const Evaluator evaluator(c, paths.scenarios_dir, paths.models_dir, jobs);
    hashes = evaluator.sceneHashes();
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || access(out.c_str(), W_OK) != 0) {
      std::cerr << out << ": cannot create or write the output folder\n";
      return kExitCouldNotRun;
    }
    EvaluationProgress progress(args.progress || isatty(STDERR_FILENO), "calibrate " + c.name);
    run = runCalibration(c, evaluator, options, [&](int done, int total, double best) {
      progress.update(done, total, best);
    });
    progress.finish();
  } catch (const std::exception& e) {
    std::cerr << "aerobull calibrate: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    writeCalibrationOutputs(out, c, run, hashes, commandLine(args, out, options.max_evals),
                            !args.no_plots);
  } catch (const std::exception& e) {
    std::cerr << "aerobull calibrate: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  std::fprintf(stderr, "%s: %zu evaluations on %d jobs in %.1f s (%.2f s each)\n", c.name.c_str(),
               run.evaluations.size(), jobs, seconds,
               seconds / static_cast<double>(run.evaluations.size()));
  const EvaluationOutcome& f = run.fitted();
  std::printf("%s: cost %.6g -> %.6g (%s)\n", c.name.c_str(), run.initial().cost, f.cost,
              run.stop_reason.c_str());
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    std::printf("  %s = %s  (initial %s, bounds [%s, %s])\n", c.parameters[i].name.c_str(),
                valueText(f.values[i]).c_str(), valueText(c.parameters[i].initial).c_str(),
                valueText(c.parameters[i].min).c_str(), valueText(c.parameters[i].max).c_str());
  }
  std::printf("outputs in %s/\n", out.c_str());
  bool measured = true;
  for (const ScenarioOutcome& r : f.runs) measured = measured && r.measured;
  return measured ? kExitOk : kExitUnstable;
}
#else
int calibrate(const Paths&, const CalibrateArgs&) {
  std::cerr << "aerobull calibrate: built without NLopt (scripts/setup installs "
               "libnlopt-cxx-dev; then rebuild)\n";
  return kExitCouldNotRun;
}
#endif

}  // namespace

CommandRunner registerCalibrateCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "fit scalar sweep parameters to per-phase targets (NLopt BOBYQA/Sbplx, scenarios run in "
      "parallel); exit 1 when the fitted model has an unstable run");
  cmd->add_option("file", args->file, "calibration file (README, \"Calibration\")")->required();
  cmd->add_option("--out", args->out_dir, "output folder (default out/calibration/<name>)")
      ->check(nonEmptyPath());
  cmd->add_option("--jobs,-j", args->jobs, "worker threads (default: the core count)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--max-evals", args->max_evals, "evaluations at most (default: the file's)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--progress", args->progress, "progress line even when stderr is not a terminal");
  cmd->add_flag("--dry-run", args->dry_run, "validate and print the plan, run nothing");
  cmd->add_flag("--no-plots", args->no_plots, "skip convergence.png");
  return [cmd, args, &paths] { return *cmd ? calibrate(paths, *args) : -1; };
}

}  // namespace aerobull::app
