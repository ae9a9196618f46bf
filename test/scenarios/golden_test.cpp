#include "aerobull/scenarios/golden.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "../common/tolerances.hpp"

namespace aerobull::scenarios {
namespace {

RunRecord run(double force) {
  RunRecord r;
  PhaseMetrics p;
  p.name = "push";
  p.force_mean_N = force;
  p.omega_ratio_max_back = 0.6;
  p.omega_ratio_max_front = 0.4;
  p.settled.force_p99_N = 13.5;
  p.settled.force.amplitude = 0.15;
  p.oscillation_verdict = "stable";
  r.phases.push_back(p);
  return r;
}

TEST(Golden, BandFromSeedsAndRoundTrip) {
  const Golden g = makeGolden("t", {1, 2, 3}, {run(13.0), run(13.2), run(12.8)}, "cmd");
  // sample std of {13, 13.2, 12.8} is 0.2: band 4 x 0.2 = 0.8 N
  EXPECT_NEAR(g.phases[0].values[0].band, 0.8, test::kBuiltSampleStatTol);
  EXPECT_NEAR(g.phases[0].values[1].band, 0.01, test::kPickedValueTol) << "floor when seeds agree";
  const std::string path = ::testing::TempDir() + "golden_test.json";
  std::ofstream(path) << goldenJson(g);
  const Golden back = loadGolden(path);
  EXPECT_NEAR(back.phases[0].values[0].value, 13.0, test::kGoldenDecimalsTol);
  EXPECT_TRUE(compareWithGolden(back, run(13.7)).empty());
  const auto off = compareWithGolden(back, run(14.0));
  ASSERT_EQ(off.size(), 1u);
  EXPECT_NE(off[0].find("phase push: force_mean_N 14.000 outside 13.000 +- 0.800 (by 0.200)"),
            std::string::npos)
      << off[0];
  std::remove(path.c_str());
}

TEST(Golden, OscillationFiguresAndVerdictArePinned) {
  RunRecord other = run(13.1);
  other.phases[0].oscillation_verdict = "oscillating";
  Golden g = makeGolden("t", {1, 2}, {run(13.0), other}, "cmd");
  EXPECT_TRUE(g.phases[0].oscillation_verdict.empty()) << "seeds disagree: not checked";
  g = makeGolden("t", {1, 2}, {run(13.0), run(13.0)}, "cmd");
  EXPECT_EQ(g.phases[0].oscillation_verdict, "stable");
  EXPECT_NEAR(g.phases[0].values[3].value, 13.5, test::kBuiltSampleStatTol);  // force_p99_N
  EXPECT_NEAR(g.phases[0].values[4].band, 0.05, test::kPickedValueTol) << "amplitude floor";
  const auto off = compareWithGolden(g, other);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].rfind("phase push: oscillation verdict oscillating (), golden stable", 0), 0u)
      << off[0];
  RunRecord louder = run(13.0);
  louder.phases[0].settled.force.amplitude = 0.5;  // an oscillation appeared
  ASSERT_EQ(compareWithGolden(g, louder).size(), 1u);
  EXPECT_NE(compareWithGolden(g, louder)[0].find("force_oscillation_amplitude_N 0.500 outside"),
            std::string::npos);
  // a figure no seed measured (a phase a failure never reached) is null and not checked
  RunRecord unreached = run(0.0);
  unreached.phases[0].settled.force_p99_N = std::nan("");
  g = makeGolden("t", {1}, {unreached}, "cmd");
  const std::string path = ::testing::TempDir() + "golden_null.json";
  std::ofstream(path) << goldenJson(g);
  const Golden back = loadGolden(path);
  EXPECT_TRUE(std::isnan(back.phases[0].values[3].value));
  EXPECT_TRUE(compareWithGolden(back, unreached).empty());
  std::remove(path.c_str());
}

TEST(Golden, MalformedFileNamesItself) {
  const std::string path = ::testing::TempDir() + "golden_bad.json";
  std::ofstream(path) << "{\"scenario\": 3}";
  try {
    loadGolden(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace aerobull::scenarios
