// The bounded-memory path of a run's records: SampleSpool (a phase's samples, spilled to a
// nameless temporary file past kSamplesInMemory), the phase metrics computed from it, and
// TimeseriesWriter (timeseries.csv row by row), each against its in-memory counterpart.
#include "aerobull/scenarios/sample_spool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

#include "aerobull/controller/angles.hpp"
#include "aerobull/scenarios/metrics.hpp"
#include "aerobull/scenarios/outputs.hpp"

namespace aerobull::scenarios {
namespace {

namespace fs = std::filesystem;

// A folder of the test's own, set as TMPDIR while the test runs.
class SpoolFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerobull_spool_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    const char* old = std::getenv("TMPDIR");
    had_tmpdir_ = old != nullptr;
    if (had_tmpdir_) old_tmpdir_ = old;
    ::setenv("TMPDIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    if (had_tmpdir_) {
      ::setenv("TMPDIR", old_tmpdir_.c_str(), 1);
    } else {
      ::unsetenv("TMPDIR");
    }
    fs::remove_all(dir_);
  }
  bool folderEmpty() const { return fs::is_empty(dir_); }

  fs::path dir_;
  bool had_tmpdir_ = false;
  std::string old_tmpdir_;
};

// a 2 Hz force oscillation and a slow pitch, every field distinct per sample
Sample sampleAt(int k) {
  Sample s;
  s.time_s = k * 0.004;
  s.force_N = 13.0 + 0.3 * std::sin(2 * controller::kPi * 2.0 * s.time_s) + 1e-7 * k;
  s.attitude_deg = {0.01 * std::sin(s.time_s), 0.2 * std::cos(0.5 * s.time_s), 179.9};
  s.plate_m = 1e-6 * k;
  s.contact = k % 97 != 0;
  s.rotor_ratio = {0.4, 0.4, 0.7, 0.7 + 1e-9 * k, 0.7, 0.4, 0.4 - 1e-9 * k, 0.7};
  s.attitude_error_deg = 0.001 * (k % 13);
  s.saturated = k % 3;
  return s;
}

bool sameBits(const Sample& a, const Sample& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST_F(SpoolFolder, GivesBackEverySampleInOrderThroughItsNamelessFile) {
  const std::size_t n = 2 * SampleSpool::kSamplesInMemory + 100;
  SampleSpool spool;
  for (std::size_t k = 0; k < n; ++k) spool.append(sampleAt(static_cast<int>(k)));
  EXPECT_EQ(spool.size(), n);
  // the samples went to a file, which has no name: nothing to clean up however the run ends
  EXPECT_TRUE(folderEmpty());
  for (int pass = 0; pass < 2; ++pass) {  // the metrics read a phase three times
    std::size_t k = 0;
    bool same = true;
    spool.forEach(
        [&](const Sample& s) { same = same && sameBits(s, sampleAt(static_cast<int>(k++))); });
    EXPECT_EQ(k, n);
    EXPECT_TRUE(same) << "pass " << pass;
  }
  // the next phase starts empty and reuses the file
  spool.clear();
  EXPECT_EQ(spool.size(), 0u);
  for (int k = 0; k < 3; ++k) spool.append(sampleAt(1000 + k));
  std::size_t count = 0;
  spool.forEach([&](const Sample& s) {
    EXPECT_TRUE(sameBits(s, sampleAt(1000 + static_cast<int>(count++))));
  });
  EXPECT_EQ(count, 3u);
}

TEST_F(SpoolFolder, AnUnwritableTemporaryFolderIsAClearError) {
  const std::string missing = (dir_ / "missing").string();
  ::setenv("TMPDIR", missing.c_str(), 1);
  SampleSpool spool;
  // a phase short enough to stay in memory needs no folder
  for (std::size_t k = 0; k + 1 < SampleSpool::kSamplesInMemory; ++k) spool.append(sampleAt(0));
  try {
    spool.append(sampleAt(0));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": cannot create a temporary file", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("TMPDIR"), std::string::npos) << e.what();
  }
}

TEST_F(SpoolFolder, MetricsOfASpooledPhaseAreThoseOfTheSamplesInMemory) {
  // 300 s at 250 Hz: past kSamplesInMemory, so most of the phase is read back from the file
  Scenario scenario;
  Phase p;
  p.name = "push";
  p.duration_s = 300.0;
  p.settle_s = 60.0;
  p.delta_p_m = 1.2;
  scenario.phases.push_back(p);
  const int n = 75000;
  ASSERT_GT(static_cast<std::size_t>(n), SampleSpool::kSamplesInMemory);
  std::vector<Sample> memory;
  SampleSpool spool;
  for (int k = 0; k < n; ++k) {
    memory.push_back(sampleAt(k));
    spool.append(sampleAt(k));
  }
  const SampleSource spooled = [&spool](const std::function<void(const Sample&)>& visit) {
    spool.forEach(visit);
  };
  RunRecord a, b;
  a.phases.push_back(computePhaseMetrics(scenario, 0, memory, 0.0, Failure::kNone, true));
  b.phases.push_back(computePhaseMetrics(scenario, 0, spooled, 0.0, Failure::kNone, true));
  EXPECT_EQ(a.phases[0].samples, n - 15000);
  // every figure, to the digits summary.json prints
  EXPECT_EQ(summaryJson(scenario, a, "h"), summaryJson(scenario, b, "h"));
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(SpoolFolder, TimeseriesWriterWritesTheBytesOfTimeseriesCsv) {
  RunRecord record;
  // past the writer's 1 MiB buffer: several blocks
  for (int k = 0; k < 6000; ++k) record.samples.push_back(sampleAt(k));
  record.samples[7].delta_p_m = std::nan("");
  const fs::path path = dir_ / "timeseries.csv";
  {
    TimeseriesWriter writer(path.string());
    for (const Sample& s : record.samples) writer.write(s);
    EXPECT_FALSE(fs::exists(path));  // under its temporary name until finish()
    writer.finish();
  }
  EXPECT_EQ(fileText(path), timeseriesCsv(record));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(SpoolFolder, TimeseriesWriterLeftUnfinishedLeavesNoFile) {
  {
    TimeseriesWriter writer((dir_ / "timeseries.csv").string());
    writer.write(sampleAt(0));
  }
  EXPECT_TRUE(folderEmpty());
  EXPECT_THROW(TimeseriesWriter((dir_ / "no" / "timeseries.csv").string()), std::runtime_error);
}

}  // namespace
}  // namespace aerobull::scenarios
