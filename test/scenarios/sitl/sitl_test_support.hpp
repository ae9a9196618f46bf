// What the SITL tests share: the scenario they fly, the budgets and where they come from.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../common/tolerances.hpp"
#include "aerobull/hw/xl430.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sitl/sitl_rig.hpp"

namespace aerobull::scenarios::sitl::test {

/// Case 1's vehicle and scene with the ideal plant (estimator noise and latency, motor lag on;
/// no fidelity option: the budgets below are the ideal plant's), hovering at its initial pose.
/// Models from AEROBULL_MODELS when set, as for the `aerobull` command.
inline Scenario hoverScenario() {
  const std::string source = AEROBULL_SOURCE_DIR;
  const char* models = std::getenv("AEROBULL_MODELS");
  Scenario s = loadScenario(source + "/scenarios/case1.yaml", models ? models : source + "/models");
  s.plant = PlantOverrides{};
  s.plant_base_path.clear();
  return s;
}

/// Case 1's phases up to and with its first contact phase (approach, standoff, contact at
/// delta_p = 0.6 m, l = 0) on the same plant as hoverScenario(): what the SITL push tests fly.
inline Scenario firstContactScenario() {
  Scenario s = hoverScenario();
  std::size_t contact = 0;
  while (contact < s.phases.size() && s.phases[contact].name != "contact") ++contact;
  s.phases.resize(std::min(contact + 1, s.phases.size()));
  return s;
}

/// The runner's push on a scenario (the in-process result the SITL pushes are held to): the
/// settled force of its last phase [N] and the estimated O_B it hung the push setpoints on
/// [m] (the estimate when the plant's contact force first exceeded the latch force).
struct RunnerPush {
  double settled_force_N = 0.0;
  Eigen::Vector3d latched_p_WB_W = Eigen::Vector3d::Zero();
  bool ok = false;
  std::string failure;
};

inline RunnerPush runnerPush(const Scenario& scenario) {
  RunnerPush push;
  bool latched = false;
  RunOptions options;
  options.observer = [&](const sim::Plant& plant, const Sample& sample, const std::string&) {
    if (!latched && sample.force_N > options.failure.contact_latch_N) {
      push.latched_p_WB_W = plant.state().p_WB_W;
      latched = true;
    }
  };
  const RunResult result = runScenario(scenario, options);
  push.ok = result.record.failure == Failure::kNone && latched;
  push.failure = result.record.failure_detail;
  push.settled_force_N = result.record.phases.back().force_mean_N;
  return push;
}

/// The plate target of the SITL hover test [m].
inline constexpr double kPlateTarget_m = 0.1;

/// Hover budgets: the pure simulation's (common/tolerances.hpp: 1 cm, and 2 deg as while the
/// plate moves, since the SITL hover commands the plate to kPlateTarget_m).
using aerobull::test::kHoverPositionBudget_m;
inline constexpr double kHoverAttitudeBudget_deg = aerobull::test::kPlateShiftAttitudeBudget_deg;

/// Plate speed of the emulated XL430 on the M6 lead screw [m/s]: no-load speed (e-manual,
/// 12 V) x 1 mm per turn (hw::PlateServoMapParams).
inline double plateSpeed_m_s(const hw::PlateServoMapParams& map) {
  constexpr double kSecondsPerMinute = 60.0;
  return hw::xl430::kTopSpeed_rpm / kSecondsPerMinute * map.lead_m_per_turn;
}

/// Emulated servo motion measured in wall-clock time [s]: the emulator's motion is exact; the
/// slack is when it is observed, a cycle at the start (the first goal lands in cycle 0) and at
/// the end, and a stall of the shared host at the wrong moment (the longest seen on the 2-core
/// test machine was ~0.1 s). The plant's own servo models are off in SITL, so a plate that
/// followed the goal instead of the emulator would be ~0.1 m off, far outside this slack.
inline constexpr double kWallClockSlack_s = 0.15;

/// Mean loop period within 10 % of nominal: as test/hw, the share of skipped deadlines a
/// loaded 2-core machine may cause.
using aerobull::hw::test::kMeanPeriodRelTol;

/// The plant's joint follows the emulator's shaft through the MJCF's stiff PD within this [m]:
/// the plate moves ~4 um per cycle, the PD's lag is a fraction of that.
inline constexpr double kJointFollowsShaft_m = 1e-4;

/// Events and faults go to the test's output, not stderr.
inline SitlOptions quietOptions() {
  SitlOptions options;
  options.log = [](const SitlEvent& event) {
    std::printf("  event [cycle %llu] %s\n", static_cast<unsigned long long>(event.cycle),
                event.text.c_str());
  };
  return options;
}

}  // namespace aerobull::scenarios::sitl::test
