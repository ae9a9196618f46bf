// The shipped URDF parses, agrees with the hand-written MJCF, and the check catches altered
// copies (and lets a faithful reprint through).
#include <gtest/gtest.h>

#include <cctype>

#include <algorithm>

#include "aerobull/model_tools/description_check.hpp"
#include "aerobull/model_tools/urdf_reader.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "model_test_support.hpp"

namespace aerobull::model_tools {
namespace {

using namespace test;

std::vector<CheckRow> checkAgainstShippedMjcf(const urdf::ModelInterface& urdf) {
  static const sim::ModelPtr mjcf = sim::loadModel(shippedMjcf());
  const SummaryRequest request = vehicleCheckRequest();
  return compareDescriptions(summarizeUrdf(urdf, request, "urdf"),
                             summarizeMjcf(mjcf.get(), urdf.getRoot()->name, request, "mjcf"));
}

const CheckRow* findRow(const std::vector<CheckRow>& rows, const std::string& quantity) {
  const auto it = std::find_if(rows.begin(), rows.end(),
                               [&](const CheckRow& r) { return r.quantity == quantity; });
  return it == rows.end() ? nullptr : &*it;
}

std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the URDF";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is not unique";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(ShippedUrdf, ParsesWithUrdfdom) {
  const urdf::ModelInterfaceSharedPtr m = readUrdf(shippedUrdf());
  EXPECT_EQ(m->getName(), "aerobull");
  EXPECT_EQ(m->getRoot()->name, "base");
  for (const char* link : {"base", "tilt_frame", "plate", "ee", "ee_contact", "rotor1", "rotor8"}) {
    EXPECT_TRUE(m->getLink(link)) << link;
  }
  ASSERT_TRUE(m->getJoint("tilt"));
  EXPECT_EQ(m->getJoint("tilt")->type, urdf::Joint::REVOLUTE);
  ASSERT_TRUE(m->getJoint("shift"));
  EXPECT_EQ(m->getJoint("shift")->type, urdf::Joint::PRISMATIC);
  EXPECT_EQ(m->getJoint("rotor3_joint")->parent_link_name, "tilt_frame");
  EXPECT_EQ(m->getJoint("rotor1_joint")->parent_link_name, "base");
  EXPECT_FALSE(m->getLink("plate")->visual_array.empty());
}

TEST(ModelCheck, ShippedPairAgrees) {
  const std::vector<CheckRow> rows = checkAgainstShippedMjcf(*readUrdf(shippedUrdf()));
  for (const CheckRow& r : rows) {
    EXPECT_TRUE(r.ok) << r.quantity << ": URDF " << r.urdf << " MJCF " << r.mjcf;
  }
  // the comparison is not vacuous: every quantity the issue lists has its row
  for (const char* q :
       {"mass total", "mass plate", "mass tilt_frame", "I_yy (l = 0 m)", "I_zz (l = 0.18 m)",
        "joint tilt axis", "joint tilt upper", "joint shift type", "joint shift upper",
        "rotor3 position (tilt 0)", "rotor3 z axis (tilt 0.5 rad)", "rotor8 z axis (tilt 0)",
        "ee_contact position (tilt 0)"}) {
    EXPECT_NE(findRow(rows, q), nullptr) << q;
  }
}

struct Alteration {
  const char* what;
  const char* from;
  const char* to;
  const char* failing_row;
};

/// gtest parameter name from the case's what: letters and digits, the rest as '_'.
std::string alterationName(const ::testing::TestParamInfo<Alteration>& info) {
  std::string name = info.param.what;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class ModelCheckAltered : public ::testing::TestWithParam<Alteration> {};

TEST_P(ModelCheckAltered, CatchesIt) {
  const Alteration& a = GetParam();
  const std::string text = replaceOnce(readText(shippedUrdf()), a.from, a.to);
  const std::vector<CheckRow> rows = checkAgainstShippedMjcf(*readUrdfString(text, a.what));
  const CheckRow* row = findRow(rows, a.failing_row);
  ASSERT_NE(row, nullptr) << a.failing_row;
  EXPECT_FALSE(row->ok) << a.what << ": " << row->urdf << " vs " << row->mjcf;
}

// each the smallest edit that changes the vehicle in its quantity
INSTANTIATE_TEST_SUITE_P(
    SmallestEdits, ModelCheckAltered,
    ::testing::Values(
        Alteration{"plate 1 g heavier", "<mass value=\"0.9\"/>", "<mass value=\"0.901\"/>",
                   "mass plate"},
        Alteration{"base I_yy + 1e-6", "iyy=\"0.0403175\"", "iyy=\"0.0403185\"", "I_yy (l = 0 m)"},
        Alteration{"tilt limit 89 deg", "upper=\"1.5707963267948966\"",
                   "upper=\"1.5533430342749532\"", "joint tilt upper"},
        Alteration{"EE 0.1 mm further out", "xyz=\"0.306 0 0\"", "xyz=\"0.3061 0 0\"",
                   "ee_contact position (tilt 0)"},
        // same place at tilt 0, but on the base instead of the tilting tube: only the
        // second configuration sees it
        Alteration{"rotor3 on the base",
                   "<parent link=\"tilt_frame\"/>\n    <child link=\"rotor3\"/>\n    <origin "
                   "xyz=\"0 0.225 0\"",
                   "<parent link=\"base\"/>\n    <child link=\"rotor3\"/>\n    <origin "
                   "xyz=\"-0.138 0.225 0\"",
                   "rotor3 z axis (tilt 0.5 rad)"},
        Alteration{"shift revolute", "<joint name=\"shift\" type=\"prismatic\">",
                   "<joint name=\"shift\" type=\"continuous\">", "joint shift type"}),
    alterationName);

TEST(ModelCheck, FaithfulReprintPasses) {
  // the base's I_xx printed with one more digit, inside half a unit of the MJCF's last digit
  const std::string text =
      replaceOnce(readText(shippedUrdf()), "ixx=\"0.0276970\"", "ixx=\"0.02769704\"");
  const std::vector<CheckRow> rows = checkAgainstShippedMjcf(*readUrdfString(text, "reprint"));
  ASSERT_FALSE(rows.empty()) << "the check compared nothing";
  for (const CheckRow& r : rows) EXPECT_TRUE(r.ok) << r.quantity;
}

}  // namespace
}  // namespace aerobull::model_tools
