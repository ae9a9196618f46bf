// Drawing one PNG with gnuplot, atomically: the script and gnuplot's messages go to hidden files
// beside the PNG, which is drawn under a temporary name and renamed into place, so a reader
// never sees half a plot. Used by a run's plots (plots.cpp) and a sweep's maps (sweep_plots.cpp).
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace aerobull::scenarios {

/// Draws `dir`/`png_file` from the script `script_for(temporary png path)` returns. Throws
/// std::runtime_error naming the plot when gnuplot is missing, fails (its log is kept and
/// named) or the rename fails. Once `stop` (a signal handler's flag) is true, within 20 ms,
/// gnuplot is killed, its script, log and temporary PNG removed, and std::runtime_error
/// ("interrupted") thrown.
void drawWithGnuplot(const std::string& dir, const std::string& png_file,
                     const std::function<std::string(const std::string& tmp_png)>& script_for,
                     const std::atomic<bool>* stop = nullptr);

}  // namespace aerobull::scenarios
