#include "irradiance/gathering_transport.h"

#include "core/huge_page_allocator.h"
#include "core/local_frame.h"
#include "core/progress.h"
#include "core/units.h"
#include "irradiance/cosine_weighted_lattice.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

namespace plenoscene {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed hash of (seed, facet) for the shift.
std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer, int raysPerFacet,
                                        std::uint64_t seed, StageStats& stats, bool showProgress,
                                        const RayFilter* filter) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const std::size_t n = facets.size();
  const int K = raysPerFacet;
  stats.name = "background transport (gathering)";
  stats.method = fmt::format("{} cosine-weighted Fibonacci-lattice rays per facet (rtcIntersect16)", K);
  // Pass 1: trace and keep, per facet, the facets whose front each ray reaches.
  const CosineWeightedLattice lattice(K);
  std::vector<std::int32_t, HugePageAllocator<std::int32_t>> hits(n * static_cast<std::size_t>(K));
  tbb::enumerable_thread_specific<std::vector<Vec3f>> scratch([&] { return std::vector<Vec3f>(K); });
  tbb::enumerable_thread_specific<FilteredRays> filtered;
  tbb::enumerable_thread_specific<std::uint64_t> rays(0);
  Progress progress("background rays", n, showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    std::vector<Vec3f>& directions = scratch.local();
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      std::int32_t* row = hits.data() + t * K;
      if (!facets.valid[t]) {
        std::fill_n(row, K, -1);
        continue;
      }
      const Vec3f& nt = facets.normal[t];
      const LocalFrame frame = LocalFrame::fromNormal(Vec3d(nt.x, nt.y, nt.z));
      const std::uint64_t h = splitMix64(seed ^ splitMix64(t));
      const double s1 = unitInterval(h), shift = 2 * kPi * unitInterval(splitMix64(h));
      const double cosShift = std::cos(shift), sinShift = std::sin(shift);
      for (int k = 0; k < K; ++k) {
        const Vec3d d = frame.worldFromLocal(lattice.direction(k, s1, cosShift, sinShift));
        directions[k] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
      }
      rays.local() += firstHitsFromFacet(tracer, filter, t, rayOriginAbove(facets, t), directions.data(), K, row,
                                         filtered.local());
      for (int k = 0; k < K; ++k) {
        // A facet seen from behind sends nothing (facets emit from their front side).
        if (row[k] >= 0 && (facets.normal[row[k]] ^ directions[k]) >= 0) row[k] = -1;
      }
    }
    progress.add(range.size());
  });
  // Pass 2: compact into rows.
  TransportMatrix matrix;
  matrix.samplesPerRow = K;
  matrix.rowStart.assign(n + 1, 0);
  for (std::size_t t = 0; t < n; ++t) {
    std::uint64_t count = 0;
    for (int k = 0; k < K; ++k) count += hits[t * K + k] >= 0;
    matrix.rowStart[t + 1] = matrix.rowStart[t] + count;
  }
  matrix.source.reserve(matrix.rowStart[n]);
  const float weight = static_cast<float>(kPi / K);
  for (std::int32_t h : hits) {
    if (h >= 0) matrix.source.push_back(static_cast<std::uint32_t>(h));
  }
  matrix.weight.assign(matrix.source.size(), weight);
  stats.rays = rays.combine(std::plus<>());
  stats.raysSkipped = static_cast<std::uint64_t>(n - facets.degenerateCount) * K - stats.rays;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return matrix;
}

}  // namespace plenoscene
