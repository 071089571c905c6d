#include "irradiance/exact_transport.h"

#include "core/error.h"
#include "core/huge_page_allocator.h"
#include "core/progress.h"
#include "core/units.h"
#include "irradiance/form_factor.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

namespace plenoscene {
namespace {

struct Entry {
  std::uint32_t target;
  std::uint32_t source;
  float weight;
};

// Entries of one thread in blocks of a million: growing never copies what is stored.
class EntryBlocks {
 public:
  void push(const Entry& e) {
    if (blocks_.empty() || blocks_.back().size() == kBlock) {
      blocks_.emplace_back();
      blocks_.back().reserve(kBlock);
    }
    blocks_.back().push_back(e);
  }
  template <class Visit>
  void forEach(Visit visit) const {
    for (const auto& block : blocks_) {
      for (const Entry& e : block) visit(e);
    }
  }
  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& block : blocks_) n += block.size();
    return n;
  }
  void clear() { blocks_.clear(); }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  std::vector<std::vector<Entry, HugePageAllocator<Entry>>> blocks_;
};


// π·F(dA_t → facet s): E_t = weight · L_s for a uniform L over facet s.
double transportWeight(const Scene& scene, std::size_t t, std::size_t s, double nearFieldRatio) {
  const FacetTable& facets = scene.facets;
  const Vec3d p = toDouble(facets.centroid_m[t]), n = toDouble(facets.normal[t]);
  const Vec3d c = toDouble(facets.centroid_m[s]), m = toDouble(facets.normal[s]);
  if (((p - c) ^ m) <= 0) return 0;  // t is behind s: s emits from its front only
  const double area = facets.area_m2[s];
  if ((c - p).length2() > nearFieldRatio * nearFieldRatio * area) {
    return kPi * differentialAreaToSmallFacet(p, n, c, m, area);
  }
  const auto& tri = scene.mesh.triangles[s];
  const auto& v = scene.mesh.vertices_m;
  return kPi * differentialAreaToTriangle(p, n, toDouble(v[tri[0]]), toDouble(v[tri[1]]), toDouble(v[tri[2]]));
}

// Cheap test before any factor or ray: could either facet receive from the other?
bool mayExchange(const FacetTable& facets, std::size_t t, std::size_t s) {
  const Vec3f d = facets.centroid_m[s] - facets.centroid_m[t];
  const float along_t = facets.normal[t] ^ d, along_s = facets.normal[s] ^ d;
  // s in front of t and t in front of s, with slack for facets that straddle the other's
  // plane (their exact factor clips them); coplanar facets, within rounding, exchange nothing.
  const float slack = 1e-5f * d.length();
  const bool coplanar = std::abs(along_t) <= slack && std::abs(along_s) <= slack;
  return along_t > -slack && along_s < slack && !coplanar;
}

}  // namespace

TransportMatrix buildExactTransport(const Scene& scene, const RayTracer& tracer, double nearFieldRatio,
                                    StageStats& stats, bool showProgress, WorkRange pairs) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const std::size_t n = facets.size();
  stats.name = "background transport (exact)";
  stats.method =
      fmt::format("pair sum, one ray per facing pair, contour form factor within {} sqrt(s)", nearFieldRatio);
  tbb::enumerable_thread_specific<EntryBlocks> entries;
  tbb::enumerable_thread_specific<std::uint64_t> rays(0), culled(0);
  const WorkRange work = pairs.clippedTo(n);
  Progress progress("background pairs", work.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(work.begin, work.end, 8), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    EntryBlocks& out = entries.local();
    std::uint64_t raysHere = 0, culledHere = 0;
    std::vector<Vec3f> origins, directions;
    std::vector<float> tfar;
    std::vector<std::pair<float, float>> weights;  // (t ← s, s ← t)
    std::vector<std::uint32_t> partner;
    std::vector<std::uint8_t> occluded;
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      if (!facets.valid[t]) continue;
      origins.clear(), directions.clear(), tfar.clear(), weights.clear(), partner.clear();
      const Vec3f origin = rayOriginAbove(facets, t);
      for (std::size_t s = t + 1; s < n; ++s) {
        if (!facets.valid[s] || !mayExchange(facets, t, s)) {
          ++culledHere;
          continue;
        }
        const double toT = transportWeight(scene, t, s, nearFieldRatio);
        const double toS = transportWeight(scene, s, t, nearFieldRatio);
        if (toT <= 0 && toS <= 0) continue;
        const Vec3f d = facets.centroid_m[s] - origin;
        const float distance = d.length();
        origins.push_back(origin);
        directions.push_back(d / distance);
        tfar.push_back(distance * 0.999f);  // stop short of the partner's own surface
        weights.emplace_back(static_cast<float>(toT), static_cast<float>(toS));
        partner.push_back(static_cast<std::uint32_t>(s));
      }
      occluded.resize(origins.size());
      tracer.occluded(origins.data(), directions.data(), tfar.data(), origins.size(), occluded.data());
      raysHere += origins.size();
      for (std::size_t k = 0; k < partner.size(); ++k) {
        if (occluded[k]) continue;
        const auto target = static_cast<std::uint32_t>(t);
        if (weights[k].first > 0) out.push({target, partner[k], weights[k].first});
        if (weights[k].second > 0) out.push({partner[k], target, weights[k].second});
      }
    }
    rays.local() += raysHere;
    culled.local() += culledHere;
    progress.add(range.size());
  });
  // Counting sort of the entries into rows.
  TransportMatrix matrix;
  matrix.rowStart.assign(n + 1, 0);
  std::size_t total = 0;
  for (const EntryBlocks& list : entries) {
    total += list.size();
    list.forEach([&](const Entry& e) { ++matrix.rowStart[e.target + 1]; });
  }
  for (std::size_t t = 0; t < n; ++t) matrix.rowStart[t + 1] += matrix.rowStart[t];
  matrix.source.resize(total);
  matrix.entryWeight.resize(total);
  std::vector<std::uint64_t> cursor(matrix.rowStart.begin(), matrix.rowStart.end() - 1);
  for (EntryBlocks& list : entries) {
    list.forEach([&](const Entry& e) {
      const std::uint64_t at = cursor[e.target]++;
      matrix.source[at] = e.source;
      matrix.entryWeight[at] = e.weight;
    });
    list.clear();
  }
  stats.rays = rays.combine(std::plus<>());
  stats.raysSkipped = culled.combine(std::plus<>());
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return matrix;
}

}  // namespace plenoscene
