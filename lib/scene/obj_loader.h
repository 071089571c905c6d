// Triangulated geometry from a Wavefront OBJ file (tinyobjloader, its double-precision
// build: geo-referenced coordinates such as UTM keep 1e-9 m before the origin shift).
#pragma once

#include "scene/triangle_mesh.h"

#include <string>

namespace plenoscene {

class JsonReader;

// Every face of every shape, triangulated, with the given material id. Throws InputError
// naming the file for a missing file, a parse error or a face index outside the vertices,
// and naming the file and line for a vertex coordinate that is not a finite number.
TriangleMesh loadObj(const std::string& path, std::uint32_t material);

// The scene file's "obj" item: its "file", relative to `baseDirectory` unless absolute
// (geometry_types.h).
TriangleMesh readObj(const JsonReader& item, std::uint32_t material, const std::string& baseDirectory);

}  // namespace plenoscene
