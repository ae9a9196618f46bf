// The calibration file loader: a valid file loads; each class of problem gives exactly one
// `file:line: field: what (allowed: ...)` line.
#include <gtest/gtest.h>

#include <string>

#include "aerobull/scenarios/calibration/calibration.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios::calibration {
namespace {

const std::string kSource = AEROBULL_SOURCE_DIR;

Calibration parse(const std::string& text) {
  return parseCalibration(text, "calib.yaml", kSource + "/test/scenarios/data",
                          kSource + "/scenarios", kSource + "/models");
}

// line 1..: keep the line numbers below in step with this text
const std::string kValid =
    "name: fit\n"                                                                        // 1
    "seed: 3\n"                                                                          // 2
    "optimizer: {algorithm: sbplx, max_evals: 12, rel_tol: 1e-4}\n"                      // 3
    "parameters:\n"                                                                      // 4
    "  - {name: K_x_N_m, initial: 30, min: 10, max: 40, source: paper}\n"                // 5
    "scenarios:\n"                                                                       // 6
    "  - short_push.yaml\n"                                                              // 7
    "targets:\n"                                                                         // 8
    "  - {scenario: short_push.yaml, phase: push, metric: force_mean_N, value: 13.2}\n"  // 9
    "  - {phases: [push, push], metric: force_std_N, trend: increasing, scale: 0.1}\n";  // 10

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// the one message a broken file gives
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.messages().size(), 1u) << e.what();
    return e.messages().front();
  }
  ADD_FAILURE() << "loaded";
  return "";
}

TEST(CalibrationLoader, ValidFileLoads) {
  // the trend of kValid has one delta_p: use a single value target here
  const Calibration c =
      parse(replaced(kValid,
                     "  - {phases: [push, push], metric: force_std_N, trend: increasing, "
                     "scale: 0.1}\n",
                     ""));
  EXPECT_EQ(c.name, "fit");
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.optimizer.algorithm, Algorithm::kSbplx);
  EXPECT_EQ(c.optimizer.max_evals, 12);
  EXPECT_DOUBLE_EQ(c.optimizer.rel_tol, 1e-4);
  ASSERT_EQ(c.parameters.size(), 1u);
  EXPECT_EQ(c.parameters[0].name, "K_x_N_m");
  EXPECT_DOUBLE_EQ(c.parameters[0].initial, 30.0);
  EXPECT_EQ(c.parameters[0].source, "paper");
  ASSERT_EQ(c.scenarios.size(), 1u);
  EXPECT_EQ(c.scenarios[0].base.name, "short_push");
  ASSERT_EQ(c.targets.size(), 1u);
  EXPECT_EQ(c.targets[0].line, 9);
  EXPECT_DOUBLE_EQ(c.targets[0].value, 13.2);
}

TEST(CalibrationLoader, TheShippedCase1FileLoads) {
  const Calibration c = loadCalibration(kSource + "/scenarios/calibration/case1.yaml",
                                        kSource + "/scenarios", kSource + "/models");
  EXPECT_EQ(c.scenarios.size(), 1u) << "calibrate on Case 1 only";
  EXPECT_EQ(c.scenarios[0].base.name, "case1");
  EXPECT_GE(c.targets.size(), 6u);
}

TEST(CalibrationLoader, TheShippedFidelityFitsLoadAndUseCase1Only) {
  for (const char* file : {"case1_fidelity_fit.yaml", "case1_fidelity_attitude_fit.yaml",
                           "case1_fidelity_thrust_fit.yaml"}) {
    const Calibration c = loadCalibration(kSource + "/scenarios/calibration/" + file,
                                          kSource + "/scenarios", kSource + "/models");
    ASSERT_EQ(c.scenarios.size(), 1u) << file << ": calibrate on Case 1 only";
    EXPECT_EQ(c.scenarios[0].base.name, "case1_fidelity") << file;
  }
}

TEST(CalibrationLoader, ScalarParametersAreTheSweepsScalarNames) {
  const Calibration c = parse(replaced(kValid,
                                       "  - {phases: [push, push], metric: force_std_N, "
                                       "trend: increasing, scale: 0.1}\n",
                                       ""));
  const std::vector<std::string> names =
      scalarParameterNames(c.scenarios[0].base, kSource + "/scenarios", kSource + "/models");
  const std::vector<std::string> expected = {"delta_p_m",
                                             "l_m",
                                             "ee_friction",
                                             "ee_stiffness_N_m",
                                             "ee_damping_N_s_m",
                                             "ee_tip_height_m",
                                             "hinge_height_m",
                                             "back_thrust_offset_m",
                                             "tilt_backlash_deg",
                                             "tilt_compliance_margin_deg",
                                             "tilt_stiffness_Nm_per_rad",
                                             "tilt_resolution_deg",
                                             "mocap_rate_Hz",
                                             "velocity_cutoff_Hz",
                                             "rotor_hover_speed_ratio",
                                             "ee_static_friction",
                                             "ee_kinetic_friction",
                                             "coaxial_lower_thrust_ratio",
                                             "plate_inflow_loss",
                                             "plate_width_m",
                                             "battery_resistance_Ohm",
                                             "battery_voltage_V",
                                             "K_x_N_m",
                                             "D_x_N_s_m",
                                             "wall_inclination_deg"};
  EXPECT_EQ(names, expected) << "vectors and the seed are not calibratable";
}

TEST(CalibrationLoader, EachProblemIsOneLine) {
  struct Case {
    const char* what;
    std::string text;
    std::string message;  // expected prefix
  };
  const std::string trend =
      "  - {phases: [push, push], metric: force_std_N, trend: increasing, "
      "scale: 0.1}\n";
  const std::string base = replaced(kValid, trend, "");
  const Case cases[] = {
      {"unknown key", replaced(base, "seed: 3\n", "seed: 3\ncolour: red\n"),
       "calib.yaml:3: colour: unknown key (allowed: name, description, seed, optimizer, "
       "parameters, scenarios, targets)"},
      {"wrong type", replaced(base, "max_evals: 12", "max_evals: many"),
       "calib.yaml:3: optimizer.max_evals: not a whole number in range (allowed: 1 .. 100000)"},
      {"unknown algorithm", replaced(base, "sbplx", "newton"),
       "calib.yaml:3: optimizer.algorithm: unknown algorithm 'newton' (allowed: bobyqa, sbplx)"},
      {"bound outside the parameter's range", replaced(base, "max: 40", "max: 2e6"),
       "calib.yaml:5: parameters[0].max: "},
      {"not a scalar parameter", replaced(base, "name: K_x_N_m", "name: K_N_m"),
       "calib.yaml:5: parameters[0].name: not a scalar sweep parameter: K_N_m (allowed: "
       "delta_p_m, l_m, ee_friction, ee_stiffness_N_m, ee_damping_N_s_m, ee_tip_height_m, "
       "hinge_height_m, back_thrust_offset_m, tilt_backlash_deg, tilt_compliance_margin_deg, "
       "tilt_stiffness_Nm_per_rad, tilt_resolution_deg, mocap_rate_Hz, velocity_cutoff_Hz, "
       "rotor_hover_speed_ratio, ee_static_friction, ee_kinetic_friction, "
       "coaxial_lower_thrust_ratio, plate_inflow_loss, plate_width_m, battery_resistance_Ohm, "
       "battery_voltage_V, K_x_N_m, D_x_N_s_m, wall_inclination_deg)"},
      {"empty bounds", replaced(base, "min: 10", "min: 50"),
       "calib.yaml:5: parameters[0].max: empty bounds: max 40 is not above min 50 (allowed: "
       "min < max)"},
      {"initial outside the bounds", replaced(base, "initial: 30", "initial: 45"),
       "calib.yaml:5: parameters[0].initial: 45 is outside the bounds (allowed: 10 .. 40)"},
      {"empty targets",
       replaced(base,
                "targets:\n  - {scenario: short_push.yaml, phase: push, metric: force_mean_N, "
                "value: 13.2}\n",
                "targets: []\n"),
       "calib.yaml:8: targets: must be a non-empty list (allowed: "},
      {"unknown metric", replaced(base, "metric: force_mean_N", "metric: force_N"),
       "calib.yaml:9: targets[0].metric: unknown metric force_N (allowed: force_mean_N, "},
      {"unknown phase", replaced(base, "phase: push", "phase: pull"),
       "calib.yaml:9: targets[0].phase: no such phase in short_push.yaml: pull (allowed: hover, "
       "push)"},
      {"unknown scenario", replaced(base, "scenario: short_push.yaml", "scenario: case9"),
       "calib.yaml:9: targets[0].scenario: not in scenarios: case9 (allowed: short_push.yaml)"},
      {"trend without a slope", kValid,
       "calib.yaml:10: targets[1].phases: every phase has the same delta_p: no slope"},
      {"trend over a waypoint phase", replaced(kValid, "[push, push]", "[hover, push]"),
       "calib.yaml:10: targets[1].phases[0]: hover is a waypoint phase (no delta_p) (allowed: "
       "push phases)"},
      {"missing scenario file", replaced(base, "  - short_push.yaml\n", "  - nowhere.yaml\n"),
       "calib.yaml:7: scenarios[0]: no such scenario: nowhere.yaml (allowed: "},
      {"negative scale", replaced(base, "value: 13.2}", "value: 13.2, scale: -1}"),
       "calib.yaml:9: targets[0].scale: -1 is not positive (allowed: > 0)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string m = errorOf(c.text);
    EXPECT_EQ(m.rfind(c.message, 0), 0u) << m;
  }
}

TEST(CalibrationLoader, ABoundOutsideTheRangeNamesTheAllowedRange) {
  const std::string m = errorOf(replaced(
      replaced(replaced(kValid,
                        "  - {phases: [push, push], metric: force_std_N, trend: "
                        "increasing, scale: 0.1}\n",
                        ""),
               "K_x_N_m, initial: 30, min: 10, max: 40", "ee_stiffness_N_m, min: 500, max: 2e6"),
      "value: 13.2", "value: 13.2"));
  EXPECT_NE(m.find("calib.yaml:5: parameters[0].max: "), std::string::npos) << m;
  EXPECT_NE(m.find("out of range (allowed: "), std::string::npos) << m;
  EXPECT_NE(m.find("short_push.yaml"), std::string::npos) << "names the scenario: " << m;
}

}  // namespace
}  // namespace aerobull::scenarios::calibration
