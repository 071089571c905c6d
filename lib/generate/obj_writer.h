// Writes a triangle mesh as a Wavefront OBJ file ("v x y z" lines in metres with 0.1 mm
// resolution, then "f a b c" with 1-based indices, counter-clockwise on the lit side),
// through an AtomicFile. Reading OBJ is scene/obj_loader.h (tinyobjloader).
#pragma once

#include "scene/triangle_mesh.h"

#include <string>

namespace plenoscene {

// `comment` goes on '#' lines at the top (one per line of the text).
void writeObj(const std::string& path, const TriangleMesh& mesh, const std::string& comment);

}  // namespace plenoscene
