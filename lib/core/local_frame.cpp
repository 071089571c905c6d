#include "core/local_frame.h"

namespace plenoscene {

LocalFrame LocalFrame::fromNormal(const Vec3d& n) {
  LocalFrame f;
  f.normal = n;
  // x − n(n·x), written as n × (x × n) to avoid the cancellation in 1 − n_x² near ±x.
  const Vec3d projectedEast(n.y * n.y + n.z * n.z, -n.x * n.y, -n.x * n.z);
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
