#include "irradiance/gathering_transport.h"

#include "core/progress.h"
#include "core/units.h"
#include "irradiance/cosine_weighted_lattice.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

namespace plenoscene {

TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer, int raysPerFacet,
                                        std::uint64_t seed, StageStats& stats, bool showProgress,
                                        const RayFilter* filter, WorkRange targets) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const std::size_t n = facets.size();
  const int K = raysPerFacet;
  stats.name = "background transport (gathering)";
  stats.method = fmt::format("{} cosine-weighted Fibonacci-lattice rays per facet (rtcIntersect16)", K);
  // Facets in blocks of fixed size, so that each block's rows can be kept compact as they
  // are traced (no facets × K array of hits) and joined in facet order afterwards.
  const CosineWeightedLattice lattice(K);
  constexpr std::size_t kBlock = 1024;
  const WorkRange work = targets.clippedTo(n);
  const std::size_t blocks = (work.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::uint32_t>> sourcesOfBlock(blocks);
  TransportMatrix matrix;
  matrix.samplesPerRow = K;
  matrix.rowStart.assign(n + 1, 0);
  struct Scratch {
    std::vector<Vec3f> directions;
    std::vector<std::int32_t> hits;
    FilteredRays filtered;
  };
  tbb::enumerable_thread_specific<Scratch> scratch([&] {
    return Scratch{std::vector<Vec3f>(K), std::vector<std::int32_t>(K), {}};
  });
  tbb::enumerable_thread_specific<std::uint64_t> rays(0);
  Progress progress("background rays", work.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Scratch& s = scratch.local();
    for (std::size_t b = range.begin(); b != range.end(); ++b) {
      std::vector<std::uint32_t>& sources = sourcesOfBlock[b];
      const std::size_t first = work.begin + b * kBlock;
      const std::size_t last = std::min(work.end, first + kBlock);
      for (std::size_t t = first; t < last; ++t) {
        if (!facets.valid[t]) continue;
        lattice.directionsFor(facets.normal[t], seed, t, s.directions.data());
        rays.local() += firstHitsFromFacet(tracer, filter, t, rayOriginAbove(facets, t), s.directions.data(), K,
                                           s.hits.data(), s.filtered);
        const std::size_t before = sources.size();
        for (int k = 0; k < K; ++k) {
          // A facet seen from behind sends nothing (facets emit from their front side).
          const std::int32_t hit = s.hits[k];
          if (hit >= 0 && (facets.normal[hit] ^ s.directions[k]) < 0)
            sources.push_back(static_cast<std::uint32_t>(hit));
        }
        matrix.rowStart[t + 1] = sources.size() - before;
      }
      progress.add(last - first);
    }
  });
  for (std::size_t t = 0; t < n; ++t) matrix.rowStart[t + 1] += matrix.rowStart[t];
  matrix.source.resize(matrix.rowStart[n]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::copy(sourcesOfBlock[b].begin(), sourcesOfBlock[b].end(),
              matrix.source.begin() + static_cast<std::ptrdiff_t>(matrix.rowStart[work.begin + b * kBlock]));
    std::vector<std::uint32_t>().swap(sourcesOfBlock[b]);
  });
  matrix.uniformWeight = static_cast<float>(kPi / K);
  stats.rays = rays.combine(std::plus<>());
  const auto validTargets =
      static_cast<std::uint64_t>(std::count_if(facets.valid.begin() + static_cast<std::ptrdiff_t>(work.begin),
                                               facets.valid.begin() + static_cast<std::ptrdiff_t>(work.end),
                                               [](std::uint8_t v) { return v != 0; }));
  stats.raysSkipped = validTargets * K - stats.rays;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return matrix;
}

}  // namespace plenoscene
