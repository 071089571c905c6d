#include "irradiance/sky_rays.h"

#include "core/local_frame.h"

namespace plenoscene {

std::size_t FacetSkyRays::fill(const SkyQuadrature& quadrature, const SkyRadiance& sky, const Vec3f& normal) {
  const LocalFrame frame = LocalFrame::fromNormal(Vec3d(normal.x, normal.y, normal.z));
  count = 0;
  for (std::size_t k = 0; k < quadrature.size(); ++k) {
    const Vec3d d = frame.worldFromLocal(quadrature.localDirections[k]);
    if (!sky.covers(d)) continue;
    directions_d[count] = d;
    directions[count] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
    node[count] = static_cast<std::uint32_t>(k);
    weights[count++] = quadrature.weights[k];
  }
  return count;
}

}  // namespace plenoscene
