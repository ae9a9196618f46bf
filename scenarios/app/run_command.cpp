#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "aerobull/scenarios/golden.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/plots.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "commands.hpp"
#include "interrupt.hpp"
#include "staged_output.hpp"
#ifdef AEROBULL_WITH_RENDER
#include "aerobull/render/video_recorder.hpp"
#endif

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;
using scenarios::RunResult;
using scenarios::Scenario;

/// `v` rounded to `decimals` places, with a value that rounds to zero from below printed as
/// 0.000, not -0.000 (the plate's l settles a fraction of a millimetre below zero).
double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale + 0.0;
}

void printTable(const Scenario& s, const RunResult& r) {
  const double rtf = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  std::printf("\n%s (seed %llu): %.1f s simulated in %.1f s (%.*fx real time)\n", s.name.c_str(),
              static_cast<unsigned long long>(s.seed), r.sim_time_s, r.wall_time_s,
              rtf < 10.0 ? 1 : 0, rtf);
  std::printf("%-16s %8s %6s %14s %8s %6s %6s %8s %7s  %s\n", "phase", "dp [m]", "l [m]",
              "force [N]", "max [N]", "back", "front", "att[deg]", "contact", "verdict");
  for (const auto& p : r.record.phases) {
    char dp[16] = "-";
    if (p.push) std::snprintf(dp, sizeof dp, "%.2f", p.delta_p_m);
    std::printf("%-16s %8s %6.3f %7.2f +- %4.2f %8.2f %6.2f %6.2f %8.2f %7.2f  %s\n",
                p.name.c_str(), dp, rounded(p.l_m, 3), rounded(p.force_mean_N, 2), p.force_std_N,
                p.force_max_N, p.omega_ratio_max_back, p.omega_ratio_max_front,
                p.attitude_error_max_deg, p.contact_fraction, p.verdict.c_str());
  }
  if (r.record.failure != scenarios::Failure::kNone) {
    std::printf("run ended early: %s: %s\n", scenarios::failureName(r.record.failure),
                r.record.failure_detail.c_str());
  }
}

bool loadOrReport(const Paths& paths, const std::string& arg, Scenario& out) {
  try {
    out = scenarios::loadScenario(resolveScenarioPath(paths, arg), paths.models_dir);
    return true;
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return false;
  }
}

bool progressWanted(bool forced) { return forced || isatty(STDERR_FILENO); }

struct RunArgs {
  std::string scenario = "case1";  ///< file path or a shipped scenario's name
  std::string out_dir;             ///< default out/<scenario name>
  std::optional<std::uint64_t> seed;
  std::string video;  ///< MP4 path, empty for none
  int width = 640, height = 480, fps = 30;
  double speed = 1.0;  ///< sim seconds per video second (time-lapse above 1)
  std::string camera = "tracking";
  bool shadows = true;   ///< shadow maps (about -40 % frame rate)
  int multisamples = 4;  ///< MSAA samples, 0 = off (4 roughly halves the frame rate)
  std::string frames_dir;
  bool progress = false;
  bool no_plots = false;
};

int listCommand(const Paths& paths) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(paths.scenarios_dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << paths.scenarios_dir
              << ": no scenario files (*.yaml) here (allowed: --scenarios FOLDER with the shipped "
                 "scenarios)\n";
    return kExitInvalidInput;
  }
  for (const fs::path& f : files) {
    try {
      const Scenario s = scenarios::loadScenario(f.string(), paths.models_dir);
      std::printf("%-14s %6.0f s  %s\n", s.name.c_str(), s.duration_s(), s.description.c_str());
    } catch (const scenarios::ScenarioError& e) {
      std::printf("%-14s INVALID: %s\n", f.stem().c_str(), e.messages().front().c_str());
    }
  }
  return kExitOk;
}

// The one line of an interrupted run: where it stopped (`during`: a failure the signal caused
// ended the run, e.g. ffmpeg got the terminal's SIGINT too) and what it kept.
int reportInterruptedRun(const RunResult& result, bool during, const std::string& out,
                         bool video_written, const std::string& video) {
  char where[160];
  if (result.interrupted) {
    std::snprintf(where, sizeof where, "at t = %.1f s of phase %s", result.sim_time_s,
                  result.interrupted_phase.c_str());
  } else {
    std::snprintf(where, sizeof where, "%s",
                  during ? "during the run" : "after the run, before its outputs were in place");
  }
  std::cerr << "aerobull run: interrupted (" << interruptName() << ") " << where
            << "; nothing written to " << out
            << (video_written ? " (the video " + video + " is complete)" : "") << "\n";
  return interruptExitCode();
}

int runCommand(const Paths& paths, const RunArgs& args) {
  Scenario scenario;
  if (!loadOrReport(paths, args.scenario, scenario)) return kExitInvalidInput;
  if (args.seed) scenario.seed = *args.seed;
  const std::string out = args.out_dir.empty() ? "out/" + scenario.name : args.out_dir;
  // found before the run, not when its outputs are moved into place
  if (fs::exists(out) && !fs::is_directory(out)) {
    std::cerr << out << ": cannot create or write the output folder (it is a file)\n";
    return kExitCouldNotRun;
  }
  if (!args.video.empty() && fs::is_directory(args.video)) {
    std::cerr << "--video: " << args.video << " is a directory (allowed: an MP4 file path)\n";
    return kExitInvalidInput;
  }
  // before the stage exists: a signal from here on ends the run with the stage removed
  const InterruptHandlers interrupt_handlers;
  // the outputs appear in `out` only once all of them are complete (staged_output.hpp); a video
  // asked for inside `out` needs the folder before the first frame
  std::optional<StagedOutput> stage;
  try {
    if (!args.video.empty() && fs::absolute(args.video).lexically_normal().parent_path() ==
                                   (fs::absolute(out) / "x").lexically_normal().parent_path()) {
      fs::create_directories(out);
    }
    stage.emplace(out);
  } catch (const std::exception&) {
    std::cerr << out << ": cannot create or write the output folder\n";
    return kExitCouldNotRun;
  }

  // the time series goes to the stage row by row as the run goes, so the run keeps no samples
  // (its memory stays flat however long it runs)
  std::optional<scenarios::TimeseriesWriter> timeseries;
  try {
    timeseries.emplace((fs::path(stage->dir()) / "timeseries.csv").string());
  } catch (const std::exception& e) {
    std::cerr << "aerobull run: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  scenarios::RunOptions options;
  options.progress = progressWanted(args.progress);
  options.stop = &interruptFlag();
  options.observer = [&](const sim::Plant&, const scenarios::Sample& s, const std::string&) {
    timeseries->write(s);
  };
#ifdef AEROBULL_WITH_RENDER
  std::unique_ptr<render::VideoRecorder> video;
  if (!args.video.empty()) {
    options.observer = [&](const sim::Plant& plant, const scenarios::Sample& s,
                           const std::string& phase) {
      timeseries->write(s);
      if (interrupted()) return;  // the run ends at its next step
      if (!video) {
        requireCameras(plant.model(), args.camera);
        render::VideoSettings vs;
        vs.output_path = args.video;
        vs.frames_dir = args.frames_dir;
        vs.fps = args.fps;
        vs.speed = args.speed;
        vs.render.width = args.width;
        vs.render.height = args.height;
        vs.render.shadows = args.shadows;
        vs.render.multisamples = args.multisamples;
        vs.render.setViews(args.camera);
        vs.stop = &interruptFlag();
        try {
          video = std::make_unique<render::VideoRecorder>(plant.model(), vs);
        } catch (const render::RenderStartupInterrupted&) {
          return;  // ffmpeg is gone with the encoder; the run ends at its next step
        }
      }
      video->onStep(plant.model(), plant.data(),
                    render::makeScenarioOverlay(phase, s.delta_p_m, s.plate_m, s.force_N));
    };
  }
#else
  if (!args.video.empty()) {
    std::cerr << "--video: this build has no renderer (render/ was not built)\n";
    return kExitInvalidInput;
  }
#endif

  // a signal ends the run at its next step; a failure it caused (ffmpeg or gnuplot got the
  // terminal's SIGINT too) is reported as the interruption, not as an error
  RunResult result;
  bool video_written = false, failed = false;
  try {
    result = scenarios::runScenario(scenario, options);
#ifdef AEROBULL_WITH_RENDER
    if (video && !interrupted()) {
      video->finish();
      video_written = true;
    }
#endif
  }
#ifdef AEROBULL_WITH_RENDER
  catch (const BadCamera& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidInput;
  }
#endif
  catch (const std::exception& e) {
    if (!interrupted()) {
      std::cerr << "aerobull run: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
    failed = true;
  }
#ifdef AEROBULL_WITH_RENDER
  video.reset();  // without finish(): ffmpeg is killed and its temporary file removed
#endif
  if (interrupted()) return reportInterruptedRun(result, failed, out, video_written, args.video);

  try {
    const fs::path dir(stage->dir());
    timeseries->finish();
    scenarios::writeFileAtomically(
        (dir / "summary.json").string(),
        scenarios::summaryJson(scenario, result.record, result.model_hash));
    if (!args.no_plots)
      scenarios::writePlots(dir.string(), scenario, result.record, &interruptFlag());
    if (!interrupted()) stage->publish();
  } catch (const std::exception& e) {
    if (!interrupted()) {
      stage->keep();
      std::cerr << "aerobull run: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
  }
  if (interrupted()) return reportInterruptedRun(result, false, out, video_written, args.video);
  printTable(scenario, result);
  std::printf("outputs in %s/\n", out.c_str());
  return result.record.anyUnstable() ? kExitUnstable : kExitOk;
}

int checkCommand(const Paths& paths, const std::string& arg, const std::string& golden_path,
                 std::optional<std::uint64_t> seed, bool progress) {
  Scenario scenario;
  if (!loadOrReport(paths, arg, scenario)) return kExitInvalidInput;
  scenarios::Golden golden;
  try {
    golden = scenarios::loadGolden(golden_path);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidInput;
  }
  scenarios::RunOptions options;
  options.seed = seed;
  options.progress = progressWanted(progress);
  RunResult result;
  try {
    result = scenarios::runScenario(scenario, options);
  } catch (const std::exception& e) {
    std::cerr << "aerobull check: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  const auto violations = scenarios::compareWithGolden(golden, result.record);
  for (const auto& v : violations) std::printf("FAIL %s\n", v.c_str());
  std::printf("%s: %zu phases against %s: %s\n", scenario.name.c_str(), golden.phases.size(),
              golden_path.c_str(), violations.empty() ? "inside every band" : "OUTSIDE");
  return violations.empty() ? kExitOk : kExitUnstable;
}

int goldenCommand(const Paths& paths, const std::string& arg, const std::string& out,
                  const std::vector<std::uint64_t>& seeds, bool progress) {
  Scenario scenario;
  if (!loadOrReport(paths, arg, scenario)) return kExitInvalidInput;
  // before the runs, not after them
  if (fs::is_directory(out)) {
    std::cerr << "--out: " << out << " is a directory (allowed: a golden file path)\n";
    return kExitInvalidInput;
  }
  // the band comes from the seeds' scatter: a seed twice is a run counted twice
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (seeds[i] == seeds[k]) {
        std::cerr << "--seeds: " << seeds[i] << " is given twice (allowed: distinct seeds)\n";
        return kExitInvalidInput;
      }
    }
  }
  std::vector<scenarios::RunRecord> runs;
  for (std::uint64_t seed : seeds) {
    scenarios::RunOptions options;
    options.seed = seed;
    options.progress = progressWanted(progress);
    try {
      runs.push_back(scenarios::runScenario(scenario, options).record);
    } catch (const std::exception& e) {
      std::cerr << "aerobull golden: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
  }
  std::string seed_list;
  for (auto s : seeds) seed_list += (seed_list.empty() ? "" : ",") + std::to_string(s);
  const std::string regenerate =
      "aerobull golden " + scenario.name + " --seeds " + seed_list + " --out " + out;
  try {
    scenarios::writeFileAtomically(
        out, scenarios::goldenJson(scenarios::makeGolden(scenario.name, seeds, runs, regenerate)));
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return kExitCouldNotRun;
  }
  std::printf("wrote %s from %zu seeds\n", out.c_str(), seeds.size());
  return kExitOk;
}

struct CheckArgs {
  std::string scenario, golden;
  std::optional<std::uint64_t> seed;
  bool progress = false;
};

struct GoldenArgs {
  std::string scenario, out;
  std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};
  bool progress = false;
};

}  // namespace

std::string resolveScenarioPath(const Paths& paths, const std::string& arg) {
  if (fs::exists(arg)) return arg;
  const fs::path shipped = fs::path(paths.scenarios_dir) / (arg + ".yaml");
  return fs::exists(shipped) ? shipped.string() : arg;
}

CommandRunner registerRunCommand(CLI::App& app, const Paths& paths) {
  auto run = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "run a scenario (default: case1) and write its outputs");
  cmd->add_option("scenario", run->scenario, "scenario file, or a shipped name (aerobull list)");
  cmd->add_option("--out", run->out_dir, "output folder (default out/<scenario name>)")
      ->check(nonEmptyPath());
  cmd->add_option("--seed", run->seed, "noise seed (default: the scenario's)")
      ->check(seedValidator());
  auto* video = cmd->add_option("--video", run->video, "also write an H.264 MP4 of the run")
                    ->check(nonEmptyPath());
  cmd->add_option("--width", run->width, "video width [px]")->check(CLI::Range(16, 1920));
  cmd->add_option("--height", run->height, "video height [px]")->check(CLI::Range(16, 1080));
  cmd->add_option("--fps", run->fps, "video frames per second")->check(CLI::Range(1, 120));
  cmd->add_option("--speed", run->speed,
                  "sim seconds per video second (8: an 8x time-lapse, fps/8 frames per sim s)")
      ->check(finiteIn(0.1, 100.0, ""));
  cmd->add_option("--camera", run->camera, cameraOptionHelp());
  cmd->add_option("--frames", run->frames_dir, "also write every video frame as PNG here")
      ->check(nonEmptyPath())
      ->needs(video);
  cmd->add_flag("!--no-shadows", run->shadows, "video without shadows (faster)");
  cmd->add_option("--multisamples", run->multisamples, "video MSAA samples, 0 = off (faster)")
      ->check(CLI::Range(0, 16));
  cmd->add_flag("--progress", run->progress, "progress line even when stderr is not a terminal");
  cmd->add_flag("--no-plots", run->no_plots, "skip the PNG plots");
  return [cmd, run, &paths] { return *cmd ? runCommand(paths, *run) : -1; };
}

CommandRunner registerListCommand(CLI::App& app, const Paths& paths) {
  auto* cmd = app.add_subcommand("list", "list the shipped scenarios");
  return [cmd, &paths] { return *cmd ? listCommand(paths) : -1; };
}

CommandRunner registerCheckCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand(
      "check", "run a scenario and compare its per-phase metrics with a golden file");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  cmd->add_option("--golden", args->golden, "golden file (default scenarios/golden/<name>.json)")
      ->check(nonEmptyPath());
  cmd->add_option("--seed", args->seed, "noise seed (default: the scenario's)")
      ->check(seedValidator());
  cmd->add_flag("--progress", args->progress, "progress line on stderr");
  return [cmd, args, &paths] {
    if (!*cmd) return -1;
    const std::string golden =
        args->golden.empty()
            ? paths.scenarios_dir + "/golden/" + fs::path(args->scenario).stem().string() + ".json"
            : args->golden;
    return checkCommand(paths, args->scenario, golden, args->seed, args->progress);
  };
}

CommandRunner registerGoldenCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<GoldenArgs>();
  auto* cmd = app.add_subcommand(
      "golden", "regenerate a golden file from runs over several seeds (band from their scatter)");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  cmd->add_option("--out", args->out, "golden file to write")->required()->check(nonEmptyPath());
  cmd->add_option("--seeds", args->seeds, "seeds to run")->delimiter(',')->check(seedValidator());
  cmd->add_flag("--progress", args->progress, "progress line on stderr");
  return [cmd, args, &paths] {
    return *cmd ? goldenCommand(paths, args->scenario, args->out, args->seeds, args->progress) : -1;
  };
}

}  // namespace aerobull::app
