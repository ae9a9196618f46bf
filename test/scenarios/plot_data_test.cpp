// PlotData: the plotted columns of a timeseries.csv as float64 rows for gnuplot, read back and
// compared with the text they came from.
#include "aerobull/scenarios/plot_data.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerobull::scenarios {
namespace {

namespace fs = std::filesystem;

class PlotDataFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerobull_plot_data_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string csv(const std::string& text) {
    const fs::path p = dir_ / "timeseries.csv";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string bin() const { return (dir_ / ".plot_data.f64").string(); }
  std::vector<double> readBack() const {
    std::ifstream in(bin(), std::ios::binary);
    std::vector<double> v;
    double x = 0.0;
    while (in.read(reinterpret_cast<char*>(&x), sizeof x)) v.push_back(x);
    return v;
  }
  fs::path dir_;
};

TEST_F(PlotDataFiles, CopiesTheNamedColumnsInTheirOrderAsDoubles) {
  const std::string path =
      csv("time_s,phase,force_N,delta_p_m\n0.004,0,1.25000,nan\n"
          "0.008,1,-2.50000,0.40000\n");
  const PlotData data(path, bin(), {"time_s", "delta_p_m", "force_N"});
  EXPECT_EQ(data.rows(), 2);
  const std::vector<double> v = readBack();
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0], 0.004);
  EXPECT_TRUE(std::isnan(v[1]));  // gnuplot's undefined point, as its text reader makes it
  EXPECT_EQ(v[2], 1.25);
  EXPECT_EQ(v[3], 0.008);
  EXPECT_EQ(v[4], 0.4);
  EXPECT_EQ(v[5], -2.5);
  EXPECT_EQ(data.curve("time_s", "force_N"), "'" + bin() + "' binary format='%3float64' using 1:3");
}

TEST_F(PlotDataFiles, RemovesItsFileWhenDone) {
  const std::string path = csv("time_s,force_N\n0.004,1.0\n");
  { const PlotData data(path, bin(), {"time_s", "force_N"}); }
  EXPECT_FALSE(fs::exists(bin()));
}

TEST_F(PlotDataFiles, AMissingColumnIsNamed) {
  const std::string path = csv("time_s,force_N\n0.004,1.0\n");
  try {
    const PlotData data(path, bin(), {"time_s", "plate_m"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "plots: " + path + " has no column 'plate_m'");
  }
  EXPECT_FALSE(fs::exists(bin()));
}

TEST_F(PlotDataFiles, AShortRowNamesItsLineAndLeavesNoFile) {
  const std::string path = csv("time_s,phase,force_N\n0.004,0,1.0\n0.008,0\n");
  try {
    const PlotData data(path, bin(), {"time_s", "force_N"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "plots: " + path + ":3: 2 fields (expected 3)");
  }
  EXPECT_FALSE(fs::exists(bin()));
}

}  // namespace
}  // namespace aerobull::scenarios
