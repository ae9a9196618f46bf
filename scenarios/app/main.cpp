// aerobull: the testbed's command line. `aerobull --help` lists the commands; each has --help.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "aerobull/sim/mujoco_error.hpp"
#include "commands.hpp"

namespace {

aerobull::app::Paths defaultPaths() {
  aerobull::app::Paths p;
  const char* env = std::getenv("AEROBULL_MODELS");
  p.models_dir = env ? env : std::string(AEROBULL_SOURCE_DIR) + "/models";
  p.scenarios_dir = std::string(AEROBULL_SOURCE_DIR) + "/scenarios";
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace aerobull::app;
  aerobull::sim::installMujocoHandlers();
  Paths paths = defaultPaths();

  CLI::App app{
      "AEROBULL simulation testbed: pushing scenarios of the paper in MuJoCo 2.2.\n"
      "Exit codes: 0 ok, 1 completed with an unstable phase or a failed check,\n"
      "2 invalid input, 3 could not run."};
  app.require_subcommand(1);
  app.add_option("--models", paths.models_dir, "folder of the MJCF models")
      ->check(CLI::ExistingDirectory);
  app.add_option("--scenarios", paths.scenarios_dir, "folder of the shipped scenarios")
      ->check(CLI::ExistingDirectory);

  RunArgs run;
  run.scenario = "case1";
  auto* run_cmd =
      app.add_subcommand("run", "run a scenario (default: case1) and write its outputs");
  run_cmd->add_option("scenario", run.scenario, "scenario file, or a shipped name (aerobull list)");
  run_cmd->add_option("--out", run.out_dir, "output folder (default out/<scenario name>)");
  run_cmd->add_option("--seed", run.seed, "noise seed (default: the scenario's)");
  run_cmd->add_option("--video", run.video, "also write an H.264 MP4 of the run");
  run_cmd->add_option("--width", run.width, "video width [px]")->check(CLI::Range(16, 1920));
  run_cmd->add_option("--height", run.height, "video height [px]")->check(CLI::Range(16, 1080));
  run_cmd->add_option("--fps", run.fps, "video frames per second of sim time")
      ->check(CLI::Range(1, 120));
  run_cmd->add_option("--camera", run.camera,
                      "side | track | free:LX,LY,LZ,DIST,AZ_DEG,EL_DEG | a model camera name");
  run_cmd->add_option("--frames", run.frames_dir, "also write every video frame as PNG here");
  run_cmd->add_flag("!--no-shadows", run.shadows, "video without shadows (faster)");
  run_cmd->add_option("--multisamples", run.multisamples, "video MSAA samples, 0 = off (faster)")
      ->check(CLI::Range(0, 16));
  run_cmd->add_flag("--progress", run.progress, "progress line even when stderr is not a terminal");
  run_cmd->add_flag("--no-plots", run.no_plots, "skip the PNG plots");

  app.add_subcommand("list", "list the shipped scenarios");

  std::string check_scenario, golden;
  std::optional<std::uint64_t> check_seed;
  bool check_progress = false;
  auto* check_cmd = app.add_subcommand(
      "check", "run a scenario and compare its per-phase metrics with a golden file");
  check_cmd->add_option("scenario", check_scenario, "scenario file or shipped name")->required();
  check_cmd->add_option("--golden", golden, "golden file (default scenarios/golden/<name>.json)");
  check_cmd->add_option("--seed", check_seed, "noise seed (default: the scenario's)");
  check_cmd->add_flag("--progress", check_progress, "progress line on stderr");

  std::string golden_scenario, golden_out;
  std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};
  bool golden_progress = false;
  auto* golden_cmd = app.add_subcommand(
      "golden", "regenerate a golden file from runs over several seeds (band from their scatter)");
  golden_cmd->add_option("scenario", golden_scenario, "scenario file or shipped name")->required();
  golden_cmd->add_option("--out", golden_out, "golden file to write")->required();
  golden_cmd->add_option("--seeds", seeds, "seeds to run")->delimiter(',');
  golden_cmd->add_flag("--progress", golden_progress, "progress line on stderr");

  std::string render_scenario, png;
  double at_s = 0.0;
  int render_w = 640, render_h = 480;
  std::string render_camera = "side";
  auto* render_cmd = app.add_subcommand("render", "render one still of a scenario at a sim time");
  render_cmd->add_option("scenario", render_scenario, "scenario file or shipped name")->required();
  render_cmd->add_option("--at", at_s, "simulation time of the still [s]")
      ->required()
      ->check(CLI::NonNegativeNumber);
  render_cmd->add_option("--png", png, "PNG file to write")->required();
  render_cmd->add_option("--width", render_w, "[px]")->check(CLI::Range(16, 1920));
  render_cmd->add_option("--height", render_h, "[px]")->check(CLI::Range(16, 1080));
  render_cmd->add_option("--camera", render_camera, "as for run --camera");

  std::vector<std::string> report_dirs;
  std::string readme;
  auto* report_cmd = app.add_subcommand(
      "report", "paper-vs-simulation table from run folders (markdown), optionally into a README");
  report_cmd->add_option("runs", report_dirs, "run output folders (with summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  report_cmd->add_option("--readme", readme, "replace the results table in this file")
      ->check(CLI::ExistingFile);

  const std::vector<CommandRunner> extra = {
      registerSweepCommands(app, paths), registerModelCommands(app, paths),
      registerSitlCommand(app, paths), registerCalibrateCommand(app, paths),
      registerStabilityCommand(app, paths)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitInvalidInput;
  }
  try {
    if (*run_cmd) return runCommand(paths, run);
    if (app.got_subcommand("list")) return listCommand(paths);
    if (*check_cmd) {
      if (golden.empty()) {
        golden = paths.scenarios_dir + "/golden/" +
                 std::filesystem::path(check_scenario).stem().string() + ".json";
      }
      return checkCommand(paths, check_scenario, golden, check_seed, check_progress);
    }
    if (*golden_cmd)
      return goldenCommand(paths, golden_scenario, golden_out, seeds, golden_progress);
    if (*report_cmd) return reportCommand(paths, report_dirs, readme);
    if (*render_cmd) {
      return renderCommand(paths, render_scenario, at_s, png, render_w, render_h, render_camera);
    }
    for (const CommandRunner& run_extra : extra) {
      const int rc = run_extra();
      if (rc >= 0) return rc;
    }
  } catch (const std::exception& e) {
    std::cerr << "aerobull: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  return kExitInvalidInput;
}
