// The `aerobull` subcommands. Exit codes, for every command:
//   0 success (every phase stable)      1 completed, with an unstable phase / check failed
//   2 invalid input (scenario, option)  3 could not run (model, simulator, output folder)
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace aerobull::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUnstable = 1;
inline constexpr int kExitInvalidInput = 2;
inline constexpr int kExitCouldNotRun = 3;

/// Where shipped files live (overridable with --models / AEROBULL_MODELS).
struct Paths {
  std::string models_dir;
  std::string scenarios_dir;
};

struct RunArgs {
  std::string scenario;  ///< file path or a shipped scenario's name
  std::string out_dir;   ///< default out/<scenario name>
  std::optional<std::uint64_t> seed;
  std::string video;  ///< MP4 path, empty for none
  int width = 640, height = 480, fps = 30;
  std::string camera = "side";
  bool shadows = true;   ///< shadow maps (about -40 % frame rate)
  int multisamples = 4;  ///< MSAA samples, 0 = off (4 roughly halves the frame rate)
  std::string frames_dir;
  bool progress = false;
  bool no_plots = false;
};

int runCommand(const Paths& paths, const RunArgs& args);
int listCommand(const Paths& paths);
int checkCommand(const Paths& paths, const std::string& scenario, const std::string& golden,
                 std::optional<std::uint64_t> seed, bool progress);
int goldenCommand(const Paths& paths, const std::string& scenario, const std::string& out,
                  const std::vector<std::uint64_t>& seeds, bool progress);
int renderCommand(const Paths& paths, const std::string& scenario, double at_s,
                  const std::string& png, int width, int height, const std::string& camera);

/// Prints the paper-vs-simulation table of run folders; with readme, also replaces the
/// table between the results markers in that file.
int reportCommand(const Paths& paths, const std::vector<std::string>& run_dirs,
                  const std::string& readme);

/// Subcommands defined in their own files (sweep_command.cpp, model_command.cpp,
/// sitl_command.cpp). Each adds its subcommands to `app` and returns the function that runs
/// them once parsed (it returns -1 when none of its subcommands was chosen).
using CommandRunner = std::function<int()>;
CommandRunner registerSweepCommands(CLI::App& app, const Paths& paths);
CommandRunner registerModelCommands(CLI::App& app, const Paths& paths);
CommandRunner registerSitlCommand(CLI::App& app, const Paths& paths);
CommandRunner registerCalibrateCommand(CLI::App& app, const Paths& paths);
CommandRunner registerStabilityCommand(CLI::App& app, const Paths& paths);

/// Resolves a scenario argument: an existing path, or NAME -> scenarios_dir/NAME.yaml.
std::string resolveScenarioPath(const Paths& paths, const std::string& arg);

}  // namespace aerobull::app
