#include "core/local_frame.h"

namespace plenoscene {

LocalFrame LocalFrame::fromNormal(const Vec3d& n) {
  LocalFrame f;
  f.normal = n;
  const Vec3d worldEast(1, 0, 0);
  const Vec3d projectedEast = worldEast - n * (n ^ worldEast);
  if (projectedEast.length2() > 1e-12) {
    f.east = projectedEast.normalized();
    f.north = n % f.east;
  } else {
    const Vec3d worldNorth(0, 1, 0);
    f.north = (worldNorth - n * (n ^ worldNorth)).normalized();
    f.east = f.north % n;
  }
  return f;
}

}  // namespace plenoscene
