// The grid loader: product and list order, parameters applied to the base, seeds, and one
// clear line per problem for bad grids. No simulation.
#include "aerobull/scenarios/sweep/grid.hpp"

#include <gtest/gtest.h>

#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios::sweep {
namespace {

const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kScenarios = std::string(AEROBULL_SOURCE_DIR) + "/scenarios";
const std::string kData = std::string(AEROBULL_SOURCE_DIR) + "/test/scenarios/sweep/data";

Grid parse(const std::string& text) {
  return parseGrid(text, "g.yaml", kData, kScenarios, kModels);
}

/// The messages a bad grid gives (fails the test when it loads).
std::vector<std::string> errorsOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  ADD_FAILURE() << "grid loaded:\n" << text;
  return {};
}

TEST(Grid, ProductThenListInOrderWithParametersApplied) {
  const Grid g = loadGrid(kData + "/tiny_grid.yaml", kScenarios, kModels);
  ASSERT_EQ(g.points.size(), 5u);
  EXPECT_EQ(g.columns, (std::vector<std::string>{"delta_p_m", "l_m", "ee_friction", "seed"}));
  EXPECT_EQ(g.measure_phase, "measure");  // default: the last phase
  // the first parameter varies slowest
  const double dp[] = {0.4, 0.4, 0.8, 0.8, 0.6}, l[] = {0.0, 0.1, 0.0, 0.1, 0.0};
  for (std::size_t i = 0; i < 5; ++i) {
    const SweepPoint& p = g.points[i];
    EXPECT_EQ(p.index, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(p.delta_p_m, dp[i]);
    EXPECT_DOUBLE_EQ(p.l_m, l[i]);
    // delta_p goes to the pushes after the first (the contact keeps the base's 0.3 m) ...
    EXPECT_DOUBLE_EQ(*p.scenario.phases[1].delta_p_m, 0.3);
    EXPECT_DOUBLE_EQ(*p.scenario.phases[2].delta_p_m, dp[i]);
    // ... and l to the initial plate and every phase
    EXPECT_DOUBLE_EQ(p.scenario.initial.plate_m, l[i]);
    for (const Phase& ph : p.scenario.phases) EXPECT_DOUBLE_EQ(ph.plate_m, l[i]);
  }
  EXPECT_FALSE(g.points[0].scenario.plant.model.ee_friction.has_value());
  EXPECT_DOUBLE_EQ(*g.points[4].scenario.plant.model.ee_friction, 0.5);
  // seeds: from the grid seed and the index, unless the point gives one
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(g.points[static_cast<std::size_t>(i)].seed, pointSeed(11, i));
    EXPECT_EQ(g.points[static_cast<std::size_t>(i)].scenario.seed, pointSeed(11, i));
  }
  EXPECT_EQ(g.points[4].seed, 7u);
}

TEST(Grid, PointSeedsDifferByIndexAndGridSeed) {
  EXPECT_EQ(pointSeed(1, 3), pointSeed(1, 3));
  EXPECT_NE(pointSeed(1, 3), pointSeed(1, 4));
  EXPECT_NE(pointSeed(1, 3), pointSeed(2, 3));
  EXPECT_NE(pointSeed(0, 0), 0u);
}

TEST(Grid, RangesIncludeTheEndAndReadCleanly) {
  const Grid g = parse(
      "name: r\nbase: tiny_base.yaml\nparameters:\n"
      "  delta_p_m: {from: 0.2, to: 1.4, step: 0.1}\n");
  ASSERT_EQ(g.points.size(), 13u);
  EXPECT_EQ(g.points[1].values[0].text, "0.3");  // 0.2 + 0.1 without the 4e-17
  EXPECT_DOUBLE_EQ(g.points[12].delta_p_m, 1.4);
}

TEST(Grid, GainsAndVectorsAreApplied) {
  const Grid g = parse(
      "name: k\nbase: tiny_base.yaml\nparameters:\n  K_x_N_m: [30]\n"
      "  KR_Nm: [[4, 4, 2], [6, 6, 3]]\n");
  ASSERT_EQ(g.points.size(), 2u);
  const auto& gains = g.points[1].scenario.controller.gains;
  EXPECT_DOUBLE_EQ(gains.K_N_m.x(), 30.0);
  EXPECT_DOUBLE_EQ(gains.K_N_m.z(), controller::ControlGains{}.K_N_m.z());  // others kept
  EXPECT_DOUBLE_EQ(gains.KR_Nm.z(), 3.0);
}

TEST(Grid, FidelityOptionsSetThePlantKeyOfTheSameName) {
  const Grid g = parse(
      "name: f\nbase: tiny_base.yaml\nparameters:\n  tilt_resolution_deg: [0.1]\n"
      "  ee_tip_height_m: [0.05]\n");
  ASSERT_EQ(g.points.size(), 1u);
  const PlantOverrides& plant = g.points[0].scenario.plant;
  EXPECT_EQ(plant.tilt_resolution_deg, std::optional<double>(0.1));
  EXPECT_EQ(plant.ee_tip_height_m, std::optional<double>(0.05));
  // and the scenario's range applies: the AX-12A resolves no finer than 300 deg / 1024
  const auto e =
      errorsOf("name: f\nbase: tiny_base.yaml\nparameters:\n  tilt_resolution_deg: [0.5]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("tilt_resolution_deg"), std::string::npos) << e[0];
}

TEST(Grid, UnknownParameterIsOneLineWithTheAllowedNames) {
  const auto e = errorsOf("name: b\nbase: tiny_base.yaml\nparameters:\n  wind_m_s: [1]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(
      e[0].rfind("g.yaml:4: parameters.wind_m_s: unknown parameter (allowed: delta_p_m, l_m", 0),
      0u)
      << e[0];
}

TEST(Grid, EmptyRangeAndEmptyListAreRejected) {
  auto e = errorsOf(
      "name: b\nbase: tiny_base.yaml\nparameters:\n"
      "  l_m: {from: 0.1, to: 0.0, step: 0.02}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:4: parameters.l_m: empty range"), std::string::npos) << e[0];
  e = errorsOf("name: b\nbase: tiny_base.yaml\nparameters:\n  l_m: []\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:4: parameters.l_m: empty list"), std::string::npos) << e[0];
  e = errorsOf("name: b\nbase: tiny_base.yaml\nparameters:\n  l_m: {from: 0, to: 1, step: 0}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("parameters.l_m.step: 0 is not positive"), std::string::npos) << e[0];
}

TEST(Grid, OutOfRangeValuesUseTheScenarioRangesAtTheGridLine) {
  // the scenario loader's range for ee_friction, reported at the grid's line and field
  auto e = errorsOf("name: b\nbase: tiny_base.yaml\nparameters:\n  ee_friction: [1.0, 5]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "g.yaml:4: parameters.ee_friction[1]: 5 is out of range (allowed: [0, 3])");
  // l beyond the plate limit, in an explicit point
  e = errorsOf("name: b\nbase: tiny_base.yaml\npoints:\n  - {l_m: 0.3}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "g.yaml:4: points[0].l_m: 0.3 is out of range (allowed: [0, 0.18])");
}

TEST(Grid, StructuralMistakesAreNamed) {
  auto e = errorsOf("name: b\nbase: tiny_base.yaml\nmeasure_phase: hold\npoints: [{l_m: 0}]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:3: measure_phase: no such phase"), std::string::npos) << e[0];
  e = errorsOf("name: b\nbase: nowhere.yaml\npoints: [{l_m: 0}]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:2: base: no such scenario: nowhere.yaml"), std::string::npos);
  e = errorsOf("name: b\nbase: tiny_base.yaml\nrepeat: 3\npoints: [{l_m: 0}]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:3: repeat: unknown key"), std::string::npos) << e[0];
  e = errorsOf("name: b\nbase: tiny_base.yaml\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("the grid has no points"), std::string::npos) << e[0];
}

TEST(Grid, StabilityRequestDefaultsToTheMeasurePhaseAndIsChecked) {
  const std::string head = "name: s\nbase: tiny_base.yaml\npoints: [{l_m: 0}]\n";
  EXPECT_FALSE(parse(head).stability.has_value());  // off unless asked: it is slow
  const Grid g = parse(head + "stability: {modes: 2}\n");
  ASSERT_TRUE(g.stability.has_value());
  EXPECT_EQ(g.stability->phase, "measure");
  EXPECT_EQ(g.stability->modes, 2);
  EXPECT_EQ(parse(head + "stability: {phase: contact}\n").stability->modes, 1);
  auto e = errorsOf(head + "stability: {phase: hold}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:4: stability.phase: no such phase"), std::string::npos) << e[0];
  e = errorsOf(head + "stability: {modes: 11}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "g.yaml:4: stability.modes: not a whole number in range (allowed: 1 .. 10)");
  e = errorsOf(head + "stability: {mode: 1}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:4: stability.mode: unknown key"), std::string::npos) << e[0];
}

TEST(Grid, MoreThanTenThousandPointsAreRefusedBeforeAnyIsChecked) {
  // 200 x 100 values: the second axis takes the product over the limit
  auto e = errorsOf(
      "name: b\nbase: tiny_base.yaml\nparameters:\n"
      "  delta_p_m: {from: 0.2, to: 1.4, count: 200}\n"
      "  l_m: {from: 0, to: 0.1, count: 100}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0],
            "g.yaml:5: parameters.l_m: 100 values make the product over 10000 points (allowed: "
            "at most 10000 points)");
  std::string list = "name: b\nbase: tiny_base.yaml\nparameters: {l_m: [0, 0.1]}\npoints:\n";
  for (int i = 0; i < 9999; ++i) list += "  - {seed: 1}\n";
  e = errorsOf(list);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0],
            "g.yaml:5: points: 9999 points and 2 of parameters (allowed: at most 10000 points)");
}

TEST(Grid, ABaseNameTheSystemRefusesIsNoSuchScenario) {
  const auto e = errorsOf("name: b\nbase: " + std::string(300, 'x') + "\npoints: [{l_m: 0}]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("g.yaml:2: base: no such scenario: xxx"), std::string::npos) << e[0];
}

TEST(Grid, ADirectorySaysItIsADirectory) {
  try {
    loadGrid(kData, kScenarios, kModels);
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0],
              kData + ":0: (file): is a directory, not a grid file (allowed: a YAML file)");
  }
}

}  // namespace
}  // namespace aerobull::scenarios::sweep
