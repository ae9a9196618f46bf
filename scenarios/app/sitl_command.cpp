// aerobull sitl SCENARIO: the vehicle's 250 Hz loop (hw/) in wall-clock time against the MuJoCo
// plant, motors through the PX4 normalisation, servos through the Dynamixel codecs over
// pseudo-terminals to the emulators. Prints the flight and the loop timing statistics.
// With --dds: the PX4 stand-in of a two-process SITL instead (px4_standin.hpp): the plant and the
// emulators behind PX4's DDS topics, the loop left to `aerobull companion SCENARIO --dds`.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "interrupt.hpp"
#include "rig_errors.hpp"
#ifdef AEROBULL_WITH_HW
#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/transport.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sitl/sitl_rig.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#endif
#if defined(AEROBULL_WITH_HW) && defined(AEROBULL_WITH_DDS)
#include "aerobull/scenarios/sitl/px4_standin.hpp"
#endif

namespace aerobull::app {

#ifdef AEROBULL_WITH_HW
namespace {

/// The one line of an interrupted SITL run. It writes no files; the summary of the cycles run
/// until then is on stdout.
int reportInterruptedSitl(const char* command, double loop_s, double duration_s) {
  std::fprintf(stderr, "%s: interrupted (%s) after %.1f s of %.1f s; nothing written\n", command,
               interruptName(), loop_s, duration_s);
  return interruptExitCode();
}

/// Relative slack when checking that the control period is a whole number of physics steps
/// (the plant uses the same).
constexpr double kWholeStepsRelTol = 1e-9;

struct SitlArgs {
  std::string scenario;
  std::optional<double> duration_s;
  std::optional<double> plate_m;
  double rate_Hz = 250.0;
  bool hover = false;
  bool no_realtime = false;
  bool dds = false;
  int domain_id = 0;
};

/// One line per problem on stderr; true when the arguments fit the scenario and its model.
bool validate(const SitlArgs& args, const scenarios::Scenario& scenario) {
  bool ok = true;
  const double plate_max_m = scenario.controller.vehicle.plate_limit_m;
  if (args.plate_m && !(*args.plate_m >= 0.0 && *args.plate_m <= plate_max_m)) {
    std::cerr << "--plate-m: " << *args.plate_m << " is outside the plate's travel (allowed: 0 .. "
              << plate_max_m << " m)\n";
    ok = false;
  }
  const sim::ModelPtr model = sim::loadModel(scenario.scene_path);
  const double steps = 1.0 / (args.rate_Hz * model->opt.timestep);
  if (std::round(steps) < 1.0 || std::fabs(steps - std::round(steps)) > kWholeStepsRelTol * steps) {
    std::cerr << "--rate-hz: " << args.rate_Hz
              << " Hz is not a whole number of the model's physics steps of "
              << model->opt.timestep * 1e3 << " ms (allowed: e.g. 250, 200, 125, 100)\n";
    ok = false;
  }
  return ok;
}

#ifdef AEROBULL_WITH_DDS
/// The running stand-in, for SIGINT / SIGTERM: they end its loop after the current cycle.
std::atomic<scenarios::sitl::Px4StandIn*> g_running_stand_in{nullptr};

void stopRunningStandIn() {
  if (auto* stand_in = g_running_stand_in.load()) stand_in->requestStop();
}

/// The PX4 stand-in: prints the servo ptys and the companion's command line, then serves the
/// DDS topics for the duration.
int runStandIn(const SitlArgs& args, const scenarios::Scenario& scenario,
               const std::string& scenario_arg) {
  if (args.hover || args.plate_m) {
    std::cerr << "aerobull sitl --dds: --hover and --plate-m belong to the companion (the "
                 "references are its loop's)\n";
    return kExitInvalidInput;
  }
  scenarios::sitl::StandInParams params;
  params.domain_id = args.domain_id;
  params.rate_Hz = args.rate_Hz;
  params.realtime = !args.no_realtime;
  const double duration_s = args.duration_s.value_or(scenario.duration_s());
  try {
    scenarios::sitl::Px4StandIn stand_in(scenario, params);
    std::printf(
        "aerobull sitl --dds: PX4 stand-in for %s, %.1f s wall-clock at %.0f Hz, DDS "
        "domain %d, offboard-loss failsafe after %.1f s\n",
        scenario.name.c_str(), duration_s, args.rate_Hz, args.domain_id,
        params.offboard_loss_timeout_s);
    std::printf("aerobull sitl --dds: tilt-port %s\n", stand_in.tiltPort().c_str());
    std::printf("aerobull sitl --dds: plate-port %s\n", stand_in.platePort().c_str());
    std::printf(
        "aerobull sitl --dds: companion: aerobull companion %s --dds --domain-id %d "
        "--tilt-port %s --plate-port %s\n",
        scenario_arg.c_str(), args.domain_id, stand_in.tiltPort().c_str(),
        stand_in.platePort().c_str());
    std::fflush(stdout);
    g_running_stand_in.store(&stand_in);
    scenarios::sitl::StandInResult result;
    {
      const InterruptHandlers interrupt_handlers(stopRunningStandIn);
      result = stand_in.run(duration_s);
    }
    g_running_stand_in.store(nullptr);
    std::printf("%s", result.summary().c_str());
    std::fflush(stdout);
    if (interrupted()) {
      return reportInterruptedSitl("aerobull sitl --dds",
                                   static_cast<double>(result.cycles) / args.rate_Hz, duration_s);
    }
    return result.simulation_error.empty() ? kExitOk : kExitUnstable;
  } catch (const std::exception& e) {
    std::cerr << "aerobull sitl --dds: " << sim::oneLine(e.what()) << "\n";
    return kExitCouldNotRun;
  }
}
#endif

int runSitl(const Paths& paths, const SitlArgs& args) {
  scenarios::Scenario scenario;
  try {
    scenario = scenarios::loadScenario(resolveScenarioPath(paths, args.scenario), paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  try {
    if (!validate(args, scenario)) return kExitInvalidInput;
  } catch (const sim::SimulationError& e) {
    std::cerr << "aerobull sitl: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  if (args.dds) {
#ifdef AEROBULL_WITH_DDS
    return runStandIn(args, scenario, args.scenario);
#else
    std::cerr << "aerobull sitl --dds: this build has no hw/ DDS link (libfastrtps-dev, "
                 "fastddsgen; scripts/setup installs them)\n";
    return kExitCouldNotRun;
#endif
  }

  scenarios::sitl::SitlOptions options;
  options.rate_Hz = args.rate_Hz;
  options.reference.hover = args.hover;
  options.reference.plate_m = args.plate_m;
  options.realtime = !args.no_realtime;
  const double duration_s = args.duration_s.value_or(scenario.duration_s());
  std::printf("aerobull sitl: %s for %.1f s wall-clock at %.0f Hz (%s)\n", scenario.name.c_str(),
              duration_s, args.rate_Hz, args.hover ? "hover" : "the scenario's phases");
  std::fflush(stdout);

  // SIGINT / SIGTERM end the loop after the cycle that sees them
  options.on_cycle = [](const hw::CycleRecord&, scenarios::sitl::SitlRig& rig) {
    if (interrupted()) rig.loop().requestStop();
  };
  const InterruptHandlers interrupt_handlers;
  scenarios::sitl::SitlResult result;
  try {
    scenarios::sitl::SitlRig rig(scenario, options);
    result = rig.run(duration_s);
  } catch (const std::exception&) {
    if (!interrupted()) return reportRigFailure("aerobull sitl");
    return reportInterruptedSitl("aerobull sitl", 0.0, duration_s);
  }
  std::printf("%s", result.summary().c_str());
  std::fflush(stdout);
  if (interrupted()) {
    return reportInterruptedSitl("aerobull sitl", result.loop.duration_s, duration_s);
  }
  return result.ok() ? kExitOk : kExitUnstable;
}

}  // namespace

CommandRunner registerSitlCommand(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<SitlArgs>();
  auto* cmd = app.add_subcommand(
      "sitl",
      "fly a scenario in wall-clock time through the vehicle's real-time loop: motors via the "
      "PX4 normalisation, servos via Dynamixel over pseudo-terminals to emulated AX-12A and "
      "XL430; prints loop timing statistics");
  cmd->add_option("scenario", args->scenario, "scenario file or shipped name")->required();
  cmd->add_option("--duration-s", args->duration_s,
                  "wall-clock length of the run [s] (default: the scenario's duration)")
      ->check(finiteIn(0.0, std::numeric_limits<double>::infinity(), "s", true));
  cmd->add_option("--plate-m", args->plate_m,
                  "plate target for the whole run [m] (default: the phases'); the lead screw "
                  "moves about 1 mm/s");
  // at 1 Hz or faster a signal is seen within a second (the loop checks once per cycle)
  cmd->add_option("--rate-hz", args->rate_Hz, "loop rate [Hz] (default 250, the paper's)")
      ->check(finiteIn(1.0, 1000.0, "Hz"));
  cmd->add_flag("--hover", args->hover, "hold the initial pose instead of flying the phases");
  cmd->add_flag("--no-realtime", args->no_realtime,
                "do not ask for SCHED_FIFO / mlockall (normal priority)");
  auto* dds =
      cmd->add_flag("--dds", args->dds,
                    "be the PX4 stand-in of a two-process SITL: plant, servo emulators (their ptys "
                    "printed) and PX4's DDS topics; the loop runs in `aerobull companion --dds`");
  cmd->add_option("--domain-id", args->domain_id, "DDS domain id with --dds (default 0, PX4's)")
      ->check(CLI::Range(0, 232))
      ->needs(dds);
  return [cmd, args, &paths] { return *cmd ? runSitl(paths, *args) : -1; };
}

#else

CommandRunner registerSitlCommand(CLI::App& app, const Paths& /*paths*/) {
  // without hw/ the command exists only to say so
  auto* cmd = app.add_subcommand("sitl", "software in the loop (needs hw/, not in this build)");
  cmd->allow_extras();
  return [cmd] {
    if (!*cmd) return -1;
    std::cerr << "aerobull sitl: this build has no hw/ module (AEROBULL_MODULES)\n";
    return kExitCouldNotRun;
  };
}

#endif

}  // namespace aerobull::app
