// The `aerobull` subcommands. Exit codes, for every command:
//   0 success (every phase stable)      1 completed, with an unstable phase / check failed
//   2 invalid input (scenario, option)  3 could not run (model, simulator, output folder)
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#ifdef AEROBULL_WITH_RENDER
#include "aerobull/render/camera_spec.hpp"
#endif

namespace aerobull::app {

/// --help text of --camera: run and render share one vocabulary (render/camera_spec.hpp).
inline const char* cameraOptionHelp() {
#ifdef AEROBULL_WITH_RENDER
  return render::cameraHelp();
#else
  return "camera (this build has no render module)";
#endif
}

/// Checks --seed / --seeds: a whole number 0 .. 2^64 - 1. CLI11 reads "-1" into an unsigned
/// as 2^64 - 1 (strtoull wraps), so anything but digits is refused before the conversion.
inline const CLI::Validator& seedValidator() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "seed " + text + " is not a whole number (allowed: 0 .. 18446744073709551615)";
        }
        return "";
      },
      "SEED", "seed");
  return validator;
}

/// Wall-clock seconds since `start` (progress lines, --benchmark).
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline constexpr int kExitOk = 0;
inline constexpr int kExitUnstable = 1;
inline constexpr int kExitInvalidInput = 2;
inline constexpr int kExitCouldNotRun = 3;

/// Where shipped files live (overridable with --models / AEROBULL_MODELS).
struct Paths {
  std::string models_dir;
  std::string scenarios_dir;
};

/// Every subcommand is defined in its own file (run_command.cpp: run, list, check, golden, which
/// share the scenario loading and the result table; render_command.cpp, report_command.cpp,
/// sweep_command.cpp, model_command.cpp, sitl_command.cpp, calibrate_command.cpp). Each
/// register function adds its subcommands to `app` and returns the function that runs them once
/// parsed (it returns -1 when none of its subcommands was chosen). `paths` must outlive the
/// runner: the global options fill it in during parsing.
using CommandRunner = std::function<int()>;
CommandRunner registerRunCommand(CLI::App& app, const Paths& paths);
CommandRunner registerListCommand(CLI::App& app, const Paths& paths);
CommandRunner registerCheckCommand(CLI::App& app, const Paths& paths);
CommandRunner registerGoldenCommand(CLI::App& app, const Paths& paths);
CommandRunner registerRenderCommand(CLI::App& app, const Paths& paths);
CommandRunner registerReportCommand(CLI::App& app, const Paths& paths);
CommandRunner registerSweepCommands(CLI::App& app, const Paths& paths);
CommandRunner registerModelCommands(CLI::App& app, const Paths& paths);
CommandRunner registerSitlCommand(CLI::App& app, const Paths& paths);
CommandRunner registerCalibrateCommand(CLI::App& app, const Paths& paths);
CommandRunner registerCompanionCommand(CLI::App& app, const Paths& paths);
CommandRunner registerStabilityCommand(CLI::App& app, const Paths& paths);

/// Resolves a scenario argument: an existing path, or NAME -> scenarios_dir/NAME.yaml.
std::string resolveScenarioPath(const Paths& paths, const std::string& arg);

}  // namespace aerobull::app
