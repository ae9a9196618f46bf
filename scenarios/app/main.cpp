// aerobull: the testbed's command line. `aerobull --help` lists the commands; each has --help.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#ifdef AEROBULL_WITH_RENDER
#include "aerobull/render/renderer_startup.hpp"
#endif
#include "aerobull/sim/mujoco_error.hpp"
#include "commands.hpp"
#include "data_root.hpp"

namespace {

aerobull::app::Paths defaultPaths() {
  aerobull::app::Paths p;
  const char* env = std::getenv("AEROBULL_MODELS");
  p.models_dir = env ? env : aerobull::app::dataRoot() + "/models";
  p.scenarios_dir = aerobull::app::dataRoot() + "/scenarios";
  return p;
}

int runCommandLine(int argc, char** argv) {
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

  // in the order of `aerobull --help`
  const std::vector<CommandRunner> commands = {
      registerRunCommand(app, paths),       registerListCommand(app, paths),
      registerCheckCommand(app, paths),     registerGoldenCommand(app, paths),
      registerRenderCommand(app, paths),    registerReportCommand(app, paths),
      registerSweepCommands(app, paths),    registerModelCommands(app, paths),
      registerSitlCommand(app, paths),      registerCalibrateCommand(app, paths),
      registerCompanionCommand(app, paths), registerStabilityCommand(app, paths)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitInvalidInput;
  }
  try {
    for (const CommandRunner& run_chosen : commands) {
      const int rc = run_chosen();
      if (rc >= 0) return rc;
    }
  } catch (const std::exception& e) {
    std::cerr << "aerobull: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  return kExitInvalidInput;
}

}  // namespace

int main(int argc, char** argv) {
  const int rc = runCommandLine(argc, argv);
#ifdef AEROBULL_WITH_RENDER
  // a renderer start-up abandoned on a signal may still be inside Mesa: end without the exit
  // handlers it would race (renderer_startup.hpp); the outputs were cleaned up before this
  if (aerobull::render::renderStartupsAbandoned() > 0) {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(rc);
  }
#endif
  return rc;
}
