#include "irradiance/direct_irradiance.h"

#include "core/units.h"
#include "core/wall_clock.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <limits>

namespace plenoscene {
namespace {

// F = 1: E_dir = τd E0 cos θs' on every facet facing the sun, (2). One pass over the
// facets' normals and rows, no ray.
void lightFacetsFacingTheSun(const FacetTable& facets, WorkRange work, const Vec3f& towardSun,
                             const std::vector<double>& beam, SpectralField& E_dir) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(work.begin, work.end, 4096), [&](const auto& range) {
    enableFlushToZeroForThisThread();  // as in the shadow pass: the same facets face the sun, subnormals are 0
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      const double cosTheta = facets.normal[f] ^ towardSun;
      if (!facets.valid[f] || cosTheta <= 0) continue;  // facing away: cos θs' <= 0
      float* out = E_dir.row(f);
      for (std::size_t c = 0; c < beam.size(); ++c) out[c] = static_cast<float>(beam[c] * cosTheta);
    }
  });
}

// F = 0 where the shadow ray toward the sun is blocked: one ray per facet facing the sun
// among facetAt(i), i < count, that lie in `work`, in batches of 64 across facets. Returns
// the rays traced.
template <class FacetAt>
std::uint64_t shadeBlockedFacets(const FacetTable& facets, WorkRange work, const RayTracer& tracer,
                                 const Vec3f& towardSun, std::size_t count, FacetAt&& facetAt, SpectralField& E_dir) {
  tbb::combinable<std::uint64_t> rays([] { return std::uint64_t{0}; });
  constexpr std::size_t kBatch = 64;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, kBatch), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Vec3f origins[kBatch], directions[kBatch];
    std::size_t facetOfRay[kBatch];
    std::uint8_t occluded[kBatch];
    std::size_t n = 0;
    const auto traceBatch = [&] {
      tracer.occluded(origins, directions, n, std::numeric_limits<float>::infinity(), occluded);
      rays.local() += n;
      for (std::size_t k = 0; k < n; ++k) {
        if (occluded[k]) std::fill_n(E_dir.row(facetOfRay[k]), E_dir.channels(), 0.f);
      }
      n = 0;
    };
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t f = facetAt(i);
      if (!work.contains(f) || !facets.valid[f] || (facets.normal[f] ^ towardSun) <= 0) continue;
      origins[n] = rayOriginAbove(facets, f);
      directions[n] = towardSun;
      facetOfRay[n++] = f;
      if (n == kBatch) traceBatch();
    }
    if (n > 0) traceBatch();
  });
  return rays.combine(std::plus<>());
}

}  // namespace

std::vector<double> sunBeamIrradiance(const Scene& scene) {
  std::vector<double> beam(scene.grid.size(), 0.0);
  if (scene.sun.zenith_rad >= kPi / 2) return beam;
  const std::vector<double>& E0 = scene.atmosphere->extraterrestrialIrradiance();
  const std::vector<double> tau_d = scene.atmosphere->directTransmittance(scene.sun.zenith_rad);
  for (std::size_t c = 0; c < beam.size(); ++c) beam[c] = tau_d[c] * E0[c];
  return beam;
}

void computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, WorkRange work,
                             const std::vector<std::uint32_t>* shadowRayFacets, SpectralField& E_dir,
                             StageStats& stats) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  stats.name = "direct";
  stats.method = shadowRayFacets ? "one shadow ray per listed facet facing the sun (rtcOccluded16)"
                                 : "one shadow ray per facet facing the sun (rtcOccluded16)";
  if (scene.sun.zenith_rad >= kPi / 2) {  // sun at or below the horizon: no direct beam
    for (std::size_t f = work.begin; f < work.end; ++f) std::fill_n(E_dir.row(f), E_dir.channels(), 0.f);
    stats.raysSkipped = work.size();
    stats.seconds = secondsSince(start);
    return;
  }
  const Vec3d s = scene.sun.towardSun();
  const Vec3f towardSun(static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.z));
  const std::vector<double> beam = sunBeamIrradiance(scene);

  for (std::size_t f = work.begin; f < work.end; ++f) std::fill_n(E_dir.row(f), E_dir.channels(), 0.f);
  lightFacetsFacingTheSun(facets, work, towardSun, beam, E_dir);
  if (shadowRayFacets) {
    stats.rays = shadeBlockedFacets(
        facets, work, tracer, towardSun, shadowRayFacets->size(), [&](std::size_t i) { return (*shadowRayFacets)[i]; },
        E_dir);
  } else {
    stats.rays = shadeBlockedFacets(
        facets, work, tracer, towardSun, work.size(), [&](std::size_t i) { return work.begin + i; }, E_dir);
  }
  stats.raysSkipped = work.size() - stats.rays;
  stats.seconds = secondsSince(start);
}

SpectralField computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, StageStats& stats,
                                      const std::vector<std::uint32_t>* shadowRayFacets) {
  SpectralField E_dir("E_dir", "W m-2 nm-1", scene.grid, scene.facets.size());
  computeDirectIrradiance(scene, tracer, WorkRange::all(scene.facets.size()), shadowRayFacets, E_dir, stats);
  return E_dir;
}

}  // namespace plenoscene
