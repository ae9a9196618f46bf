// The `aerobull` subcommands. Exit codes, for every command:
//   0 success (every phase stable)      1 completed, with an unstable phase / check failed
//   2 invalid input (scenario, option)  3 could not run (model, simulator, output folder)
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef AEROBULL_WITH_RENDER
#include "aerobull/render/camera_spec.hpp"
#include "aerobull/render/error.hpp"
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

#ifdef AEROBULL_WITH_RENDER
/// A --camera value that does not parse, or names a camera or body the model lacks: invalid
/// input (exit 2), though the names can be checked only once the model is compiled.
class BadCamera : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks every view of a --camera value against model `m` (render/camera_spec.hpp).
/// @throws BadCamera with the renderer's one-line message.
inline void requireCameras(const mjModel* m, const std::string& camera) {
  try {
    for (const render::CameraSpec& spec : render::parseCameraViews(camera)) {
      render::resolveCamera(m, spec);
    }
  } catch (const std::invalid_argument& e) {
    throw BadCamera(e.what());
  } catch (const render::RenderError& e) {
    throw BadCamera(std::string("--camera: ") + e.what());
  }
}
#endif

/// Checks --seed / --seeds: a whole number 0 .. 2^64 - 1. CLI11 reads "-1" into an unsigned
/// as 2^64 - 1 (strtoull wraps) and saturates a larger number to it, so anything but digits,
/// and any number above 2^64 - 1, is refused before the conversion.
inline const CLI::Validator& seedValidator() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        static const std::string kMax = "18446744073709551615";
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "seed " + text + " is not a whole number (allowed: 0 .. " + kMax + ")";
        }
        const std::string digits = text.substr(std::min(text.find_first_not_of('0'), text.size()));
        if (digits.size() > kMax.size() || (digits.size() == kMax.size() && digits > kMax)) {
          return "seed " + text + " is too large (allowed: 0 .. " + kMax + ")";
        }
        return "";
      },
      "SEED", "seed");
  return validator;
}

/// Checks a number option: finite and in [lo, hi] (lo excluded when `lo_open`), with a message
/// naming the value and the range in the option's unit. CLI::Range lets NaN through (every
/// comparison with it is false) and prints infinity's bound as 309 digits.
inline CLI::Validator finiteIn(double lo, double hi, const std::string& unit,
                               bool lo_open = false) {
  const auto bound = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  const std::string in_unit = unit.empty() ? "" : " " + unit;
  const std::string range =
      std::isinf(hi) ? (lo_open ? "> " : ">= ") + bound(lo) + in_unit
                     : (lo_open ? "(" : "[") + bound(lo) + ", " + bound(hi) + "]" + in_unit;
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
          return text + " is not a finite number (allowed: " + range + ")";
        }
        if (v < lo || (lo_open && v == lo) || v > hi) {
          return text + " is out of range (allowed: " + range + ")";
        }
        return "";
      },
      "NUMBER", "finite number");
}

/// Checks a path option that must not be empty ("--out ''" would otherwise mean the default,
/// or the current folder, silently).
inline const CLI::Validator& nonEmptyPath() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "empty (allowed: a path)" : "";
      },
      "PATH", "path");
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
