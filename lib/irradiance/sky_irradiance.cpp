#include "irradiance/sky_irradiance.h"

#include "core/progress.h"
#include "core/quadrature.h"
#include "irradiance/sky_rays.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <limits>

namespace plenoscene {
namespace {

// Per-thread scratch: one facet's rays, their answers and the sky accumulator.
struct FacetScratch {
  FacetSkyRays rays;
  std::vector<std::uint8_t> occluded;
  std::unique_ptr<SkyAccumulator> accumulator;
  FilteredRays filtered;
};

}  // namespace

void computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature, WorkRange work,
                          const RayFilter* filter, SpectralField& E_sky, SkyVisibility* visibility, StageStats& stats,
                          bool showProgress) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const SkyRadiance& sky = scene.atmosphere->sky();
  stats.name = "sky";
  stats.method = fmt::format("{} {} x periodic {} ({} directions), rtcOccluded16", nameOf(scene.sky.zenithRule),
                             scene.sky.zenithSamples, scene.sky.azimuthSamples, quadrature.size());

  tbb::enumerable_thread_specific<FacetScratch> scratch([&] {
    return FacetScratch{FacetSkyRays(quadrature.size()), std::vector<std::uint8_t>(quadrature.size()),
                        sky.makeAccumulator(), FilteredRays{}};
  });
  tbb::combinable<std::uint64_t> rays([] { return std::uint64_t{0}; });
  tbb::combinable<std::uint64_t> validFacets([] { return std::uint64_t{0}; });
  Progress progress("sky", work.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(work.begin, work.end, 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    FacetScratch& s = scratch.local();
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (visibility) visibility->clear(f);
      if (!facets.valid[f]) {
        std::fill_n(E_sky.row(f), E_sky.channels(), 0.f);
        continue;
      }
      ++validFacets.local();
      const std::size_t n = s.rays.fill(quadrature, sky, facets.normal[f]);
      rays.local() += occludedFromFacet(tracer, filter, f, rayOriginAbove(facets, f), s.rays.directions.data(), n,
                                        std::numeric_limits<float>::infinity(), s.occluded.data(), s.filtered);
      s.accumulator->addVisible(s.rays.directions_d.data(), s.rays.weights.data(), s.occluded.data(),
                                n);  // V·Ls·cos θ dω, (4)
      if (visibility) {
        for (std::size_t k = 0; k < n; ++k) {
          if (!s.occluded[k]) visibility->set(f, s.rays.node[k]);
        }
      }
      s.accumulator->finish(E_sky.row(f));  // (5)
    }
    progress.add(range.size());
  });
  stats.rays = rays.combine(std::plus<>());
  stats.raysSkipped = quadrature.size() * validFacets.combine(std::plus<>()) - stats.rays;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SpectralField computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature,
                                   StageStats& stats, bool showProgress, SkyVisibility* visibility,
                                   const RayFilter* filter) {
  SpectralField E_sky("E_sky", "W m-2 nm-1", scene.grid, scene.facets.size());
  if (visibility) visibility->resize(scene.facets.size(), quadrature.size());
  computeSkyIrradiance(scene, tracer, quadrature, WorkRange::all(scene.facets.size()), filter, E_sky, visibility, stats,
                       showProgress);
  return E_sky;
}

}  // namespace plenoscene
