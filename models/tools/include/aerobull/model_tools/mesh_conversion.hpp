// Converting CAD meshes (DAE, glTF, OBJ, PLY, STL, ...) with assimp into the Wavefront OBJ that
// MuJoCo 2.2 loads: one triangulated mesh, node transforms and unit scale baked in, normals
// kept (generated only where the source has none).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aerobull::model_tools {

struct MeshStats {
  int vertices = 0;
  int triangles = 0;
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();  ///< bounding box after scaling [m]
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
};

/// What convertMeshToObj accepts (README, "Input limits"); beyond them a mesh is refused with one
/// line naming the file, the count and the limit. The defaults hold any part of a vehicle (the
/// shipped meshes: < 100 KB, < 2000 vertices); a CAD export bigger than this wants decimating
/// before MuJoCo loads it anyway. Tests pass smaller ones.
struct MeshLimits {
  std::uintmax_t max_file_bytes = std::uintmax_t{64} << 20;  ///< 64 MiB, checked before reading
  std::size_t max_vertices = 1000000;                        ///< after assimp's import
  std::size_t max_triangles = 2000000;
};

/// True when assimp can read files with this extension (".dae", ".stl", ...; any case).
bool meshFormatSupported(const std::string& extension);

/// Reads `source`, multiplies every vertex by `scale` (per axis, e.g. 0.001 for millimetres;
/// normals by its inverse, renormalised) and writes `destination` as OBJ (v, vn, f i//i).
/// The OBJ's first line names the source by its file name only, so a mesh converts to the same
/// bytes wherever it lies. A COLLADA file's <unit> is applied; its <up_axis> is not (URDF meshes
/// are z-up). Throws InvalidModelError naming `source` when it cannot be read, has no triangles,
/// exceeds `limits`, or the scale is not positive; std::runtime_error when `destination` cannot
/// be written.
MeshStats convertMeshToObj(const std::string& source, const Eigen::Vector3d& scale,
                           const std::string& destination, const MeshLimits& limits = {});

struct FolderConversion {
  std::string source, destination;
  MeshStats stats;
};

/// Converts every mesh file assimp reads in `source_dir` (not its subfolders; hidden files and
/// OBJ files skipped) to `out_dir`/STEM.obj with convertMeshToObj at scale 1, in file-name
/// order; `out_dir` is created. How the committed models/meshes/obj/*.obj are made from
/// models/meshes/*.ply (`aerobull model convert-meshes`). Throws InvalidModelError when the
/// folder is missing, holds no mesh or two meshes with the same stem, or a mesh cannot be
/// converted; std::runtime_error when the output cannot be written.
std::vector<FolderConversion> convertMeshFolder(const std::string& source_dir,
                                                const std::string& out_dir);

}  // namespace aerobull::model_tools
