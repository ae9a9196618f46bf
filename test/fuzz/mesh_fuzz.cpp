// Fuzz target: the mesh conversion (assimp, with the project's limits) on arbitrary bytes. The
// bytes go to a file whose extension follows their content (PLY magic, OBJ-looking text, else
// STL), as a user's file would be named, so the shipped meshes are seeds as they are. Any input
// either converts or throws InvalidModelError; anything else is a finding.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "aerobull/model_tools/mesh_conversion.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "fuzz_input.hpp"

namespace {

std::string extensionFor(const std::string& bytes) {
  if (bytes.rfind("ply", 0) == 0) return ".ply";
  if (bytes.rfind("v ", 0) == 0 || bytes.rfind("#", 0) == 0 ||
      bytes.find("\nv ") != std::string::npos) {
    return ".obj";
  }
  return ".stl";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = aerobull::fuzz::text(data, size);
  const std::string path =
      "/tmp/aerobull_mesh_fuzz_" + std::to_string(getpid()) + extensionFor(bytes);
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    aerobull::model_tools::convertMeshToObj(path, Eigen::Vector3d::Ones(), "/dev/null");
  } catch (const aerobull::model_tools::InvalidModelError&) {
  }
  std::remove(path.c_str());
  return 0;
}
