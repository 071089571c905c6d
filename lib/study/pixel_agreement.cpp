#include "study/pixel_agreement.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

double PixelAgreement::quantile(double q) const {
  if (worst.empty()) return 0;
  std::vector<double> v = worst;
  const auto k = static_cast<std::size_t>(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

PixelAgreement agreementWithMesh(const Scene& scene, const RayTracer& tracer, const OutgoingRadiance& radiance,
                                 const RaySet& rays, const RayRadiance& out) {
  const std::size_t C = scene.grid.size();
  PixelAgreement a;
  a.map.assign(rays.size(), PixelAgreement::kNoSurface);
  std::vector<float> L(C);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const SensorRay ray = rays.ray(i);
    const Vec3d toViewer = -ray.direction;
    const RayTracer::Hit hit = tracer.firstHit(toFloat(ray.origin_m), toFloat(ray.direction), 1e30f);
    const bool meshFront = hit.facet >= 0 && (toDouble(scene.facets.normal[hit.facet]) ^ toViewer) > 0;
    const bool storeFront = out.seen[i] == Seen::Surface;
    if (!meshFront && !storeFront) continue;
    ++a.pixels;
    double worst = PixelAgreement::kUnmatched;
    if (meshFront && storeFront) {
      radiance.toward(static_cast<std::size_t>(hit.facet), {toViewer}, L.data());
      worst = 0;
      for (std::size_t c = 0; c < C; ++c) {
        const double store = out.Lo[i * C + c], mesh = L[c];
        worst = std::max(worst, mesh > 0 ? std::abs(store / mesh - 1) : (store > 0 ? PixelAgreement::kUnmatched : 0));
      }
    }
    a.worst.push_back(worst);
    a.map[i] = worst;
    a.within1 += worst <= 0.01;
    a.within5 += worst <= 0.05;
  }
  return a;
}

}  // namespace plenoscene
