#include "aerobull/scenarios/analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "../../common/tolerances.hpp"

namespace aerobull::scenarios::analysis {
namespace {

using test::kStatsAbsTol;

TEST(AnalysisStatistics, PercentilesInterpolateBetweenOrderStatistics) {
  // 101 values 0..100 in reverse order: rank p / 100 x 100 = p lands on the value p
  std::vector<double> v;
  for (int k = 100; k >= 0; --k) v.push_back(k);
  EXPECT_NEAR(percentile(v, 1.0), 1.0, kStatsAbsTol);
  EXPECT_NEAR(percentile(v, 99.0), 99.0, kStatsAbsTol);
  EXPECT_NEAR(percentile(v, 0.0), 0.0, kStatsAbsTol);
  EXPECT_NEAR(percentile(v, 100.0), 100.0, kStatsAbsTol);
  // {1, 2, 3, 4}: p25 has rank 0.75, between 1 and 2
  EXPECT_NEAR(percentile({4, 1, 3, 2}, 25.0), 1.75, kStatsAbsTol);
  EXPECT_NEAR(percentile({7.0}, 50.0), 7.0, kStatsAbsTol);
}

TEST(AnalysisStatistics, SummaryOfKnownValues) {
  // 1..100: mean 50.5, population variance (n^2 - 1) / 12, p1 at rank 0.99, p99 at 98.01
  std::vector<double> v;
  for (int k = 1; k <= 100; ++k) v.push_back(k);
  const SignalSummary s = summarize(v);
  EXPECT_EQ(s.count, 100u);
  EXPECT_NEAR(s.mean, 50.5, kStatsAbsTol);
  EXPECT_NEAR(s.std, std::sqrt((100.0 * 100.0 - 1.0) / 12.0), kStatsAbsTol);
  EXPECT_NEAR(s.min, 1.0, kStatsAbsTol);
  EXPECT_NEAR(s.max, 100.0, kStatsAbsTol);
  EXPECT_NEAR(s.p1, 1.99, kStatsAbsTol);
  EXPECT_NEAR(s.p99, 99.01, kStatsAbsTol);
}

TEST(AnalysisStatistics, RejectsEmptyNonFiniteAndBadPercentile) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(summarize({}), std::invalid_argument);
  EXPECT_THROW(summarize({1.0, nan}), std::invalid_argument);
  EXPECT_THROW(percentile({1.0, 2.0}, 101.0), std::invalid_argument);
  EXPECT_THROW(percentile({1.0, 2.0}, nan), std::invalid_argument);
  EXPECT_THROW(percentile({}, 50.0), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::analysis
