#include "irradiance/sky_irradiance.h"

#include "core/local_frame.h"
#include "core/progress.h"
#include "core/quadrature.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <limits>

namespace plenoscene {
namespace {

// Per-thread scratch: the world directions of one facet's covered quadrature nodes.
struct FacetScratch {
  std::vector<Vec3f> directions;
  std::vector<Vec3d> directions_d;
  std::vector<double> weights;
  std::vector<std::uint32_t> node;  // quadrature node of each covered direction
  std::vector<std::uint8_t> occluded;
  std::unique_ptr<SkyAccumulator> accumulator;
  FilteredRays filtered;
};

}  // namespace

SpectralField computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature,
                                   StageStats& stats, bool showProgress, SkyVisibility* visibility,
                                   const RayFilter* filter) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const SkyRadiance& sky = scene.atmosphere->sky();
  SpectralField E_sky("E_sky", "W m-2 nm-1", scene.grid, facets.size());
  stats.name = "sky";
  stats.method = fmt::format("{} {} x periodic {} ({} directions), rtcOccluded16", nameOf(scene.sky.zenithRule),
                             scene.sky.zenithSamples, scene.sky.azimuthSamples, quadrature.size());

  tbb::enumerable_thread_specific<FacetScratch> scratch([&] {
    FacetScratch s;
    s.directions.resize(quadrature.size());
    s.directions_d.resize(quadrature.size());
    s.weights.resize(quadrature.size());
    s.node.resize(quadrature.size());
    s.occluded.resize(quadrature.size());
    s.accumulator = sky.makeAccumulator();
    return s;
  });
  if (visibility) visibility->resize(facets.size(), quadrature.size());
  tbb::combinable<std::uint64_t> rays([] { return std::uint64_t{0}; });
  Progress progress("sky", facets.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    FacetScratch& s = scratch.local();
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (!facets.valid[f]) continue;
      const Vec3f& normal = facets.normal[f];
      const LocalFrame frame = LocalFrame::fromNormal(Vec3d(normal.x, normal.y, normal.z));
      std::size_t n = 0;
      for (std::size_t k = 0; k < quadrature.size(); ++k) {
        const Vec3d d = frame.worldFromLocal(quadrature.localDirections[k]);
        if (!sky.covers(d)) continue;
        s.directions_d[n] = d;
        s.directions[n] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
        s.node[n] = static_cast<std::uint32_t>(k);
        s.weights[n++] = quadrature.weights[k];
      }
      rays.local() += occludedFromFacet(tracer, filter, f, rayOriginAbove(facets, f), s.directions.data(), n,
                                        std::numeric_limits<float>::infinity(), s.occluded.data(), s.filtered);
      s.accumulator->addVisible(s.directions_d.data(), s.weights.data(), s.occluded.data(), n);  // V·Ls·cos θ dω, (4)
      if (visibility) {
        for (std::size_t k = 0; k < n; ++k) {
          if (!s.occluded[k]) visibility->set(f, s.node[k]);
        }
      }
      s.accumulator->finish(E_sky.row(f));  // (5)
    }
    progress.add(range.size());
  });
  stats.rays = rays.combine(std::plus<>());
  stats.raysSkipped = quadrature.size() * (facets.size() - facets.degenerateCount) - stats.rays;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return E_sky;
}

}  // namespace plenoscene
