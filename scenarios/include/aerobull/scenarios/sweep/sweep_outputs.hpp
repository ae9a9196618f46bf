// The files of a finished sweep: sweep.csv (one row per point), sweep.json (points, the
// (delta_p, l) map and the force-generation factor), and the PNG maps. Written from the merged
// results only, so a sweep merged from shards and the same sweep run in one go give the same
// bytes.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {

/// One (delta_p, l) cell of the map; several points fall in one when other parameters (seed,
/// friction, gains) vary too.
struct MapCell {
  double delta_p_m = 0.0, l_m = 0.0;
  int points = 0;
  double force_mean_N = 0.0;          ///< mean over the cell's points of the measure phase's mean
  double stable_fraction = 0.0;       ///< share of the cell's points whose every phase is stable
  double omega_ratio_max_back = 0.0;  ///< largest back-rotor Omega/Omega_max in the measure phase
  /// With the grid's `stability`: the least-damped mode over the cell's points (lowest damping
  /// ratio; NaN when no point of the cell was linearized).
  double damping_ratio = 0.0;
  double frequency_Hz = 0.0;
  double growth_rate_per_s = 0.0;
  std::string dominant;
};

/// F_max_stable(l): the largest measure-phase mean force of a stable point at plate position l,
/// and the force-generation factor F_max_stable / (m g). NaN where no point at l is stable.
struct ForceFactor {
  double l_m = 0.0;
  double force_max_stable_N = 0.0;
  double factor = 0.0;
};

std::vector<MapCell> mapCells(const SweepResults& results);
std::vector<ForceFactor> forceFactors(const SweepResults& results);

/// point, seed, delta_p_m, l_m, the swept parameters, stable, failure, then per phase
/// <phase>.<metric> (the per-phase metrics, then the settled window's oscillation figures and
/// oscillation verdict), then with the grid's `stability` mode<k>.<figure> for k = 1 ..
/// stability_modes; fixed-precision numbers.
std::string sweepCsv(const SweepResults& results);
/// With the grid's `stability`: one row per (delta_p, l) cell, the data of damping_map.png
/// (delta_p_m, l_m, points, damping_ratio, frequency_Hz, growth_rate_per_s, dominant).
std::string stabilityMapCsv(const SweepResults& results);
std::string sweepJson(const SweepResults& results);

/// Writes sweep.csv, sweep.json, with the grid's `stability` stability_map.csv, and (with
/// plots) the PNG maps into out_dir (which must exist), each atomically. Returns the files
/// written; throws std::runtime_error naming the file, or once `stop` is true while the maps
/// are drawn (writeSweepPlots).
std::vector<std::string> writeSweepOutputs(const std::string& out_dir, const SweepResults& results,
                                           bool plots, const std::atomic<bool>* stop = nullptr);

}  // namespace aerobull::scenarios::sweep
