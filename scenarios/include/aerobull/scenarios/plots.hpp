// PNG plots of a run, drawn by gnuplot (Debian's gnuplot-nox) from the run's timeseries.csv.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// Writes into out_dir (which holds timeseries.csv): push.png (plate l, delta_p and pushing
/// force over time, like the paper's Fig. a/d), rotors.png (rotor speed fractions),
/// attitude.png (reference vs actual), force_vs_delta_p.png (phase means, paper points
/// overlaid). Returns the files written; throws std::runtime_error when gnuplot is missing
/// or fails, naming the plot, or once `stop` is true (drawWithGnuplot, gnuplot.hpp).
std::vector<std::string> writePlots(const std::string& out_dir, const Scenario& scenario,
                                    const RunRecord& record,
                                    const std::atomic<bool>* stop = nullptr);

}  // namespace aerobull::scenarios
