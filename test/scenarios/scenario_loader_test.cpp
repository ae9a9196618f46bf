// Scenario validation: every bad field is one line "file:line: field: what (allowed: ...)".
#include "aerobull/scenarios/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace aerobull::scenarios {
namespace {

const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kScenarios = std::string(AEROBULL_SOURCE_DIR) + "/scenarios";

const char* kValid = R"(name: t
scene: scenes/pushing.xml
phases:
  - {name: hover, duration_s: 2, settle_s: 1, waypoint_m: [0, 0, 1]}
  - {name: push, duration_s: 3, delta_p_m: 0.6, plate_m: 0.1}
)";

std::vector<std::string> errorsOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "s.yaml", kScenarios, kModels);
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  return {};
}

// replaces the first occurrence of `from` in kValid
std::string variant(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

void expectOneError(const std::string& yaml, const std::string& line_and_field,
                    const std::string& words) {
  const auto errors = errorsOf(yaml);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? "no error" : errors[0]);
  EXPECT_EQ(errors[0].rfind("s.yaml:" + line_and_field, 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find(words), std::string::npos) << errors[0];
  EXPECT_TRUE(std::regex_search(errors[0], std::regex(R"(^s\.yaml:\d+: \S+: )"))) << errors[0];
}

TEST(ScenarioLoader, ValidFileLoadsWithUnitsConverted) {
  const Scenario s = parseScenario(kValid, "s.yaml", kScenarios, kModels);
  ASSERT_EQ(s.phases.size(), 2u);
  EXPECT_TRUE(s.phases[1].isPush());
  EXPECT_DOUBLE_EQ(*s.phases[1].delta_p_m, 0.6);
  EXPECT_DOUBLE_EQ(s.phases[1].plate_m, 0.1);
  EXPECT_DOUBLE_EQ(s.duration_s(), 5.0);
  EXPECT_FALSE(s.scene_path.empty());
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* f : {"case1.yaml", "case2.yaml", "case2_direct.yaml"}) {
    EXPECT_NO_THROW(loadScenario(kScenarios + "/" + f, kModels)) << f;
  }
  const Scenario c1 = loadScenario(kScenarios + "/case1.yaml", kModels);
  EXPECT_EQ(c1.paper_points.size(), 5u);  // contact, plate_forward, 0.8, 1.0, 1.2 m
}

TEST(ScenarioLoader, UnknownKey) {
  expectOneError(variant("settle_s: 1,", "settle_s: 1, colour: red,"), "4: phases[0].colour",
                 "unknown key");
}
TEST(ScenarioLoader, WrongType) {
  expectOneError(variant("duration_s: 3", "duration_s: three"), "5: phases[1].duration_s",
                 "not a number");
}
TEST(ScenarioLoader, MissingField) {
  expectOneError(variant("name: hover, ", ""), "4: phases[0].name", "missing");
}
TEST(ScenarioLoader, NegativeDuration) {
  expectOneError(variant("duration_s: 2", "duration_s: -2"), "4: phases[0].duration_s",
                 "out of range");
}
TEST(ScenarioLoader, NanAndInf) {
  expectOneError(variant("delta_p_m: 0.6", "delta_p_m: .nan"), "5: phases[1].delta_p_m", "finite");
  expectOneError(variant("delta_p_m: 0.6", "delta_p_m: .inf"), "5: phases[1].delta_p_m", "finite");
}
TEST(ScenarioLoader, PlateBeyondItsLimitNamesTheRange) {
  expectOneError(variant("plate_m: 0.1", "plate_m: 0.3"), "5: phases[1].plate_m",
                 "allowed: [0, 0.18]");
}
TEST(ScenarioLoader, PitchBeyondRange) {
  expectOneError(variant("plate_m: 0.1", "plate_m: 0.1, pitch_deg: 95"), "5: phases[1].pitch_deg",
                 "out of range");
}
TEST(ScenarioLoader, SetpointMustBeExactlyOne) {
  expectOneError(variant("delta_p_m: 0.6, ", ""), "5: phases[1]", "has no setpoint");
}
TEST(ScenarioLoader, SettleNotShorterThanDuration) {
  expectOneError(variant("settle_s: 1", "settle_s: 2"), "4: phases[0].settle_s", "not shorter");
}
TEST(ScenarioLoader, MissingScene) {
  expectOneError(variant("scenes/pushing.xml", "scenes/nope.xml"), "2: scene", "no such file");
}
TEST(ScenarioLoader, BrokenYamlAndMissingFile) {
  const auto e = errorsOf("name: [unclosed\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("s.yaml:"), std::string::npos);
  EXPECT_THROW(loadScenario("/nonexistent.yaml", kModels), ScenarioError);
}
TEST(ScenarioLoader, SeveralErrorsAreAllReported) {
  std::string y = variant("duration_s: 2", "duration_s: -2");
  y.replace(y.find("delta_p_m: 0.6"), 14, "delta_p_m: 9");
  EXPECT_EQ(errorsOf(y).size(), 2u);
}

TEST(ScenarioLoader, TheOldIntegralGainKeyNamesItsNewName) {
  expectOneError(variant("phases:", "controller: {KI_Nm_s: [0, 3, 0.5]}\nphases:"),
                 "3: controller.KI_Nm_s", "renamed to KI_Nm_per_rad");
}

TEST(ScenarioLoader, EeModelOptionsReachTheModelOptionsStruct) {
  const Scenario s = parseScenario(
      variant("phases:",
              "plant: {ee_friction: 0.8, ee_stiffness_N_m: 2000, ee_damping_N_s_m: 30}\n"
              "phases:"),
      "s.yaml", kScenarios, kModels);
  ASSERT_TRUE(s.plant.model.ee_friction && s.plant.model.ee_stiffness_N_m &&
              s.plant.model.ee_damping_N_s_m);
  EXPECT_DOUBLE_EQ(*s.plant.model.ee_friction, 0.8);
  EXPECT_DOUBLE_EQ(*s.plant.model.ee_stiffness_N_m, 2000.0);
  EXPECT_DOUBLE_EQ(*s.plant.model.ee_damping_N_s_m, 30.0);
  EXPECT_FALSE(s.plant.model.wall.has_value());  // Scenario::wall is the one wall pose
  expectOneError(variant("phases:", "plant: {ee_damping_N_s_m: -1}\nphases:"),
                 "3: plant.ee_damping_N_s_m", "out of range");
}

}  // namespace
}  // namespace aerobull::scenarios
