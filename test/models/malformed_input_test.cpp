// Malformed inputs: one line naming the file and the problem, nothing printed by urdfdom or
// assimp, nothing written.
#include <gtest/gtest.h>

#include <cctype>

#include <filesystem>
#include <fstream>
#include <functional>

#include "aerobull/model_tools/mesh_conversion.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "aerobull/model_tools/urdf_import.hpp"
#include "aerobull/model_tools/urdf_reader.hpp"
#include "model_test_support.hpp"

namespace aerobull::model_tools {
namespace {

using namespace test;
namespace fs = std::filesystem;

struct BadInput {
  const char* file;      ///< under the test data folder
  const char* expected;  ///< a fragment of the message
};

/// gtest parameter name from the case's file: letters and digits, the rest as '_'.
std::string badInputName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = info.param.file;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class MalformedInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(MalformedInput, FailsWithOneLineAndWritesNothing) {
  const BadInput& bad = GetParam();
  ScratchDir dir;
  ImportOptions o;
  o.urdf_path = dataDir() + "/" + bad.file;
  o.out_dir = dir.path() + "/out";
  std::string message;
  ::testing::internal::CaptureStderr();
  try {
    importUrdf(o);
  } catch (const InvalidModelError& e) {
    message = e.what();
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  ASSERT_FALSE(message.empty()) << bad.file << " was accepted";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(bad.file), std::string::npos) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_EQ(printed, "") << "libraries printed: " << printed;
  EXPECT_TRUE(fs::is_empty(dir.path())) << "something was written for " << bad.file;
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedInput,
    ::testing::Values(BadInput{"does_not_exist.urdf", "no such file"},
                      BadInput{"broken_xml.urdf", "broken_xml.urdf:1: XML error"},
                      BadInput{"no_parent.urdf", "Joint [orphan] is missing a parent"},
                      BadInput{"missing_mesh.urdf", "no such file"},
                      BadInput{"unsupported_mesh.urdf", "unsupported mesh format '.sldprt'"},
                      // its package:// mesh without a --package for it
                      BadInput{"mesh_robot.urdf", "package 'test_meshes' not found"}),
    badInputName);

// The input limits (README, "Input limits"), each one line naming the file and the range.
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidModelError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(InputLimits, AMeshFileOverSixtyFourMebibytesIsRefusedBeforeReading) {
  ScratchDir dir;
  const std::string mesh = dir.path() + "/huge.stl";
  std::ofstream(mesh).close();
  fs::resize_file(mesh, (std::uintmax_t{64} << 20) + 1);  // sparse: nothing is written
  EXPECT_EQ(messageOf([&] { convertMeshToObj(mesh, Eigen::Vector3d::Ones(), dir.path() + "/o"); }),
            mesh + ": mesh file of 67108865 bytes (allowed: at most 67108864 bytes)");
  EXPECT_FALSE(fs::exists(dir.path() + "/o"));
}

TEST(InputLimits, MeshVertexAndFaceCountsAreBounded) {
  // box_mm.stl: 12 triangles, imported as 36 vertices (3 per facet; joined after the check)
  ScratchDir dir;
  const std::string box = dataDir() + "/box_mm.stl", out = dir.path() + "/box.obj";
  EXPECT_EQ(convertMeshToObj(box, Eigen::Vector3d::Ones(), out).triangles, 12);
  MeshLimits few_vertices;
  few_vertices.max_vertices = 35;
  EXPECT_EQ(messageOf([&] { convertMeshToObj(box, Eigen::Vector3d::Ones(), out, few_vertices); }),
            box + ": mesh of 36 vertices (allowed: at most 35 vertices)");
  MeshLimits few_faces;
  few_faces.max_triangles = 11;
  EXPECT_EQ(messageOf([&] { convertMeshToObj(box, Eigen::Vector3d::Ones(), out, few_faces); }),
            box + ": mesh of 12 faces (allowed: at most 11 triangles)");
  // the defaults are the README's
  EXPECT_EQ(MeshLimits{}.max_file_bytes, std::uintmax_t{64} << 20);
  EXPECT_EQ(MeshLimits{}.max_vertices, 1000000u);
  EXPECT_EQ(MeshLimits{}.max_triangles, 2000000u);
}

TEST(InputLimits, APlyHeaderIsCheckedBeforeAssimpReadsIt) {
  // assimp's PLY reader hung on a header without its element lines, and freed memory it had
  // not allocated on an element without its count (fuzz_mesh)
  ScratchDir dir;
  const std::string mesh = dir.path() + "/bad.ply";
  auto messageFor = [&](const std::string& text) {
    std::ofstream(mesh) << text;
    return messageOf([&] { convertMeshToObj(mesh, Eigen::Vector3d::Ones(), dir.path() + "/o"); });
  };
  const std::string body =
      "(allowed: comment, obj_info, element NAME COUNT, property TYPE NAME, "
      "property list TYPE TYPE NAME, end_header)";
  EXPECT_EQ(messageFor("ply\nformat ascii 1.0\n0 0 0\n"),
            mesh + ":3: not a PLY header line: \"0 0 0\" " + body);
  EXPECT_EQ(messageFor("ply\nformat ascii 1.0\nelement face\nend_header\n"),
            mesh + ":3: not a PLY header line: \"element face\" " + body);
  EXPECT_EQ(messageFor("ply\nformat ascii 2.0\n"),
            mesh +
                ":2: not a PLY header line: \"format ascii 2.0\" (allowed: format "
                "ascii|binary_little_endian|binary_big_endian 1.0)");
  EXPECT_EQ(messageFor("ply\nformat ascii 1.0\nelement vertex 1\n"),
            mesh + ": the PLY header has no end_header (allowed: at most 10000 header lines)");
  EXPECT_FALSE(fs::exists(dir.path() + "/o"));
}

TEST(InputLimits, UrdfSizeLinksAndJointsAreBounded) {
  auto robot = [](int links, int joints) {
    std::string xml = "<robot name=\"r\">\n";
    for (int i = 0; i < links; ++i) xml += "<link name=\"l" + std::to_string(i) + "\"/>\n";
    for (int i = 0; i < joints; ++i) {
      xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l0\"/>" +
             "<child link=\"l" + std::to_string(i + 1) + "\"/></joint>\n";
    }
    return xml + "</robot>\n";
  };
  ScratchDir dir;
  const std::string huge = dir.path() + "/huge.urdf";
  std::ofstream(huge).close();
  fs::resize_file(huge, (std::uintmax_t{16} << 20) + 1);  // sparse: nothing is written
  EXPECT_EQ(messageOf([&] { readUrdf(huge); }),
            huge + ": 16777217 bytes (allowed: at most 16777216 bytes)");
  EXPECT_NO_THROW(readUrdfString(robot(1000, 999), "r.urdf"));
  // a '%' reached urdfdom's printf as its format (fuzz_urdf)
  EXPECT_EQ(messageOf([&] {
              readUrdfString("<robot name=\"r\">\n<material name=\"carbo%n\"/>\n</robot>\n",
                             "r.urdf");
            }),
            "r.urdf:2: <material> attribute name contains '%' (allowed: no '%'; urdfdom would "
            "read it as a printf format)");
  EXPECT_EQ(messageOf([&] { readUrdfString(robot(1001, 1000), "r.urdf"); }),
            "r.urdf: 1001 <link> elements (allowed: at most 1000 links)");
  EXPECT_EQ(messageOf([&] { readUrdfString(robot(1000, 1001), "r.urdf"); }),
            "r.urdf: 1001 <joint> elements (allowed: at most 1000 joints)");
}

}  // namespace
}  // namespace aerobull::model_tools
