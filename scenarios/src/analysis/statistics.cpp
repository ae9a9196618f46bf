#include "aerobull/scenarios/analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aerobull::scenarios::analysis {
namespace {

void requireFiniteNonEmpty(const std::vector<double>& values, const char* what) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + ": no samples");
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": non-finite sample");
}

// type-7 percentile of already sorted values
double sortedPercentile(const std::vector<double>& sorted, double p) {
  const double rank = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

}  // namespace

double percentile(std::vector<double> values, double p) {
  requireFiniteNonEmpty(values, "percentile");
  if (!(p >= 0.0 && p <= 100.0))
    throw std::invalid_argument("percentile: p = " + std::to_string(p) + " not in [0, 100]");
  std::sort(values.begin(), values.end());
  return sortedPercentile(values, p);
}

SignalSummary summarize(const std::vector<double>& values) {
  requireFiniteNonEmpty(values, "summarize");
  SignalSummary s;
  s.count = values.size();
  const double n = static_cast<double>(s.count);

  // mean, then the second moment about it (two passes: no cancellation on a large offset)
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / n;
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / n);

  // order statistics
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.p1 = sortedPercentile(sorted, 1.0);
  s.p99 = sortedPercentile(sorted, 99.0);
  return s;
}

}  // namespace aerobull::scenarios::analysis
