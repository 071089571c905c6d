// Procedural geometry of the scene file, built around the origin; the scene file's
// transform then places it.
#pragma once

#include "scene/triangle_mesh.h"

#include <string>

namespace plenoscene {

class JsonReader;

// A rectangle of size_x × size_y metres in the z = 0 plane, normal +z, centred on the
// origin, split into nx × ny cells of two triangles; `facetCount` = 2·nx·ny with nx/ny as
// close as possible to size_x/size_y. Throws InputError for an odd or non-positive count.
TriangleMesh makeRectangle(double size_x, double size_y, long facetCount, std::uint32_t material);

// A UV sphere of the given radius centred on the origin, outward normals, with
// `triangleCount` = 2·segments·(bands − 1) triangles over `bands` bands of latitude
// (pole caps of triangles, quads between), segments ≈ 2·(bands − 1). Throws InputError
// when the count cannot be met.
TriangleMesh makeUvSphere(double radius, long triangleCount, std::uint32_t material);

// The scene file's "rectangle" item (size_m, facets) and "sphere" item (radius_m,
// triangles) (geometry_types.h).
TriangleMesh readRectangle(const JsonReader& item, std::uint32_t material, const std::string& baseDirectory);
TriangleMesh readUvSphere(const JsonReader& item, std::uint32_t material, const std::string& baseDirectory);

}  // namespace plenoscene
