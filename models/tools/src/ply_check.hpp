// The check a .ply file passes before assimp 5.2.5's PLY reader sees it (models/tools only).
#pragma once

#include <string>

#include "aerobull/model_tools/mesh_conversion.hpp"

namespace aerobull::model_tools {

/// Refuses a PLY file that assimp 5.2.5's reader would hang on, free foreign memory for, write
/// past its arrays for, or reserve more memory for than the file can hold (each found by
/// fuzz_mesh, test/fuzz/regressions/mesh/): the header must follow the PLY grammar in the form
/// assimp reads it, each element's count must fit the vertex / face limits and the bytes after
/// the header, and every list's count the bytes its entries need. Files whose extension is not
/// .ply (any case) pass unread. Throws InvalidModelError, one line naming `source`, the line (or
/// element instance) and the allowed range.
void checkPlyBeforeAssimp(const std::string& source, const MeshLimits& limits);

}  // namespace aerobull::model_tools
