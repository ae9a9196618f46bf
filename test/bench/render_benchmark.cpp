// Frames per second of headless rendering (OSMesa/llvmpipe) at 640x480 and 1280x720, shadows
// and 4x multisampling on and off: render + readPixels alone, and end to end (simulation step,
// render, ffmpeg H.264 encoding through VideoRecorder). Prints the table and its ratios, all
// measured in this one run.
//
//   render_benchmark [--model=SCENE.xml] [--benchmark_filter=...]
//
// Without --model it renders a built-in scene of about the vehicle's complexity (floor, wall,
// an H-frame with eight rotor discs, a plate, shadows from one light); with it, any MJCF scene
// (e.g. models/scenes/pushing.xml) from its default free camera.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/render/video_recorder.hpp"

namespace {

using aerobull::render::CameraSpec;
using aerobull::render::Image;
using aerobull::render::makeScenarioOverlay;
using aerobull::render::OffscreenRenderer;
using aerobull::render::Overlay;
using aerobull::render::RenderSettings;
using aerobull::render::VideoRecorder;
using aerobull::render::VideoSettings;

// Video rate and clip length of the end-to-end runs: 80 frames keep the slowest configuration
// near 8 s. The pipeline's throughput is timed from frame 20 to frame 80: by frame 20 ffmpeg
// has started and the encoder's 8-frame queue has filled, so a slower writer already holds the
// stepping thread back; the whole clip's rate (ffmpeg's start-up and x264's flush included) is
// printed beside it.
constexpr double kVideoFps = 30.0;
constexpr int kClipFrames = 80;
constexpr int kSteadyFromFrame = 20;
constexpr int kMultisamples = 4;

// A scene of roughly the vehicle's render cost: ~30 geoms, one shadow-casting light.
constexpr const char* kBenchSceneXml = R"(
<mujoco model="render_bench">
  <compiler autolimits="true"/>
  <option timestep="0.001" gravity="0 0 0"/>
  <visual><global offwidth="1280" offheight="720"/><quality shadowsize="4096"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.30 0.34 0.38" rgb2="0.12 0.14 0.16"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.2"/>
  </asset>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="rotor"><geom type="cylinder" size="0.115 0.004" rgba="0.2 0.2 0.2 0.9"/></default>
  </default>
  <worldbody>
    <light pos="0.5 -1 4" dir="0 0.2 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="grid"/>
    <geom name="wall" type="box" pos="2 0 1.2" size="0.05 2 1.2" rgba="0.8 0.8 0.75 1"/>
    <camera name="side" pos="0.6 -3.2 1.5" xyaxes="1 0 0 0 0.35 1"/>
    <body name="base" pos="0 0 1.2">
      <joint name="x" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.08 0.08 0.04" rgba="0.15 0.15 0.15 1" mass="1.5"/>
      <geom type="capsule" fromto="-0.25 -0.22 0 0.25 -0.22 0" size="0.012" rgba="0.1 0.1 0.1 1"/>
      <geom type="capsule" fromto="-0.25 0.22 0 0.25 0.22 0" size="0.012" rgba="0.1 0.1 0.1 1"/>
      <geom type="capsule" fromto="0 -0.22 0 0 0.22 0" size="0.015" rgba="0.1 0.1 0.1 1"/>
      <geom class="rotor" pos="0.25 -0.22 0.03"/><geom class="rotor" pos="0.25 0.22 0.03"/>
      <geom class="rotor" pos="0.25 -0.22 -0.03"/><geom class="rotor" pos="0.25 0.22 -0.03"/>
      <geom class="rotor" pos="-0.25 -0.22 0.03"/><geom class="rotor" pos="-0.25 0.22 0.03"/>
      <geom class="rotor" pos="-0.25 -0.22 -0.03"/><geom class="rotor" pos="-0.25 0.22 -0.03"/>
      <geom type="capsule" fromto="0 0 -0.05 0.9 0 -0.05" size="0.01" rgba="0.6 0.6 0.6 1"/>
      <geom type="box" pos="0.2 0 -0.07" size="0.06 0.05 0.01" rgba="0.9 0.5 0.1 1"/>
      <geom name="ee_tip" type="sphere" pos="0.92 0 -0.05" size="0.02" rgba="0.9 0.1 0.1 1"/>
      <geom type="cylinder" fromto="-0.1 -0.1 -0.04 -0.1 -0.1 -0.2" size="0.008"/>
      <geom type="cylinder" fromto="-0.1 0.1 -0.04 -0.1 0.1 -0.2" size="0.008"/>
      <geom type="cylinder" fromto="0.1 -0.1 -0.04 0.1 -0.1 -0.2" size="0.008"/>
      <geom type="cylinder" fromto="0.1 0.1 -0.04 0.1 0.1 -0.2" size="0.008"/>
    </body>
  </worldbody>
</mujoco>
)";

struct Scene {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  CameraSpec camera = CameraSpec::named("side");
};

std::string g_model_path;  // --model=...

void throwMujocoError(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}
void printMujocoWarning(const char* message) {
  std::fprintf(stderr, "MuJoCo warning: %s\n", message);
}

Scene& scene() {
  static Scene s = [] {
    Scene loaded;
    std::string path = g_model_path;
    if (path.empty()) {
      // the compiler reads files only: write the built-in scene to a temporary one
      char name[] = "/tmp/aerobull-render-bench-XXXXXX.xml";
      const int fd = ::mkstemps(name, 4);
      if (fd < 0) {
        throw std::runtime_error("cannot create a temporary model file");
      }
      ::close(fd);
      std::ofstream(name) << kBenchSceneXml;
      path = name;
    } else {
      loaded.camera = CameraSpec::defaultFree();
    }
    char error[1024] = "";
    loaded.m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (path != g_model_path) {
      std::remove(path.c_str());
    }
    if (loaded.m == nullptr) {
      throw std::runtime_error("cannot load " + path + ": " + error);
    }
    loaded.d = mj_makeData(loaded.m);
    mj_forward(loaded.m, loaded.d);
    return loaded;
  }();
  return s;
}

RenderSettings settingsFor(const benchmark::State& state) {
  RenderSettings s;
  s.width = static_cast<int>(state.range(0));
  s.height = static_cast<int>(state.range(1));
  s.shadows = state.range(2) != 0;
  s.multisamples = state.range(3) != 0 ? kMultisamples : 0;
  s.camera = scene().camera;
  return s;
}

// render + readPixels (and the row flip) of one frame per iteration
void BM_Render(benchmark::State& state) {
  Scene& sc = scene();
  OffscreenRenderer renderer(sc.m, settingsFor(state));
  Image image;
  renderer.render(sc.m, sc.d, nullptr, image);  // warm-up: shaders, shadow map, buffers
  for (auto _ : state) {
    renderer.render(sc.m, sc.d, nullptr, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["frames"] = static_cast<double>(state.iterations());
}

// one 60-frame clip per iteration: physics steps at 1 ms, VideoRecorder renders at 30 fps of
// sim time, ffmpeg encodes on the writer thread; includes ffmpeg's start and finish
void BM_EndToEnd(benchmark::State& state) {
  Scene& sc = scene();
  const std::string out = "/tmp/aerobull-render-bench-" + std::to_string(::getpid()) + ".mp4";
  const Overlay overlay = makeScenarioOverlay("push", 0.6, 0.18, 13.2);
  std::int64_t frames = 0;
  double steady_s = 0.0;
  for (auto _ : state) {
    VideoSettings vs;
    vs.output_path = out;
    vs.fps = kVideoFps;
    vs.render = settingsFor(state);
    VideoRecorder recorder(sc.m, vs);
    mj_resetData(sc.m, sc.d);
    mj_forward(sc.m, sc.d);
    auto steady_start = std::chrono::steady_clock::now();
    while (recorder.framesEmitted() < kClipFrames) {
      sc.d->qvel[0] = 0.5;  // keep the vehicle moving: every frame differs
      mj_step(sc.m, sc.d);
      const std::int64_t before = recorder.framesEmitted();
      recorder.onStep(sc.m, sc.d, overlay);
      if (before < kSteadyFromFrame && recorder.framesEmitted() >= kSteadyFromFrame) {
        steady_start = std::chrono::steady_clock::now();
      }
    }
    steady_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - steady_start).count();
    recorder.finish();
    frames += recorder.framesEmitted();
  }
  std::remove(out.c_str());
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["steady_fps"] = steady_s > 0.0 ? static_cast<double>(state.iterations()) *
                                                      (kClipFrames - kSteadyFromFrame) / steady_s
                                                : 0.0;
}

void configurations(benchmark::internal::Benchmark* b) {
  for (const auto& size : {std::pair{640, 480}, std::pair{1280, 720}}) {
    for (int shadows : {0, 1}) {
      for (int msaa : {0, 1}) {
        b->Args({size.first, size.second, shadows, msaa});
      }
    }
  }
  b->ArgNames({"w", "h", "shadows", "msaa4"});
}

BENCHMARK(BM_Render)
    ->Apply(configurations)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EndToEnd)
    ->Apply(configurations)
    ->UseRealTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Prints the usual console output and keeps each run's frame rate for the summary.
class FpsReporter : public benchmark::ConsoleReporter {
 public:
  // (kind, width, height, shadows, msaa) -> frames per second of wall time
  using Key = std::tuple<std::string, int, int, int, int>;
  std::map<Key, double> fps;
  std::map<Key, double> steady_fps;  ///< end to end, frames 20..80 (the pipeline's throughput)

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration) {
        continue;
      }
      const auto frames = run.counters.find("frames");
      if (frames == run.counters.end() || run.real_accumulated_time <= 0) {
        continue;
      }
      // name: BM_Render/w:640/h:480/shadows:0/msaa4:0/min_time:1.000/real_time
      const std::string name = run.benchmark_name();
      int w = 0, h = 0, shadows = 0, msaa = 0;
      const auto at = name.find("/w:");
      if (at == std::string::npos ||
          std::sscanf(name.c_str() + at, "/w:%d/h:%d/shadows:%d/msaa4:%d", &w, &h, &shadows,
                      &msaa) != 4) {
        continue;
      }
      const Key key{name.substr(0, at), w, h, shadows, msaa};
      fps[key] = frames->second.value / run.real_accumulated_time;
      const auto steady = run.counters.find("steady_fps");
      if (steady != run.counters.end()) steady_fps[key] = steady->second.value;
    }
  }
};

void printSummary(const FpsReporter& r) {
  auto get = [&](const char* kind, int w, int h, int shadows, int msaa) {
    const auto it = r.fps.find({kind, w, h, shadows, msaa});
    return it == r.fps.end() ? 0.0 : it->second;
  };
  const double base = get("BM_Render", 640, 480, 0, 0);
  std::printf("\nframes per second (wall time), %s\n",
              g_model_path.empty() ? "built-in scene" : g_model_path.c_str());
  const auto steady = [&](int w, int h, int shadows, int msaa) {
    const auto it = r.steady_fps.find({"BM_EndToEnd", w, h, shadows, msaa});
    return it == r.steady_fps.end() ? 0.0 : it->second;
  };
  std::printf("%-16s %-9s %9s %9s %10s %9s %10s %12s %9s\n", "config", "size", "render", "e2e clip",
              "clip/rend", "e2e flow", "flow/rend", "render/base", "ref");
  // the prototype's figures for render+readPixels (shadows without MSAA was not measured)
  const std::map<std::tuple<int, int, int, int>, double> reference = {
      {{640, 0, 0, 0}, 72},  {{640, 0, 0, 1}, 38},  {{640, 0, 1, 1}, 21},
      {{1280, 0, 0, 0}, 48}, {{1280, 0, 0, 1}, 21}, {{1280, 0, 1, 1}, 13}};
  for (const auto& size : {std::pair{640, 480}, std::pair{1280, 720}}) {
    for (int shadows : {0, 1}) {
      for (int msaa : {0, 1}) {
        const double render = get("BM_Render", size.first, size.second, shadows, msaa);
        const double e2e = get("BM_EndToEnd", size.first, size.second, shadows, msaa);
        if (render == 0 && e2e == 0) {
          continue;
        }
        const std::string config =
            std::string(shadows ? "shadows" : "plain") + (msaa ? "+msaa4" : "");
        const auto ref = reference.find({size.first, 0, shadows, msaa});
        char ref_text[16] = "-";
        if (ref != reference.end()) {
          std::snprintf(ref_text, sizeof(ref_text), "%.0f", ref->second);
        }
        const double flow = steady(size.first, size.second, shadows, msaa);
        std::printf("%-16s %4dx%-4d %9.1f %9.1f %10.2f %9.1f %10.2f %12.2f %9s\n", config.c_str(),
                    size.first, size.second, render, e2e, render > 0 ? e2e / render : 0.0, flow,
                    render > 0 ? flow / render : 0.0, base > 0 ? render / base : 0.0, ref_text);
      }
    }
  }
  std::printf(
      "render = render + readPixels + row flip; e2e = mj_step at 1 ms + render at %.0f fps of "
      "sim time + ffmpeg libx264 veryfast yuv420p: 'clip' over the whole %d-frame clip (ffmpeg's "
      "start-up and flush included), 'flow' from frame %d to %d (the pipeline's throughput); "
      "ref = prototype render+readPixels on this kind of machine\n",
      kVideoFps, kClipFrames, kSteadyFromFrame, kClipFrames);
}

}  // namespace

int main(int argc, char** argv) {
  mju_user_error = throwMujocoError;
  mju_user_warning = printMujocoWarning;
  ::unsetenv("DISPLAY");  // measure the headless path only

  // our own flag, removed before Google Benchmark parses the rest
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    constexpr const char* kModelFlag = "--model=";
    if (std::strncmp(argv[i], kModelFlag, std::strlen(kModelFlag)) == 0) {
      g_model_path = argv[i] + std::strlen(kModelFlag);
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) {
    return 1;
  }
  FpsReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
