// Scenario validation: every bad field is one line "file:line: field: what (allowed: ...)".
#include "aerobull/scenarios/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
  // the shipped plant (models/plant.yaml) is the calibrated one
  EXPECT_EQ(c1.plant_base_path, kModels + "/plant.yaml");
  EXPECT_EQ(c1.plant.tilt_drive, std::optional<bool>(true));
  EXPECT_EQ(c1.plant.mocap_velocity, std::optional<bool>(true));
  EXPECT_TRUE(c1.plant.rotor_hover_speed_ratio.has_value());
}

// A models folder of its own: plant.yaml with the given text, the shipped scene beside it.
class ShippedPlantFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aerobull_plant_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void writePlant(const std::string& text) { std::ofstream(dir_ / "plant.yaml") << text; }
  Scenario parse(const std::string& plant_line) const {
    const std::string scene = kModels + "/scenes/pushing.xml";
    return parseScenario("name: t\nscene: " + scene + "\n" + plant_line +
                             "phases:\n  - {name: hover, duration_s: 2, waypoint_m: [0, 0, 1]}\n",
                         "s.yaml", kScenarios, dir_.string());
  }
  std::filesystem::path dir_;
};

TEST_F(ShippedPlantFile, IsTheBaseAndTheScenariosOwnKeysOverrideItKeyByKey) {
  writePlant("plant: {tilt_drive: true, rotor_hover_speed_ratio: 0.6, ee_tip_height_m: 0.01}\n");
  const Scenario s = parse("plant: {ee_tip_height_m: 0.02}\n");
  EXPECT_EQ(s.plant_base_path, (dir_ / "plant.yaml").string());
  EXPECT_EQ(s.plant.tilt_drive, std::optional<bool>(true));
  EXPECT_EQ(s.plant.rotor_hover_speed_ratio, std::optional<double>(0.6));
  EXPECT_EQ(s.plant.ee_tip_height_m, std::optional<double>(0.02));
  EXPECT_FALSE(s.plant.mocap_velocity.has_value());
}

TEST_F(ShippedPlantFile, BaseIdealLeavesEveryOptionUnset) {
  writePlant("plant: {tilt_drive: true, rotor_hover_speed_ratio: 0.6}\n");
  const Scenario s = parse("plant: {base: ideal, ee_tip_height_m: 0.02}\n");
  EXPECT_TRUE(s.plant_base_path.empty());
  EXPECT_FALSE(s.plant.tilt_drive.has_value());
  EXPECT_FALSE(s.plant.rotor_hover_speed_ratio.has_value());
  EXPECT_EQ(s.plant.ee_tip_height_m, std::optional<double>(0.02));
}

TEST_F(ShippedPlantFile, AModelsFolderWithoutOneGivesTheIdealPlant) {
  const Scenario s = parse("");
  EXPECT_TRUE(s.plant_base_path.empty());
  EXPECT_FALSE(s.plant.tilt_drive.has_value());
}

TEST_F(ShippedPlantFile, ItsErrorsNameItsOwnPathAndField) {
  writePlant("plant:\n  rotor_hover_speed_ratio: 0.9\n  base: ideal\n");
  try {
    parse("");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string file = (dir_ / "plant.yaml").string();
    const auto has = [&](const std::string& start, const std::string& words) {
      for (const std::string& m : e.messages()) {
        if (m.rfind(start, 0) == 0 && m.find(words) != std::string::npos) return true;
      }
      return false;
    };
    EXPECT_EQ(e.messages().size(), 2u);
    EXPECT_TRUE(has(file + ":2: plant.rotor_hover_speed_ratio", "0.75")) << e.what();
    EXPECT_TRUE(has(file + ":3: plant.base", "unknown key")) << e.what();
  }
}

TEST_F(ShippedPlantFile, AnUnknownBaseIsOneLineNamingBoth) {
  try {
    parse("plant: {base: calibrated}\n");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_NE(e.messages()[0].find("plant.base"), std::string::npos) << e.messages()[0];
    EXPECT_NE(e.messages()[0].find("shipped"), std::string::npos) << e.messages()[0];
    EXPECT_NE(e.messages()[0].find("ideal"), std::string::npos) << e.messages()[0];
  }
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
