// The local origin that world coordinates are recentred on, in double precision, before
// anything is rounded to float (float keeps 1 mm only up to about 10 km from the origin).
#pragma once

#include "scene/triangle_mesh.h"

namespace plenoscene {

// When any coordinate exceeds 10 km in magnitude, the centre of the bounding box in x and y
// rounded to whole metres, with z = 0 (local z stays the height of the world's datum); the
// world origin (0, 0, 0) otherwise, so that small scenes keep their own coordinates.
Vec3d chooseLocalOrigin(const TriangleMesh& world);

}  // namespace plenoscene
