#include "irradiance/direct_irradiance.h"

#include "core/units.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <limits>

namespace plenoscene {

SpectralField computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, StageStats& stats,
                                      const RayFilter* filter) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  SpectralField E_dir("E_dir", "W m-2 nm-1", scene.grid, facets.size());
  stats.name = "direct";
  stats.method = "one shadow ray per facet facing the sun (rtcOccluded16)";
  if (scene.sun.zenith_rad >= kPi / 2) {  // sun at or below the horizon: no direct beam
    stats.raysSkipped = facets.size();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return E_dir;
  }
  const Vec3d towardSun = scene.sun.towardSun();
  const Vec3f towardSun_f(static_cast<float>(towardSun.x), static_cast<float>(towardSun.y),
                          static_cast<float>(towardSun.z));
  const std::vector<double>& E0 = scene.atmosphere->extraterrestrialIrradiance();
  const std::vector<double> tau_d = scene.atmosphere->directTransmittance(scene.sun.zenith_rad);
  std::vector<double> beam(E0.size());  // τd · E0, W m-2 nm-1 on a surface normal to the sun
  for (std::size_t c = 0; c < beam.size(); ++c) beam[c] = tau_d[c] * E0[c];

  tbb::combinable<std::uint64_t> rays([] { return std::uint64_t{0}; });
  constexpr std::size_t kBatch = 64;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), kBatch), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Vec3f origins[kBatch], directions[kBatch];
    std::size_t facetOfRay[kBatch];
    std::uint8_t occluded[kBatch];
    std::size_t n = 0;
    const auto light = [&](std::size_t f) {  // F = 1
      const double cosTheta = facets.normal[f] ^ towardSun_f;
      float* out = E_dir.row(f);
      for (std::size_t c = 0; c < beam.size(); ++c) out[c] = static_cast<float>(beam[c] * cosTheta);  // (2)
    };
    const auto traceBatch = [&] {
      tracer.occluded(origins, directions, n, std::numeric_limits<float>::infinity(), occluded);
      rays.local() += n;
      for (std::size_t k = 0; k < n; ++k) {
        if (!occluded[k]) light(facetOfRay[k]);  // else F = 0
      }
      n = 0;
    };
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (!facets.valid[f] || (facets.normal[f] ^ towardSun_f) <= 0) continue;  // facing away: cos θs' <= 0
      origins[n] = rayOriginAbove(facets, f);
      std::uint8_t trace = 1;
      if (filter && filter->select(f, origins[n], &towardSun_f, 1, &trace) == 0) {
        light(f);
        continue;
      }
      directions[n] = towardSun_f;
      facetOfRay[n++] = f;
      if (n == kBatch) traceBatch();
    }
    if (n > 0) traceBatch();
  });
  stats.rays = rays.combine(std::plus<>());
  stats.raysSkipped = facets.size() - stats.rays;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return E_dir;
}

}  // namespace plenoscene
