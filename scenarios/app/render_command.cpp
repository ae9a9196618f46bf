#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "commands.hpp"
#ifdef AEROBULL_WITH_RENDER
#include "aerobull/render/camera_spec.hpp"
#include "aerobull/render/still.hpp"
#endif

namespace aerobull::app {
namespace {

struct RenderArgs {
  std::string scenario, png;
  double at_s = 0.0;
  int width = 640, height = 480;
  std::string camera = "tracking";
};

int renderCommand(const Paths& paths, const std::string& arg, double at_s, const std::string& png,
                  int width, int height, const std::string& camera) {
#ifndef AEROBULL_WITH_RENDER
  (void)paths, (void)arg, (void)at_s, (void)png, (void)width, (void)height, (void)camera;
  std::cerr << "aerobull render: this build has no renderer (render/ was not built)\n";
  return kExitInvalidInput;
#else
  scenarios::Scenario scenario;
  try {
    scenario = scenarios::loadScenario(resolveScenarioPath(paths, arg), paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  if (at_s > scenario.duration_s()) {
    std::cerr << "--at: " << at_s << " s is after the scenario's end (allowed: [0, "
              << scenario.duration_s() << "] s)\n";
    return kExitInvalidInput;
  }
  if (std::filesystem::is_directory(png)) {
    std::cerr << "--png: " << png << " is a directory (allowed: a PNG file path)\n";
    return kExitInvalidInput;
  }
  render::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  try {
    settings.setViews(camera);
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidInput;
  }
  bool written = false, cameras_checked = false;
  scenarios::RunOptions options;
  options.stop_after_s = at_s;
  options.observer = [&](const sim::Plant& plant, const scenarios::Sample& s,
                         const std::string& phase) {
    // the camera names need the compiled model: checked at the first step
    if (!cameras_checked) requireCameras(plant.model(), camera);
    cameras_checked = true;
    if (written || s.time_s + 1e-9 < at_s) return;
    const render::Overlay overlay =
        render::makeScenarioOverlay(phase, s.delta_p_m, s.plate_m, s.force_N);
    render::renderStillToPng(plant.model(), plant.data(), settings, png, &overlay);
    written = true;
  };
  try {
    scenarios::runScenario(scenario, options);
  } catch (const BadCamera& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidInput;
  }
  if (!written) {
    std::cerr << "aerobull render: the run ended before " << at_s << " s (see aerobull run)\n";
    return kExitUnstable;
  }
  std::cout << "wrote " << png << "\n";
  return kExitOk;
#endif
}

}  // namespace

CommandRunner registerRenderCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "render one still of a scenario at a sim time");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  cmd->add_option("--at", args->at_s, "simulation time of the still [s]")
      ->required()
      ->check(finiteIn(0.0, std::numeric_limits<double>::infinity(), "s"));
  cmd->add_option("--png", args->png, "PNG file to write")->required()->check(nonEmptyPath());
  cmd->add_option("--width", args->width, "[px]")->check(CLI::Range(16, 1920));
  cmd->add_option("--height", args->height, "[px]")->check(CLI::Range(16, 1080));
  cmd->add_option("--camera", args->camera, cameraOptionHelp());
  return [cmd, args, &paths] {
    return *cmd ? renderCommand(paths, args->scenario, args->at_s, args->png, args->width,
                                args->height, args->camera)
                : -1;
  };
}

}  // namespace aerobull::app
