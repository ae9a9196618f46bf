// A sweep grid: points over scenario parameters (a cartesian product and/or an explicit list),
// each point a full scenario derived from one base scenario. Parsed and validated up front:
// every value goes through the scenario loader, so a point is valid exactly when the scenario
// it makes would load (same ranges, same messages, attributed to the grid file's line).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios::sweep {

/// One parameter value of a point, as the grid gave it.
struct ParameterValue {
  std::string name;  ///< a name of sweepParameterNames()
  std::string text;  ///< canonical text ("0.6", "[22, 22, 80]"), written to sweep.csv
};

/// One run of the sweep.
struct SweepPoint {
  int index = 0;           ///< position in the grid (product first, then the list)
  std::uint64_t seed = 0;  ///< noise seed: pointSeed(grid seed, index) or the grid's `seed`
  std::vector<ParameterValue> values;  ///< in column order; absent ones are the base's
  Scenario scenario;                   ///< the base with this point's values applied
  double delta_p_m = 0.0;              ///< the measure phase's delta_p [m] (map axis)
  double l_m = 0.0;                    ///< the measure phase's plate target l* [m] (map axis)
};

/// `stability: {phase: NAME, modes: N}`: each point also linearizes the closed loop at the
/// settled point of `phase` and keeps its N least-damped modes (stability/linearize.hpp).
struct StabilityRequest {
  std::string phase;  ///< default: the measure phase
  int modes = 1;      ///< 1 .. kMaxStabilityModes
};
inline constexpr int kMaxStabilityModes = 10;

struct Grid {
  std::string name;
  std::string description;
  std::string source_path;
  std::string base_path;  ///< the base scenario file
  std::uint64_t seed = 1;
  std::string measure_phase;                  ///< the phase the maps read
  std::vector<std::string> columns;           ///< swept parameter names, in column order
  std::optional<StabilityRequest> stability;  ///< off unless the grid asks (it is slow)
  std::vector<SweepPoint> points;
  double mass_kg = 0.0;  ///< vehicle mass of the base, for F / (m g)
  /// FNV-1a of every point's derived scenario text: identifies what a shard ran, so merge
  /// refuses shards of a different grid.
  std::string plan_hash;
};

/// Names a grid may sweep, in the order the error message lists them.
const std::vector<std::string>& sweepParameterNames();

/// The seed of point `index` when the grid does not sweep `seed`: SplitMix64 of the grid seed
/// and the index only, so a point's noise never depends on job count, shard or order.
std::uint64_t pointSeed(std::uint64_t grid_seed, int index);

/// Loads a grid file. base scenario paths are relative to the grid's folder, else a shipped
/// scenario name in scenarios_dir. Throws ScenarioError (one `file:line: field: ...` line per
/// problem) on unknown keys or parameters, empty ranges, out-of-range values.
Grid loadGrid(const std::string& path, const std::string& scenarios_dir,
              const std::string& models_dir);

/// The same from text (name stands in for the file in messages); for tests.
Grid parseGrid(const std::string& yaml_text, const std::string& name, const std::string& base_dir,
               const std::string& scenarios_dir, const std::string& models_dir);

}  // namespace aerobull::scenarios::sweep
