// A calibration file: which scalar sweep parameters to fit (bounds, start, source), which
// scenarios to run at every evaluation, and the targets their per-phase metrics are compared
// with (residuals.hpp). Parsed and validated up front like a scenario or a grid: every problem
// is one `file:line: field: what (allowed: ...)` line, and every bound goes through the sweep
// grid, hence through the scenario loader's own ranges.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aerobull/scenarios/calibration/optimizer.hpp"
#include "aerobull/scenarios/calibration/residuals.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios::calibration {

struct Parameter {
  std::string name;                            ///< a scalar name of sweep::sweepParameterNames()
  double initial = 0.0, min = 0.0, max = 0.0;  ///< min < max, initial in [min, max]
  std::string source;                          ///< why these bounds
  int line = 0;
};

struct CalibrationScenario {
  std::string name;  ///< as the file gives it (a shipped name or a path)
  std::string path;  ///< resolved, absolute
  Scenario base;     ///< as loaded, before any parameter is applied
};

struct Calibration {
  std::string name, description, source_path;
  std::uint64_t seed = 1;  ///< the noise seed of every run
  OptimizerOptions optimizer;
  std::vector<Parameter> parameters;
  std::vector<CalibrationScenario> scenarios;
  std::vector<Target> targets;
};

/// The sweep parameters a calibration may fit: those of sweep::sweepParameterNames() that take
/// one real number (not a vector, not the seed), found by asking the grid loader on `probe`.
std::vector<std::string> scalarParameterNames(const Scenario& probe,
                                              const std::string& scenarios_dir,
                                              const std::string& models_dir);

/// Loads a calibration file. Scenario names resolve relative to the file's folder, else as
/// shipped names in scenarios_dir. Throws ScenarioError (one line per problem).
Calibration loadCalibration(const std::string& path, const std::string& scenarios_dir,
                            const std::string& models_dir);
/// The same from text (name stands in for the file in messages); for tests.
Calibration parseCalibration(const std::string& yaml_text, const std::string& name,
                             const std::string& base_dir, const std::string& scenarios_dir,
                             const std::string& models_dir);

/// Physical value <-> normalized coordinate: u = (v - min) / (max - min); fromNormalized
/// returns the bounds exactly at u = 0 and 1, and otherwise rounds to 12 significant digits.
double toNormalized(const Parameter& p, double value);
double fromNormalized(const Parameter& p, double u);

/// A value as written into the derived scenario and the outputs: shortest text that reads
/// back to the same double (%.17g), so a fitted value re-runs bit for bit.
std::string valueText(double v);

}  // namespace aerobull::scenarios::calibration
