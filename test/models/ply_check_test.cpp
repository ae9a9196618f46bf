// The PLY check convertMeshToObj runs before assimp 5.2.5 reads a .ply file
// (models/tools/src/ply_check.cpp): each refusal is one line naming the file, the line or the
// element instance, and the allowed range; nothing is written. Valid ASCII and binary files of
// both byte orders still convert (the shipped meshes: meshes_obj_up_to_date.sh).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "aerobull/model_tools/mesh_conversion.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "model_test_support.hpp"

namespace aerobull::model_tools {
namespace {

using namespace test;
namespace fs = std::filesystem;

// one triangle, in ASCII: header lines 1-9, the vertices on lines 10-12, the face on line 13
const std::string kVertexHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\n";
const std::string kFaceHeader = "element face 1\nproperty list uchar int vertex_indices\n";
const std::string kVertices = "0 0 0\n1 0 0\n0 1 0\n";

std::string triangle(const std::string& face_line) {
  return kVertexHeader + kFaceHeader + "end_header\n" + kVertices + face_line;
}

// the same triangle in binary: its vertices as floats, its face as FACE (the list count's bytes
// and the indices), in the byte order the format names
std::string binaryTriangle(bool big_endian, const std::string& count_type,
                           const std::string& face) {
  const auto put = [&](std::uint32_t u) {
    std::string b(4, '\0');
    for (int i = 0; i < 4; ++i) {
      const int shift = 8 * (big_endian ? 3 - i : i);
      b[static_cast<std::size_t>(i)] = static_cast<char>((u >> shift) & 0xffu);
    }
    return b;
  };
  std::string vertices;
  for (const float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    vertices += put(u);
  }
  return std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list " +
         count_type + " int vertex_indices\nend_header\n" + vertices + face;
}

// the indices 0 1 2 as int in either byte order
std::string indices012(bool big_endian) {
  std::string b;
  for (int v = 0; v < 3; ++v) {
    for (int i = 0; i < 4; ++i) b += static_cast<char>((big_endian ? i == 3 : i == 0) ? v : 0);
  }
  return b;
}

class PlyCheck : public ::testing::Test {
 protected:
  // convertMeshToObj's message for a .ply file of these bytes, or "accepted"
  std::string messageFor(const std::string& bytes, const MeshLimits& limits = {}) {
    std::ofstream(mesh, std::ios::binary) << bytes;
    try {
      convertMeshToObj(mesh, Eigen::Vector3d::Ones(), out, limits);
    } catch (const InvalidModelError& e) {
      EXPECT_FALSE(fs::exists(out));
      return e.what();
    }
    fs::remove(out);
    return "accepted";
  }
  ScratchDir dir;
  const std::string mesh = dir.path() + "/m.ply", out = dir.path() + "/m.obj";
};

TEST_F(PlyCheck, ValidAsciiAndBinaryTrianglesConvert) {
  EXPECT_EQ(messageFor(triangle("3 0 1 2\n")), "accepted");
  EXPECT_EQ(messageFor(triangle("3 0 1 2\r\n")), "accepted");
  for (const bool big : {false, true}) {
    EXPECT_EQ(messageFor(binaryTriangle(big, "uchar", std::string(1, '\3') + indices012(big))),
              "accepted");
  }
  // a comment after an element's last property, an element assimp does not know as the last
  EXPECT_EQ(
      messageFor(kVertexHeader + "comment after the last property\n" + kFaceHeader +
                 "element camera 1\nproperty float f\nend_header\n" + kVertices + "3 0 1 2\n0.5\n"),
      "accepted");
}

TEST_F(PlyCheck, AListCountIsBoundedByItsLineAndItsType) {
  // fuzz_mesh's out-of-memory: assimp reserved 300000000 entries (2.4 GB) for this count
  EXPECT_EQ(messageFor(triangle("300000000 0 1 2\n")),
            mesh +
                ":13: element face list vertex_indices count 300000000 (allowed: 0 to 255 for "
                "uchar)");
  std::string uint_counts = triangle("300000000 0 1 2\n");
  uint_counts.replace(uint_counts.find("list uchar"), 10, "list uint");
  EXPECT_EQ(messageFor(uint_counts),
            mesh +
                ":13: element face list vertex_indices of 300000000 entries, its line holds 3 "
                "more values (allowed: at most 3)");
  // binary: a uint count of 2^32 - 16 (assimp asks for 32 GB), a char count of -1
  EXPECT_EQ(messageFor(binaryTriangle(false, "uint",
                                      std::string("\xf0\xff\xff\xff", 4) + indices012(false))),
            mesh +
                ": element face instance 0 of 1: list vertex_indices of 4294967280 entries of "
                "4 bytes, 12 bytes left in the file (allowed: 0 to 3)");
  EXPECT_EQ(messageFor(binaryTriangle(true, "char", "\xff" + indices012(true))),
            mesh +
                ": element face instance 0 of 1: list vertex_indices of -1 entries of 4 "
                "bytes, 12 bytes left in the file (allowed: 0 to 3)");
}

TEST_F(PlyCheck, ElementCountsAreBoundedByTheDataAndTheLimits) {
  // 26 bytes of data: at most 4 vertices of 3 properties (a digit and a separator each)
  std::string many = triangle("3 0 1 2\n");
  many.replace(many.find("vertex 3"), 8, "vertex 1000");
  EXPECT_EQ(messageFor(many),
            mesh +
                ":3: element vertex of 1000 instances of at least 6 bytes each (ASCII: a "
                "digit and a separator per property) in the 26 bytes of data left after the "
                "header and the elements before (allowed: at most 4 instances)");
  std::string faces = triangle("3 0 1 2\n");
  faces.replace(faces.find("face 1"), 6, "face 10");
  EXPECT_EQ(messageFor(faces),
            mesh +
                ":7: element face of 10 instances of at least 2 bytes each (ASCII: a digit "
                "and a separator per property) in the 8 bytes of data left after the header "
                "and the elements before (allowed: at most 4 instances)");
  std::string binary = binaryTriangle(false, "uchar", std::string(1, '\3') + indices012(false));
  binary.replace(binary.find("vertex 3"), 8, "vertex 1000");
  EXPECT_EQ(messageFor(binary),
            mesh +
                ":3: element vertex of 1000 instances of at least 12 bytes each "
                "(binary: its properties' sizes) in the 49 bytes of data left after the "
                "header and the elements before (allowed: at most 4 instances)");
  MeshLimits few;
  few.max_vertices = 2;
  EXPECT_EQ(messageFor(triangle("3 0 1 2\n"), few),
            mesh + ":3: element vertex of 3 instances (allowed: at most 2 vertices)");
  few = MeshLimits{};
  few.max_triangles = 0;
  EXPECT_EQ(messageFor(triangle("3 0 1 2\n"), few),
            mesh + ":7: element face of 1 instances (allowed: at most 0 faces)");
}

TEST_F(PlyCheck, HeadersAssimpWouldMisreadAreRefused) {
  // a second vertex or face element: assimp wrote its instances past the first one's array
  EXPECT_EQ(messageFor(kVertexHeader + "element vertex 1\nproperty float x\n" + kFaceHeader +
                       "end_header\n" + kVertices + "0\n3 0 1 2\n"),
            mesh +
                ":7: a second vertex element (allowed: one; assimp 5.2.5 writes its instances "
                "past the first one's array)");
  EXPECT_EQ(messageFor(kVertexHeader + kFaceHeader +
                       "element tristrips 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n" +
                       kVertices + "3 0 1 2\n3 0 1 2\n"),
            mesh +
                ":9: a second face or tristrips element (allowed: one of them; assimp 5.2.5 "
                "writes its faces past the first one's array)");
  // an element assimp does not know, before the others: it would read the camera's line as a
  // vertex
  EXPECT_EQ(messageFor("ply\nformat ascii 1.0\nelement camera 1\nproperty float f\n" +
                       kVertexHeader.substr(kVertexHeader.find("element")) + kFaceHeader +
                       "end_header\n0.5\n" + kVertices + "3 0 1 2\n"),
            mesh +
                ":3: element camera of 1 instances before other elements: assimp 5.2.5 "
                "counts an element it does not know as empty and reads the data after it "
                "from the wrong place (allowed: vertex, face, tristrips, edge, material, or "
                "another name on the last element)");
  EXPECT_EQ(messageFor(kVertexHeader +
                       "element face 1\nproperty list uchar float texcoord\n"
                       "end_header\n" +
                       kVertices + "6 0 0 1 0 0 1\n"),
            mesh +
                ":7: element face has a texcoord list but no vertex_indices list (allowed: "
                "vertex_indices with it; assimp 5.2.5 reads the texture coordinates through "
                "the vertex indices)");
  // a comment between property lines: assimp drops the property lines after it
  std::string comment = triangle("3 0 1 2\n");
  comment.insert(comment.find("property float y"), "comment inside\n");
  EXPECT_EQ(messageFor(comment),
            mesh +
                ":5: a comment or obj_info line between the property lines of element "
                "vertex (allowed: before the first element or after an element's last "
                "property; assimp 5.2.5 drops the property lines after it)");
  std::string type = triangle("3 0 1 2\n");
  type.replace(type.find("float y"), 5, "real");
  EXPECT_EQ(messageFor(type),
            mesh +
                ":5: unknown PLY property type \"real\" (allowed: char, int8, uchar, uint8, "
                "short, int16, ushort, uint16, int, int32, uint, uint32, float, float32, "
                "double, float64, double64)");
  std::string count_type = triangle("3 0 1 2\n");
  count_type.replace(count_type.find("list uchar"), 10, "list float");
  EXPECT_EQ(messageFor(count_type),
            mesh +
                ":8: list count type \"float\" (allowed: char, int8, uchar, uint8, short, "
                "int16, ushort, uint16, int, int32, uint, uint32)");
  // end_header at the end of the file: assimp compared it with the previous line's bytes after
  // it and, on fuzz_mesh's input (test/fuzz/regressions/mesh/
  // ply_end_header_at_end_of_file_hangs.ply), never returned
  EXPECT_EQ(messageFor("ply\nformat ascii 1.0\nelement a 0\nend_header"),
            mesh +
                ":4: end_header ends the file without a line end (allowed: end_header and "
                "\\n; assimp 5.2.5 reads on into the previous line's bytes and may never "
                "return)");
  // a NUL in a header line (assimp's line reader ends the line there)
  std::string nul = triangle("3 0 1 2\n");
  nul.insert(nul.find("\nproperty float y"), std::string("\0junk", 5));
  EXPECT_EQ(messageFor(nul), mesh +
                                 ":4: a PLY header line holds the control byte 0x00 (allowed: "
                                 "text, spaces and tabs, ending in \\n or \\r\\n)");
}

TEST_F(PlyCheck, AsciiDataHoldsExactlyItsValuesEachWhole) {
  const std::string head = kVertexHeader + kFaceHeader + "end_header\n";
  EXPECT_EQ(messageFor(head + "0 0 0\n0.-1000 0 0\n0 1 0\n3 0 1 2\n"),
            mesh + ":11: element vertex property x \"0.-1000\" (allowed: a decimal number)");
  EXPECT_EQ(messageFor(head + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
            mesh +
                ":11: element vertex line ends before its property z (allowed: a value per "
                "property, a list's count and its entries)");
  EXPECT_EQ(messageFor(head + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n"),
            mesh + ":11: element vertex line holds 4 values (allowed: 3, its properties')");
  EXPECT_EQ(messageFor(head + kVertices + "3 0 1 2x\n"),
            mesh + ":13: element face list vertex_indices entry \"2x\" (allowed: an integer)");
  EXPECT_EQ(messageFor(head + kVertices + "3 0 1 2"),
            mesh +
                ":13: the line of element face instance 0 has no line end (allowed: every "
                "element line ends in \\n)");
  std::string texcoords = head;
  texcoords.insert(texcoords.find("end_header"), "property list uchar float texcoord\n");
  EXPECT_EQ(messageFor(texcoords + kVertices + "1 0 6 0 0 1 0 0 1\n"),
            mesh +
                ":14: face texcoord list of 6 values for 1 corners (allowed: 0 or 2, two per "
                "corner)");
  EXPECT_EQ(messageFor(texcoords + kVertices + "3 0 1 2 6 0 0 1 0 0 1\n"), "accepted");
}

}  // namespace
}  // namespace aerobull::model_tools
