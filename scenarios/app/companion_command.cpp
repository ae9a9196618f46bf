// aerobull companion SCENARIO --dds: the companion computer's half of a two-process SITL (or of
// a flight): the vehicle's 250 Hz loop with odometry from PX4 and motor setpoints to PX4 over
// the DDS link (hw/include/aerobull/hw/dds/), the servos over their serial lines. Against
// `aerobull sitl SCENARIO --dds` (the PX4 stand-in), which prints the pty paths of its servo
// emulators for --tilt-port / --plate-port.
#include <atomic>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "interrupt.hpp"
#include "rig_errors.hpp"
#if defined(AEROBULL_WITH_HW) && defined(AEROBULL_WITH_DDS)
#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/transport.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sitl/companion_rig.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#endif

namespace aerobull::app {

#if defined(AEROBULL_WITH_HW) && defined(AEROBULL_WITH_DDS)
namespace {

/// The running rig, for SIGINT / SIGTERM: they end the loop after its cycle (the summary is
/// printed; PX4's offboard-loss failsafe takes over the vehicle).
std::atomic<scenarios::sitl::CompanionRig*> g_running_rig{nullptr};

void stopRunningRig() {
  if (auto* rig = g_running_rig.load()) rig->requestStop();
}

struct CompanionArgs {
  std::string scenario;
  bool dds = false;
  int domain_id = 0;
  std::string tilt_port;
  std::string plate_port;
  std::optional<double> duration_s;
  std::optional<double> plate_m;
  double rate_Hz = 250.0;
  bool hover = false;
  bool no_realtime = false;
};

int runCompanion(const Paths& paths, const CompanionArgs& args) {
  if (!args.dds) {
    std::cerr << "aerobull companion: --dds is required (the DDS link to PX4 is the only "
                 "transport built)\n";
    return kExitInvalidInput;
  }
  scenarios::Scenario scenario;
  try {
    scenario = scenarios::loadScenario(resolveScenarioPath(paths, args.scenario), paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  const double plate_max_m = scenario.controller.vehicle.plate_limit_m;
  if (args.plate_m && !(*args.plate_m >= 0.0 && *args.plate_m <= plate_max_m)) {
    std::cerr << "--plate-m: " << *args.plate_m << " is outside the plate's travel (allowed: 0 .. "
              << plate_max_m << " m)\n";
    return kExitInvalidInput;
  }
  scenarios::sitl::CompanionOptions options;
  options.domain_id = args.domain_id;
  options.rate_Hz = args.rate_Hz;
  options.reference.hover = args.hover;
  options.reference.plate_m = args.plate_m;
  options.realtime = !args.no_realtime;
  options.tilt_port = args.tilt_port;
  options.plate_port = args.plate_port;
  const double duration_s = args.duration_s.value_or(scenario.duration_s());
  std::printf(
      "aerobull companion: %s for %.1f s at %.0f Hz (%s), DDS domain %d, servos on %s "
      "(tilt) and %s (plate)\n",
      scenario.name.c_str(), duration_s, args.rate_Hz,
      args.hover ? "hover" : "the scenario's phases", args.domain_id, args.tilt_port.c_str(),
      args.plate_port.c_str());
  std::fflush(stdout);

  scenarios::sitl::CompanionResult result;
  try {
    scenarios::sitl::CompanionRig rig(scenario, options);
    g_running_rig.store(&rig);
    const InterruptHandlers interrupt_handlers(stopRunningRig);
    result = rig.run(duration_s);
    g_running_rig.store(nullptr);
  } catch (const std::exception&) {
    return reportRigFailure("aerobull companion");
  }
  std::printf("%s", result.summary().c_str());
  std::fflush(stdout);
  return result.loop.final_mode == hw::GuardMode::kDisarmed ? kExitUnstable : kExitOk;
}

}  // namespace

CommandRunner registerCompanionCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<CompanionArgs>();
  auto* cmd = app.add_subcommand(
      "companion",
      "the companion computer's loop against PX4 over DDS (uXRCE-DDS topics, px4_msgs v1.15): "
      "odometry in, ActuatorMotors + offboard handshake out, servos over serial; in SITL "
      "against `aerobull sitl SCENARIO --dds`");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  cmd->add_flag("--dds", args->dds, "talk to PX4 over the DDS link (required)");
  cmd->add_option("--domain-id", args->domain_id, "DDS domain id (default 0, PX4's)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--tilt-port", args->tilt_port, "serial device of the AX-12A tilt servo")
      ->required();
  cmd->add_option("--plate-port", args->plate_port, "serial device of the XL430 plate servo")
      ->required();
  cmd->add_option("--duration-s", args->duration_s,
                  "wall-clock length of the run [s] (default: the scenario's duration)")
      ->check(finiteIn(0.0, std::numeric_limits<double>::infinity(), "s", true));
  cmd->add_option("--plate-m", args->plate_m, "plate target for the whole run [m]");
  // at 1 Hz or faster a signal is seen within a second (the loop checks once per cycle)
  cmd->add_option("--rate-hz", args->rate_Hz, "loop rate [Hz] (default 250)")
      ->check(finiteIn(1.0, 1000.0, "Hz"));
  cmd->add_flag("--hover", args->hover, "hold the initial pose instead of flying the phases");
  cmd->add_flag("--no-realtime", args->no_realtime, "do not ask for SCHED_FIFO / mlockall");
  return [cmd, args, &paths] { return *cmd ? runCompanion(paths, *args) : -1; };
}

#else

CommandRunner registerCompanionCommand(CLI::App& app, const Paths& /*paths*/) {
  auto* cmd = app.add_subcommand(
      "companion", "the companion's loop over DDS (needs hw/ and its DDS link, not in this build)");
  cmd->allow_extras();
  return [cmd] {
    if (!*cmd) return -1;
    std::cerr << "aerobull companion: this build has no hw/ DDS link (libfastrtps-dev, "
                 "fastddsgen; scripts/setup installs them)\n";
    return kExitCouldNotRun;
  };
}

#endif

}  // namespace aerobull::app
