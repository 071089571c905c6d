// The local origin that world coordinates are recentred on, in double precision, before
// anything is rounded to float (float keeps 1 mm only up to about 10 km from the origin).
#pragma once

#include "scene/triangle_mesh.h"

namespace plenoscene {

// The centre of the bounding box rounded to whole metres when any coordinate exceeds
// 10 km in magnitude; the world origin (0, 0, 0) otherwise, so that small scenes keep
// their own coordinates.
Vec3d chooseLocalOrigin(const TriangleMesh& world);

}  // namespace plenoscene
