#include "irradiance/gathering_transport.h"

#include "core/progress.h"
#include "core/units.h"
#include "irradiance/cosine_weighted_lattice.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>

namespace plenoscene {
namespace {

// The lattices of the sizes rows ask for, made once each; shared read-only.
class Lattices {
 public:
  const CosineWeightedLattice& ofSize(std::uint32_t points) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& lattice = bySize_[points];
    if (!lattice) lattice = std::make_unique<CosineWeightedLattice>(static_cast<int>(points));
    return *lattice;
  }

 private:
  std::mutex mutex_;
  std::map<std::uint32_t, std::unique_ptr<CosineWeightedLattice>> bySize_;
};

struct Scratch {
  std::vector<Vec3f> directions;
  std::vector<std::int32_t> hits;
  FilteredRays filtered;
};

}  // namespace

TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer,
                                        const std::vector<std::uint32_t>& raysOfRow, std::uint64_t seed,
                                        StageStats& stats, bool showProgress, const RayFilter* filter,
                                        WorkRange targets) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const std::size_t n = facets.size();
  stats.name = "background transport (gathering)";
  // Facets in blocks of fixed size, so that each block's rows can be kept compact as they
  // are traced (no facets × K array of hits) and joined in facet order afterwards.
  constexpr std::size_t kBlock = 1024;
  const WorkRange work = targets.clippedTo(n);
  const std::size_t blocks = (work.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::uint32_t>> sourcesOfBlock(blocks);
  TransportMatrix matrix;
  matrix.rowStart.assign(n + 1, 0);
  matrix.rowWeight.assign(n, 0.f);
  matrix.raysOfRow.assign(n, 0);
  Lattices lattices;
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::enumerable_thread_specific<std::uint64_t> rays(0), asked(0);
  Progress progress("background rays", work.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Scratch& s = scratch.local();
    for (std::size_t b = range.begin(); b != range.end(); ++b) {
      std::vector<std::uint32_t>& sources = sourcesOfBlock[b];
      const std::size_t first = work.begin + b * kBlock;
      const std::size_t last = std::min(work.end, first + kBlock);
      for (std::size_t t = first; t < last; ++t) {
        const std::uint32_t K = raysOfRow[t];
        if (!facets.valid[t] || K == 0) continue;
        const CosineWeightedLattice& lattice = lattices.ofSize(K);
        s.directions.resize(K);
        s.hits.resize(K);
        lattice.directionsFor(facets.normal[t], seed, t, s.directions.data());
        rays.local() += firstHitsFromFacet(tracer, filter, t, rayOriginAbove(facets, t), s.directions.data(), K,
                                           s.hits.data(), s.filtered);
        const std::size_t before = sources.size();
        for (std::uint32_t k = 0; k < K; ++k) {
          // A facet seen from behind sends nothing (facets emit from their front side).
          const std::int32_t hit = s.hits[k];
          if (hit >= 0 && (facets.normal[hit] ^ s.directions[k]) < 0)
            sources.push_back(static_cast<std::uint32_t>(hit));
        }
        asked.local() += K;
        matrix.raysOfRow[t] = K;
        matrix.rowWeight[t] = static_cast<float>(kPi / K);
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
  stats.rays += rays.combine(std::plus<>());
  stats.raysSkipped += asked.combine(std::plus<>()) - rays.combine(std::plus<>());
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return matrix;
}

TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer, int raysPerFacet,
                                        std::uint64_t seed, StageStats& stats, bool showProgress,
                                        const RayFilter* filter, WorkRange targets) {
  const std::vector<std::uint32_t> rays(scene.facets.size(), static_cast<std::uint32_t>(raysPerFacet));
  stats.method = fmt::format("{} cosine-weighted Fibonacci-lattice rays per facet (rtcIntersect16)", raysPerFacet);
  return buildGatheringTransport(scene, tracer, rays, seed, stats, showProgress, filter, targets);
}

TransportMatrix replaceRows(const TransportMatrix& base, const TransportMatrix& replacement) {
  const std::size_t n = base.rows();
  const auto replaced = [&](std::size_t t) { return replacement.raysOfRow[t] > 0; };
  TransportMatrix m;
  m.rowStart.assign(n + 1, 0);
  m.rowWeight = base.rowWeight;
  m.raysOfRow = base.raysOfRow;
  for (std::size_t t = 0; t < n; ++t) {
    const TransportMatrix& from = replaced(t) ? replacement : base;
    m.rowStart[t + 1] = m.rowStart[t] + (from.rowStart[t + 1] - from.rowStart[t]);
    if (!replaced(t)) continue;
    m.rowWeight[t] = replacement.rowWeight[t];
    m.raysOfRow[t] = replacement.raysOfRow[t];
  }
  m.source.resize(m.rowStart[n]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      const TransportMatrix& from = replaced(t) ? replacement : base;
      std::copy(from.source.begin() + std::ptrdiff_t(from.rowStart[t]),
                from.source.begin() + std::ptrdiff_t(from.rowStart[t + 1]),
                m.source.begin() + std::ptrdiff_t(m.rowStart[t]));
    }
  });
  return m;
}

}  // namespace plenoscene
