// A whole calibration: the optimizer over the normalized parameters, one Evaluator call per
// cost, every evaluation kept; and the files it writes.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "aerobull/scenarios/calibration/calibration.hpp"
#include "aerobull/scenarios/calibration/evaluator.hpp"
#include "aerobull/scenarios/calibration/optimizer.hpp"

namespace aerobull::scenarios::calibration {

struct CalibrationRun {
  std::vector<EvaluationOutcome> evaluations;  ///< in call order; [0] is the initial point
  std::size_t best = 0;                        ///< the first evaluation of the lowest cost
  std::string stop_reason;
  OptimizerOptions options;  ///< as used (max_evals after any override)
  const EvaluationOutcome& initial() const { return evaluations.front(); }
  const EvaluationOutcome& fitted() const { return evaluations.at(best); }
};

/// Called after every evaluation: evaluations done, the most there may be, best cost so far.
using CalibrationProgress = std::function<void(int done, int max_evals, double best_cost)>;

/// Runs the optimizer from the parameters' initial values. Throws what the evaluator throws
/// (a run that could not start).
CalibrationRun runCalibration(const Calibration& calibration, const Evaluator& evaluator,
                              const OptimizerOptions& options,
                              const CalibrationProgress& progress = {});

/// What --dry-run prints: parameters, scenarios, targets, optimizer.
std::string planText(const Calibration& calibration, const OptimizerOptions& options);

/// fitted.yaml: a sweep grid file with one point (the fitted values and the calibration's seed)
/// on the first scenario; bounds and sources in comments. `aerobull sweep fitted.yaml` re-runs it.
std::string fittedYaml(const Calibration& calibration, const CalibrationRun& run);
/// residuals.md: parameters and targets, initial and fitted model side by side.
std::string residualsMarkdown(const Calibration& calibration, const CalibrationRun& run);
/// convergence.csv: evaluation, cost, best cost, then each parameter's value.
std::string convergenceCsv(const Calibration& calibration, const CalibrationRun& run);
/// calibration.json: the file's content, every evaluation, initial and fitted outcome, scene
/// hashes, and `command`, the command line that reproduces the run.
std::string calibrationJson(const Calibration& calibration, const CalibrationRun& run,
                            const std::map<std::string, std::string>& scene_hashes,
                            const std::string& command);

/// Writes the five files into out_dir (which must exist): the PNG is drawn first into a
/// temporary file, then every file goes in by rename, so an error leaves none of them.
/// Returns the paths written; throws std::runtime_error naming the file on failure.
std::vector<std::string> writeCalibrationOutputs(
    const std::string& out_dir, const Calibration& calibration, const CalibrationRun& run,
    const std::map<std::string, std::string>& scene_hashes, const std::string& command, bool plots);

}  // namespace aerobull::scenarios::calibration
