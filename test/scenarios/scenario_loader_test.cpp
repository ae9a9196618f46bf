// Scenario validation: every bad field is one line "file:line: field: what (allowed: ...)".
#include "aerobull/scenarios/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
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

TEST(ScenarioLoader, TheSoakBenchmarksScenarioLoadsWithItsHour) {
  // scripts/bench soak reads its minutes 5 and 60 from 222 s on: the phases before the hour
  const Scenario s =
      loadScenario(std::string(AEROBULL_SOURCE_DIR) + "/test/bench/data/soak_push.yaml", kModels);
  ASSERT_EQ(s.phases.size(), 5u);
  double before_s = 0.0;
  for (std::size_t k = 0; k + 1 < s.phases.size(); ++k) before_s += s.phases[k].duration_s;
  EXPECT_EQ(before_s, 222.0);
  EXPECT_EQ(s.phases.back().duration_s, 3600.0);
  EXPECT_EQ(s.phases.back().delta_p_m, std::optional<double>(1.2));
  EXPECT_EQ(s.phases.back().plate_m, 0.18);  // kept from plate_forward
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

TEST_F(ShippedPlantFile, ThrustLossAndBatteryKeysLoadAndTheirBoundsAreOneLineEach) {
  const Scenario s = parse(
      "plant: {coaxial_lower_thrust_ratio: 0.7, plate_inflow_loss: 0.5, plate_width_m: 0.3, "
      "battery_resistance_Ohm: 0.02, battery_voltage_V: 15.2}\n");
  EXPECT_EQ(s.plant.coaxial_lower_thrust_ratio, std::optional<double>(0.7));
  EXPECT_EQ(s.plant.plate_inflow_loss, std::optional<double>(0.5));
  EXPECT_EQ(s.plant.plate_width_m, std::optional<double>(0.3));
  EXPECT_EQ(s.plant.battery_resistance_Ohm, std::optional<double>(0.02));
  EXPECT_EQ(s.plant.battery_voltage_V, std::optional<double>(15.2));
  const std::pair<const char*, const char*> bad[] = {{"coaxial_lower_thrust_ratio: 0.4", "0.5"},
                                                     {"plate_inflow_loss: 1.5", "1"},
                                                     {"plate_width_m: 0.6", "0.45"},
                                                     {"battery_resistance_Ohm: 0.1", "0.08"},
                                                     {"battery_voltage_V: 18", "16.8"}};
  for (const auto& [entry, range] : bad) {
    try {
      parse(std::string("plant: {") + entry + "}\n");
      ADD_FAILURE() << entry << ": no error";
    } catch (const ScenarioError& e) {
      ASSERT_EQ(e.messages().size(), 1u) << e.what();
      const std::string key = std::string(entry).substr(0, std::string(entry).find(':'));
      EXPECT_NE(e.messages()[0].find("s.yaml:3: plant." + key), std::string::npos) << e.what();
      EXPECT_NE(e.messages()[0].find(range), std::string::npos) << e.what();
    }
  }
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

// The input limits (README, "Input limits"): yaml_diagnostics.hpp for the file's size, nesting
// and nodes, scenario_loader.cpp for the lists. Each is one line naming the file and the range.
std::string phaseList(std::size_t n, const std::string& phase) {
  std::string y = "name: t\nscene: scenes/pushing.xml\nphases:\n";
  for (std::size_t i = 0; i < n; ++i) y += "  - " + phase + "\n";
  return y;
}

TEST(ScenarioLoader, AFileOverOneMebibyteIsRefusedBeforeParsing) {
  const std::string big = std::string(kValid) + "#" + std::string(1u << 20, 'x') + "\n";
  expectOneError(big, "0: (file)", "bytes (allowed: at most 1048576 bytes)");
  const std::string path = ::testing::TempDir() + "/big_scenario.yaml";
  std::ofstream(path) << big;
  try {
    loadScenario(path, kModels);
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0], path + ":0: (file): " + std::to_string(big.size()) +
                                   " bytes (allowed: at most 1048576 bytes)");
  }
  std::remove(path.c_str());
}

TEST(ScenarioLoader, NestingDeeperThanSixteenLevelsIsRefused) {
  // the root mapping is level 1: 15 more lists reach the limit, 16 go beyond it
  auto nested = [](int lists) {
    return std::string(kValid) + "extra: " + std::string(lists, '[') + std::string(lists, ']');
  };
  expectOneError(nested(15), "6: extra", "unknown key");
  expectOneError(nested(16), "6: (file)", "nested 17 deep (allowed: at most 16 levels)");
}

TEST(ScenarioLoader, AliasesExpandingBeyondTheNodeLimitAreRefused) {
  // five levels of ten aliases each: 10^5 scalars once expanded
  std::string y = std::string(kValid) + "extra:\n  - &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 5; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    y += "  - &a" + std::to_string(level) + " [" + prev;
    for (int k = 1; k < 10; ++k) y += ", " + prev;
    y += "]\n";
  }
  expectOneError(y, "", "values, aliases expanded (allowed: at most 100000)");
}

TEST(ScenarioLoader, MoreThanAThousandPhasesAreRefused) {
  const std::string phase = "{name: p, duration_s: 1, waypoint_m: [0, 0, 1]}";
  EXPECT_TRUE(errorsOf(phaseList(1000, phase)).empty());
  expectOneError(phaseList(1001, phase), "4: phases", "1001 phases (allowed: 1 .. 1000 phases)");
}

TEST(ScenarioLoader, MoreThanAThousandPaperPointsAreRefused) {
  std::string y = std::string(kValid) + "paper_points:\n";
  for (int i = 0; i < 1001; ++i) y += "  - {phase: push, delta_p_m: 0.6}\n";
  expectOneError(y, "7: paper_points", "1001 points (allowed: at most 1000 points)");
}

TEST(ScenarioLoader, AKeyThatIsNotAStringIsAnUnknownKey) {
  // found by fuzz_scenario (test/fuzz/regressions/scenario/): the key's conversion threw
  expectOneError(variant("phases:", "[1, 2]: 3\nphases:"), "3: (non-string)", "unknown key");
  expectOneError(variant("waypoint_m: [0, 0, 1]", "waypoint_m: [0, 0, 1], {a: 1}: 2"),
                 "4: phases[0].(non-string)", "unknown key");
}

TEST(ScenarioLoader, ASceneNameTheSystemRefusesIsNoSuchFile) {
  // a file name over 255 bytes: the existence check threw filesystem_error
  expectOneError(variant("scenes/pushing.xml", std::string(300, 'x')), "2: scene",
                 "no such file: xxx");
}

TEST(ScenarioLoader, ADirectorySaysItIsADirectory) {
  try {
    loadScenario(kScenarios, kModels);
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0], kScenarios +
                                   ":0: (file): is a directory, not a scenario file (allowed: a "
                                   "YAML file)");
  }
}

TEST(ScenarioLoader, HundredsOfErrorsShowTheFirstTwentyAndHowManyMore) {
  const auto errors = errorsOf(phaseList(300, "{name: p, duration_s: -1, waypoint_m: [0, 0, 1]}"));
  ASSERT_EQ(errors.size(), 21u);
  EXPECT_EQ(errors[0].rfind("s.yaml:4: phases[0].duration_s: -1 is out of range", 0), 0u)
      << errors[0];
  EXPECT_EQ(errors[19].rfind("s.yaml:23: phases[19].duration_s", 0), 0u) << errors[19];
  EXPECT_EQ(errors[20], "... and 280 more errors");
  try {
    parseScenario(phaseList(21, "{name: p, duration_s: -1, waypoint_m: [0, 0, 1]}"), "s.yaml",
                  kScenarios, kModels);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.messages().back(), "... and 1 more error");
    EXPECT_EQ(std::count(e.what(), e.what() + std::strlen(e.what()), '\n'), 20);
  }
}

}  // namespace
}  // namespace aerobull::scenarios
