// Summary statistics of a window of samples: mean, standard deviation, extremes, percentiles.
// Pure C++ (no Eigen, no MuJoCo); the per-phase metrics build their peak figures from it.
#pragma once

#include <cstddef>
#include <vector>

namespace aerobull::scenarios::analysis {

/// Figures of one window of samples, all in the samples' own unit.
struct SignalSummary {
  std::size_t count = 0;  ///< number of samples
  double mean = 0.0;
  double std = 0.0;  ///< population standard deviation (divides by count, as the phase metrics)
  double min = 0.0;
  double max = 0.0;
  double p1 = 0.0;   ///< 1st percentile (see percentile())
  double p99 = 0.0;  ///< 99th percentile
};

/// The p-th percentile (p in [0, 100]) of `values`, linearly interpolated between order
/// statistics: rank r = p / 100 x (n - 1), result x_(floor r) + frac(r) (x_(ceil r) -
/// x_(floor r)) on the sorted values (Hyndman-Fan type 7, numpy's default). p = 0 and 100 give
/// the minimum and maximum. Takes `values` by value because it sorts a copy.
/// Throws std::invalid_argument when `values` is empty, holds a non-finite value, or p is not
/// in [0, 100].
double percentile(std::vector<double> values, double p);

/// Count, mean, population std, min, max, p1 and p99 of `values`.
/// Throws std::invalid_argument when `values` is empty or holds a non-finite value.
SignalSummary summarize(const std::vector<double>& values);

}  // namespace aerobull::scenarios::analysis
