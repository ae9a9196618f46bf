// One evaluation of a calibration: every listed scenario run with the parameter values
// applied (through the sweep grid, the way a sweep point applies them), in parallel on the
// sweep's thread pool, and the targets compared with the runs' per-phase metrics.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aerobull/scenarios/calibration/calibration.hpp"
#include "aerobull/scenarios/sweep/executor.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"

namespace aerobull::scenarios::calibration {

/// A parameter name of sweep::sweepParameterNames() and its value as grid text.
using Assignment = std::pair<std::string, std::string>;

/// The one-point sweep grid of the scenario at base_path with `values` applied and the run
/// seed `seed`. Throws ScenarioError when a value makes the scenario invalid (messages name
/// "(calibration)" as the file).
sweep::Grid pointGrid(const std::string& base_path, std::uint64_t seed,
                      const std::vector<Assignment>& values, const std::string& scenarios_dir,
                      const std::string& models_dir);

/// What one scenario's run gave.
struct ScenarioOutcome {
  std::string scenario;  ///< CalibrationScenario::name
  bool measured = true;  ///< completed, every phase stable; otherwise its metrics count as NaN
  std::string problem;   ///< why not measured ("unstable: push_1.2: ...", "crash ..."), or ""
  std::vector<PhaseMetrics> phases;
};

struct EvaluationOutcome {
  std::vector<double> values;          ///< physical, in the order of Calibration::parameters
  std::vector<ScenarioOutcome> runs;   ///< in the order of Calibration::scenarios
  std::vector<TargetOutcome> targets;  ///< in the order of Calibration::targets
  double cost = 0.0;
};

class Evaluator {
 public:
  /// Compiles each distinct scene once (workers load its MJB). Throws sim::ModelLoadError when
  /// a scene does not compile.
  Evaluator(const Calibration& calibration, std::string scenarios_dir, std::string models_dir,
            int jobs);

  /// Runs every scenario at `values` (physical, one per parameter). A run that fails or goes
  /// unstable is an outcome (its targets get kFailedResidual), not an error; throws
  /// sweep::PointError only when a run could not start at all (model, simulator setup).
  EvaluationOutcome evaluate(const std::vector<double>& values) const;

  /// FNV-1a of each compiled scene, by scene path.
  const std::map<std::string, std::string>& sceneHashes() const { return hashes_; }

 private:
  const Calibration& calibration_;
  std::string scenarios_dir_, models_dir_;
  int jobs_;
  std::map<std::string, std::unique_ptr<sweep::CompiledScene>> scenes_;
  std::map<std::string, std::string> hashes_;
};

}  // namespace aerobull::scenarios::calibration
