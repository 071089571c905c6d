#include "scene/geo_origin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {

Vec3d chooseLocalOrigin(const TriangleMesh& world) {
  constexpr double kFarFromOrigin_m = 1e4;
  Vec3d lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  double largest = 0;
  for (const Vec3d& v : world.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) continue;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
      largest = std::max(largest, std::abs(v[a]));
    }
  }
  if (largest <= kFarFromOrigin_m) return Vec3d(0, 0, 0);
  const Vec3d centre = (lo + hi) * 0.5;
  return Vec3d(std::round(centre.x), std::round(centre.y), 0);  // heights stay heights
}

}  // namespace plenoscene
