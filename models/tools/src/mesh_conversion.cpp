#include "aerobull/model_tools/mesh_conversion.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "aerobull/model_tools/model_tool_error.hpp"
#include "ply_check.hpp"

namespace aerobull::model_tools {

namespace {

// Sets each mesh's primitive types from its faces; a face without a corner (a malformed PLY's
// face list reads as such) is refused. The scene is the importer's own, writable until the next
// post-processing call.
void setPrimitiveTypesFromFaces(const aiScene& scene, const std::string& source) {
  for (unsigned k = 0; k < scene.mNumMeshes; ++k) {
    aiMesh& mesh = *scene.mMeshes[k];
    mesh.mPrimitiveTypes = 0;
    for (unsigned i = 0; i < mesh.mNumFaces; ++i) {
      const unsigned n = mesh.mFaces[i].mNumIndices;
      if (n == 0) {
        throw InvalidModelError(source + ": cannot read the mesh: face " + std::to_string(i) +
                                " has no vertices (allowed: 1 or more)");
      }
      mesh.mPrimitiveTypes |= n == 1   ? aiPrimitiveType_POINT
                              : n == 2 ? aiPrimitiveType_LINE
                              : n == 3 ? aiPrimitiveType_TRIANGLE
                                       : aiPrimitiveType_POLYGON;
    }
  }
}

}  // namespace

bool meshFormatSupported(const std::string& extension) {
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext.empty()) return false;
  return Assimp::Importer().IsExtensionSupported(ext);
}

MeshStats convertMeshToObj(const std::string& source, const Eigen::Vector3d& scale,
                           const std::string& destination, const MeshLimits& limits) {
  if ((scale.array() == 0.0).any() || !scale.allFinite()) {
    throw InvalidModelError(source + ": mesh scale must be non-zero and finite");
  }
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(source, ec);
  if (!ec && bytes > limits.max_file_bytes) {
    throw InvalidModelError(source + ": mesh file of " + std::to_string(bytes) +
                            " bytes (allowed: at most " + std::to_string(limits.max_file_bytes) +
                            " bytes)");
  }
  checkPlyBeforeAssimp(source, limits);
  Assimp::Importer importer;
  // URDF meshes are z-up whatever a COLLADA file declares; its <unit> still converts to metres
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // keep triangles only: points and lines have no surface to render
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  auto require = [&](const aiScene* s) {
    if (s && s->mRootNode) return s;
    std::string why = importer.GetErrorString();
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw InvalidModelError(source + ": cannot read the mesh: " + why);
  };
  // the import alone first (validated: indices within the vertices, no empty face), then the
  // limits, then the post-processing on what passed
  const aiScene* scene = require(importer.ReadFile(source, aiProcess_ValidateDataStructure));
  std::size_t vertices = 0, faces = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    vertices += scene->mMeshes[k]->mNumVertices;
    faces += scene->mMeshes[k]->mNumFaces;
  }
  if (vertices > limits.max_vertices) {
    throw InvalidModelError(source + ": mesh of " + std::to_string(vertices) +
                            " vertices (allowed: at most " + std::to_string(limits.max_vertices) +
                            " vertices)");
  }
  if (faces > limits.max_triangles) {
    throw InvalidModelError(source + ": mesh of " + std::to_string(faces) +
                            " faces (allowed: at most " + std::to_string(limits.max_triangles) +
                            " triangles)");
  }
  // assimp 5.2.5's triangulation asserts, aborting the process, when a mesh declares polygons
  // it does not have, as after its degenerate-face step on faces left without a corner (found
  // by fuzz_mesh on malformed PLY files, test/fuzz/regressions/mesh/). So the post-processing
  // runs in two calls, in assimp's own step order, and the faces are checked in between.
  require(importer.ApplyPostProcessing(aiProcess_FindDegenerates | aiProcess_PreTransformVertices));
  setPrimitiveTypesFromFaces(*importer.GetScene(), source);
  scene =
      require(importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType |
                                           aiProcess_JoinIdenticalVertices | aiProcess_GenNormals));

  // every mesh of the scene, already in the root frame, into one OBJ
  std::string v, vn, f;
  MeshStats stats;
  stats.min_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  stats.max_m = -stats.min_m;
  const bool mirrored = scale.prod() < 0.0;  // a mirroring scale turns faces inside out
  const Eigen::Vector3d inverse = scale.cwiseInverse();
  char line[128];
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[k];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int offset = stats.vertices + 1;  // OBJ indices are 1-based
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& a = mesh->mVertices[i];
      const Eigen::Vector3d p = Eigen::Vector3d(a.x, a.y, a.z).cwiseProduct(scale);
      stats.min_m = stats.min_m.cwiseMin(p);
      stats.max_m = stats.max_m.cwiseMax(p);
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      v += line;
      Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
      if (mesh->HasNormals()) {
        const aiVector3D& b = mesh->mNormals[i];
        n = Eigen::Vector3d(b.x, b.y, b.z).cwiseProduct(inverse);
        n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
      }
      std::snprintf(line, sizeof line, "vn %.6f %.6f %.6f\n", n.x(), n.y(), n.z());
      vn += line;
    }
    for (unsigned i = 0; i < mesh->mNumFaces; ++i) {
      const aiFace& face = mesh->mFaces[i];
      if (face.mNumIndices != 3) continue;
      const int a = offset + static_cast<int>(face.mIndices[0]);
      int b = offset + static_cast<int>(face.mIndices[1]);
      int c = offset + static_cast<int>(face.mIndices[2]);
      if (mirrored) std::swap(b, c);
      std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c);
      f += line;
      ++stats.triangles;
    }
    stats.vertices += static_cast<int>(mesh->mNumVertices);
  }
  if (stats.triangles == 0) throw InvalidModelError(source + ": the mesh has no triangles");

  std::ofstream out(destination, std::ios::binary);
  // the source's file name only: the same mesh gives the same bytes wherever it is converted
  out << "# converted by aerobull (models/tools, assimp) from "
      << std::filesystem::path(source).filename().string() << " (metres)\n"
      << v << vn << f;
  out.close();
  if (!out) throw std::runtime_error(destination + ": cannot write the converted mesh");
  return stats;
}

std::vector<FolderConversion> convertMeshFolder(const std::string& source_dir,
                                                const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(source_dir, ec)) {
    throw InvalidModelError(source_dir + ": no such folder");
  }
  std::vector<fs::path> sources;
  for (const fs::directory_entry& entry : fs::directory_iterator(source_dir, ec)) {
    const fs::path& p = entry.path();
    const std::string name = p.filename().string();
    if (!entry.is_regular_file() || name.empty() || name[0] == '.') continue;
    if (p.extension() == ".obj" || !meshFormatSupported(p.extension().string())) continue;
    sources.push_back(p);
  }
  if (ec) throw InvalidModelError(source_dir + ": cannot list the folder: " + ec.message());
  if (sources.empty()) throw InvalidModelError(source_dir + ": no mesh files to convert");
  std::sort(sources.begin(), sources.end());
  for (std::size_t i = 1; i < sources.size(); ++i) {
    if (sources[i].stem() == sources[i - 1].stem()) {
      throw InvalidModelError(sources[i].string() + ": another mesh has the same name (" +
                              sources[i - 1].filename().string() + ")");
    }
  }

  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the folder: " + ec.message());
  std::vector<FolderConversion> done;
  for (const fs::path& source : sources) {
    FolderConversion c;
    c.source = source.string();
    c.destination = (fs::path(out_dir) / source.stem()).string() + ".obj";
    // written next to the result and renamed: a reader never sees half a mesh
    const std::string staged =
        (fs::path(out_dir) / ("." + source.stem().string() + ".obj.tmp")).string();
    try {
      c.stats = convertMeshToObj(c.source, Eigen::Vector3d::Ones(), staged);
    } catch (...) {
      fs::remove(staged, ec);
      throw;
    }
    fs::rename(staged, c.destination, ec);
    if (ec) {
      fs::remove(staged, ec);
      throw std::runtime_error(c.destination + ": cannot write the converted mesh");
    }
    done.push_back(std::move(c));
  }
  return done;
}

}  // namespace aerobull::model_tools
