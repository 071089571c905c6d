// Triangulated geometry from a Wavefront OBJ file (tinyobjloader).
#pragma once

#include "scene/triangle_mesh.h"

#include <string>

namespace plenoscene {

// Every face of every shape, triangulated, with the given material id. Throws InputError
// naming the file for a missing file, a parse error or a face index outside the vertices.
TriangleMesh loadObj(const std::string& path, std::uint32_t material);

}  // namespace plenoscene
