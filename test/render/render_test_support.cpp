#include "render_test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "aerobull/process/child_process.hpp"

namespace aerobull::render::test {

const char* const kSliderSceneXml = R"(
<mujoco model="render_slider">
  <compiler autolimits="true"/>
  <option timestep="0.002" gravity="0 0 0"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.30 0.34 0.38" rgb2="0.12 0.14 0.16"/>
    <material name="grid" texture="grid" texrepeat="6 6" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="4 4 0.1" material="grid" group="0"
          contype="0" conaffinity="0"/>
    <camera name="side" pos="0 -3.5 0.9" xyaxes="1 0 0 0 0.25 1" fovy="45"/>
    <body name="slider" pos="-1 0 0.5">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <geom name="box" type="box" size="0.2 0.2 0.2" rgba="0.9 0.2 0.1 1" group="2"
            contype="0" conaffinity="0" mass="1"/>
      <site name="rotor1" pos="0 0 0.2" size="0.02"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="rotor1" site="rotor1" gear="0 0 1 0 0 0" ctrlrange="0 20"/>
  </actuator>
</mujoco>
)";

const char* const kContactSceneXml = R"(
<mujoco model="render_contact">
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.5 0.5 0.5 1"/>
    <camera name="front" pos="0 -1.5 0.4" xyaxes="1 0 0 0 0.2 1" fovy="45"/>
    <body name="ball" pos="0 0 0.05">
      <freejoint/>
      <geom type="sphere" size="0.05" rgba="0.2 0.4 0.9 1" mass="5"/>
    </body>
  </worldbody>
</mujoco>
)";

namespace {

// MuJoCo's default error handler waits for Enter on stdin and its warnings only print: make
// errors exceptions and any warning a test failure, as MuJoCo's own test fixture does.
void throwMujocoError(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}
void failOnMujocoWarning(const char* message) { ADD_FAILURE() << "MuJoCo warning: " << message; }

class HeadlessEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    // the point of render/: no window system at all
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    mju_user_error = throwMujocoError;
    mju_user_warning = failOnMujocoWarning;
  }
};

[[maybe_unused]] ::testing::Environment* const g_headless =
    ::testing::AddGlobalTestEnvironment(new HeadlessEnvironment);

double luma(const std::uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

bool pixelDiffers(const std::uint8_t* a, const std::uint8_t* b, int tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(static_cast<int>(a[c]) - static_cast<int>(b[c])) > tolerance) {
      return true;
    }
  }
  return false;
}

}  // namespace

Sim::~Sim() {
  mj_deleteData(d);
  mj_deleteModel(m);
}

std::unique_ptr<Sim> loadSim(const char* xml) {
  TempDir dir;
  const std::string path = dir.file("model.xml");
  {
    std::ofstream out(path);
    out << xml;
  }
  auto sim = std::make_unique<Sim>();
  char error[1024] = "";
  sim->m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (sim->m == nullptr) {
    ADD_FAILURE() << "MJCF does not compile: " << error;
    return nullptr;
  }
  sim->d = mj_makeData(sim->m);
  mj_forward(sim->m, sim->d);
  return sim;
}

void stepSliderTo(Sim& sim, double t_s, double velocity_m_s) {
  const double half_step = 0.5 * sim.m->opt.timestep;
  while (sim.d->time < t_s - half_step) {
    sim.d->qvel[0] = velocity_m_s;
    mj_step(sim.m, sim.d);
  }
  mj_forward(sim.m, sim.d);
}

double lumaVariance(const Image& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  double sum = 0;
  double sum_sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = luma(image.rgb.data() + 3 * i);
    sum += y;
    sum_sq += y * y;
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

std::int64_t differingPixels(const Image& a, const Image& b, int tolerance) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  const std::size_t n = std::min(a.rgb.size(), b.rgb.size()) / 3;
  std::int64_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    count += pixelDiffers(a.rgb.data() + 3 * i, b.rgb.data() + 3 * i, tolerance) ? 1 : 0;
  }
  return count;
}

std::pair<double, double> differenceCentroid(const Image& a, const Image& b, int tolerance) {
  double sx = 0;
  double sy = 0;
  std::int64_t count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (pixelDiffers(a.pixel(x, y), b.pixel(x, y), tolerance)) {
        sx += x;
        sy += y;
        ++count;
      }
    }
  }
  if (count == 0) {
    return {-1.0, -1.0};
  }
  return {sx / static_cast<double>(count), sy / static_cast<double>(count)};
}

ProgramResult runProgram(const std::vector<std::string>& argv) {
  ProgramResult result;
  process::Redirects redirects;
  redirects.capture_stdout = true;
  redirects.output_fd = STDERR_FILENO;  // its complaints show up in the test's log
  try {
    process::ChildProcess child(argv, redirects);
    result.output = child.readOutput();
    const int code = child.wait();
    result.exit_code = code < 128 ? code : -1;
  } catch (const process::ProcessError& e) {
    ADD_FAILURE() << e.what();
  }
  return result;
}

TempDir::TempDir() {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string pattern = std::string(tmpdir != nullptr && tmpdir[0] != '\0' ? tmpdir : "/tmp") +
                        "/aerobull-render-test-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory " + pattern);
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::add, ec);
  std::filesystem::remove_all(path_, ec);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(path_)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace aerobull::render::test
