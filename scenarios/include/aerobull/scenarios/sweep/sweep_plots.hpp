// PNG maps of a sweep, drawn by gnuplot (pngcairo) from the merged results, as plots.cpp does
// for a single run.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {

/// Writes into out_dir: force_map.png (mean pushing force over (delta_p, l)), stability_map.png
/// (share of stable points per cell), speed_ratio_map.png (largest back-rotor Omega/Omega_max),
/// with the grid's `stability` damping_map.png (damping ratio of the least-damped mode per
/// cell, stabilityMapCsv's data), and force_factor.png (F_max_stable / (m g) over l). Returns the
/// files written; throws std::runtime_error when gnuplot is missing or fails, naming the plot and
/// its log, or once `stop` is true (drawWithGnuplot, gnuplot.hpp).
std::vector<std::string> writeSweepPlots(const std::string& out_dir, const SweepResults& results,
                                         const std::atomic<bool>* stop = nullptr);

}  // namespace aerobull::scenarios::sweep
