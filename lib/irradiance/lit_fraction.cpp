#include "irradiance/lit_fraction.h"

#include "core/split_mix.h"
#include "core/stamped_hash_map.h"
#include "core/units.h"
#include "core/wall_clock.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace plenoscene {
namespace {

struct Triangle {
  Vec3f a, b, c, normal;
  float offset;  // along the normal, as rayOriginAbove
};

Triangle triangleOf(const Scene& scene, std::size_t f) {
  const auto& t = scene.mesh.triangles[f];
  const Vec3f& c = scene.facets.centroid_m[f];
  const float magnitude = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  return {scene.mesh.vertices_m[t[0]], scene.mesh.vertices_m[t[1]], scene.mesh.vertices_m[t[2]], scene.facets.normal[f],
          2e-5f * (magnitude + std::sqrt(scene.facets.area_m2[f]))};
}

// The point of the triangle at (r1, r2) of the unit square, area-preserving.
Vec3f pointAt(const Triangle& t, double r1, double r2) {
  const double s = std::sqrt(r1);
  const Vec3f p = t.a * float(1 - s) + t.b * float(s * (1 - r2)) + t.c * float(s * r2);
  return p + t.normal * t.offset;
}

struct Estimate {
  double fraction = 0, standardError = 0;
  std::uint64_t rays = 0;
};

// A stratum of the unit square (the triangle's area-preserving map): row i, column j of
// (kLitFractionStartPoints << level)².
struct Stratum {
  std::uint32_t i, j;
  std::uint8_t level;
  std::uint8_t lit;  // of its two points (0, 1, 2)
  bool leaf;
};

// Per-thread scratch of one facet's strata, reused from facet to facet.
struct StrataScratch {
  std::vector<Stratum> strata;              // the start's strata first, row by row
  StampedHashMap<> indexOf;                 // strata below the start's level, by key(level, i, j)
  std::vector<std::uint32_t> fresh, split;  // strata to sample; leaves to split
  std::vector<Vec3f> origins, directions;
  std::vector<std::uint8_t> occluded;
};

// F by strata refined where the sun's visibility changes (the method of the sky's error
// control, irradiance/stratified_sky_irradiance.h, on the facet): n × n strata of two
// points each at the start; while two standard errors exceed what the tolerance allows,
// the strata whose points disagree, or next to a stratum lit differently, are split in
// 2 × 2, down to kLitFractionMaxPoints per side and kLitFractionMaxStrata in all. The
// decisions bias the points they were made from, so every leaf is then sampled afresh, and
// refinement resumes if the fresh points show more variance (five rounds at most: a
// resampling may find a sliver of sun that the earlier points missed). Per leaf of area a:
// a (y1 + y2)/2, variance a² (y1 − y2)²/4.
class AdaptiveLitFraction {
 public:
  AdaptiveLitFraction(const RayTracer& tracer, const Triangle& t, const Vec3f& towardSun, std::uint64_t stream,
                      StrataScratch& scratch)
      : tracer_(tracer), triangle_(t), towardSun_(towardSun), stream_(stream), s_(scratch) {
    s_.strata.clear();
    s_.indexOf.clear();
    s_.fresh.clear();
  }

  // `allowedError(F)`: the largest two standard errors the tolerance allows at F.
  template <class AllowedError>
  Estimate estimate(const AllowedError& allowedError) {
    for (std::uint32_t i = 0; i < kStart; ++i) {
      for (std::uint32_t j = 0; j < kStart; ++j) add(0, i, j);
    }
    sample();
    Estimate e = totals();
    if (e.fraction == 0 || e.fraction == 1) return e;  // the start's points agree: no edge taken to cross
    for (int round = 0; round < kRounds; ++round) {
      while (e.standardError * AccuracySettings::kCoverage > allowedError(e.fraction) && refine()) e = totals();
      if (!resampleLeaves()) break;
      e = totals();
      if (e.standardError * AccuracySettings::kCoverage <= allowedError(e.fraction)) break;
    }
    return e;
  }

 private:
  static constexpr std::uint32_t kStart = kLitFractionStartPoints;
  static constexpr int kRounds = 5;
  static constexpr int kMaxLevel = 6;  // kStart << kMaxLevel == kLitFractionMaxPoints
  static_assert((kLitFractionStartPoints << kMaxLevel) == kLitFractionMaxPoints);

  static std::uint64_t key(int level, std::uint32_t i, std::uint32_t j) {
    return (std::uint64_t(level) << 48) | (std::uint64_t(i) << 24) | j;
  }
  double area(const Stratum& st) const {
    const double n = double(kStart << st.level);
    return 1 / (n * n);
  }

  void add(int level, std::uint32_t i, std::uint32_t j) {
    const auto k = static_cast<std::uint32_t>(s_.strata.size());
    s_.fresh.push_back(k);
    if (level > 0) s_.indexOf.set(key(level, i, j), k);
    s_.strata.push_back({i, j, static_cast<std::uint8_t>(level), 0, true});
  }

  double random() { return (splitMix64Hash(stream_++) >> 11) * 0x1.0p-53; }

  // Two uniform points in each fresh stratum, one in each half along r2, and how many of
  // them the sun reaches.
  void sample() {
    s_.origins.clear();
    for (std::uint32_t k : s_.fresh) {
      const Stratum& st = s_.strata[k];
      const double n = double(kStart << st.level);
      for (int p = 0; p < 2; ++p) {
        const double r1 = (st.i + random()) / n, r2 = (st.j + 0.5 * (p + random())) / n;
        s_.origins.push_back(pointAt(triangle_, r1, r2));
      }
    }
    const std::size_t n = s_.origins.size();
    s_.directions.assign(n, towardSun_);
    s_.occluded.resize(n);
    tracer_.occluded(s_.origins.data(), s_.directions.data(), n, std::numeric_limits<float>::infinity(),
                     s_.occluded.data());
    rays_ += n;
    for (std::size_t q = 0; q < s_.fresh.size(); ++q) {
      s_.strata[s_.fresh[q]].lit = static_cast<std::uint8_t>(2 - s_.occluded[2 * q] - s_.occluded[2 * q + 1]);
    }
  }

  Estimate totals() const {
    Estimate e;
    double variance = 0;
    for (const Stratum& st : s_.strata) {
      if (!st.leaf) continue;
      const double a = area(st);
      e.fraction += a * 0.5 * st.lit;
      if (st.lit == 1) variance += 0.25 * a * a;  // a² (y1 − y2)²/4
    }
    e.fraction = std::clamp(e.fraction, 0.0, 1.0);
    e.standardError = std::sqrt(variance);
    e.rays = rays_;
    return e;
  }

  // The stratum at (level, i, j) or its nearest ancestor; kNone outside the square.
  std::uint32_t sampledNear(int level, long i, long j) const {
    const long n = long(kStart) << level;
    if (i < 0 || j < 0 || i >= n || j >= n) return kNone;
    for (int l = level; l > 0; --l, i >>= 1, j >>= 1) {
      if (const std::uint32_t* k = s_.indexOf.find(key(l, std::uint32_t(i), std::uint32_t(j)))) return *k;
    }
    return static_cast<std::uint32_t>(i * kStart + j);  // the start's strata come first, row by row
  }

  void mark(std::uint32_t k) {
    Stratum& st = s_.strata[k];
    if (!st.leaf || st.level >= kMaxLevel || s_.strata.size() + 4 * s_.split.size() >= kLitFractionMaxStrata) return;
    st.leaf = false;
    s_.split.push_back(k);
  }

  // Splits the leaves that are mixed or next to a leaf lit differently; false when none.
  // Only the strata sampled last can have changed: a leaf left unsplit before is still
  // within the limits or at them.
  bool refine() {
    s_.split.clear();
    for (std::uint32_t k : s_.fresh) {
      const Stratum st = s_.strata[k];
      if (!st.leaf) continue;
      if (st.lit == 1) mark(k);
      for (const auto& [di, dj] : {std::pair{-1L, 0L}, {1L, 0L}, {0L, -1L}, {0L, 1L}}) {
        const std::uint32_t other = sampledNear(st.level, long(st.i) + di, long(st.j) + dj);
        if (other == kNone || s_.strata[other].lit == st.lit) continue;
        mark(k);
        if (s_.strata[other].leaf) mark(other);
      }
    }
    if (s_.split.empty()) return false;
    s_.fresh.clear();
    for (std::uint32_t k : s_.split) {
      const Stratum parent = s_.strata[k];
      for (std::uint32_t di = 0; di < 2; ++di) {
        for (std::uint32_t dj = 0; dj < 2; ++dj) add(parent.level + 1, 2 * parent.i + di, 2 * parent.j + dj);
      }
    }
    sample();
    return true;
  }

  bool resampleLeaves() {
    s_.fresh.clear();
    for (std::uint32_t k = 0; k < s_.strata.size(); ++k) {
      if (s_.strata[k].leaf) s_.fresh.push_back(k);
    }
    sample();
    return !s_.fresh.empty();
  }

  static constexpr std::uint32_t kNone = ~0u;
  const RayTracer& tracer_;
  const Triangle& triangle_;
  Vec3f towardSun_;
  std::uint64_t stream_;
  std::uint64_t rays_ = 0;
  StrataScratch& s_;
};

}  // namespace

LitFractionSummary averageOverShadowEdges(const Scene& scene, const RayTracer& tracer, WorkRange work,
                                          const std::vector<std::uint32_t>& candidates, double tolerance,
                                          const std::vector<double>& darkFloor, SpectralField& E_dir,
                                          SpectralField& E_dir_err, StageStats& stats) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t f = work.begin; f < work.end; ++f) std::fill_n(E_dir_err.row(f), E_dir_err.channels(), 0.f);
  LitFractionSummary summary;
  if (scene.sun.zenith_rad >= kPi / 2) return summary;
  const Vec3d s = scene.sun.towardSun();
  const Vec3f towardSun(static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.z));
  const std::vector<double>& E0 = scene.atmosphere->extraterrestrialIrradiance();
  const std::vector<double> tau_d = scene.atmosphere->directTransmittance(scene.sun.zenith_rad);
  const std::size_t channels = E_dir.channels();
  struct Totals {
    std::uint64_t rays = 0, cut = 0, above = 0;
    double largest = 0, squares = 0;
  };
  tbb::combinable<Totals> totals;
  tbb::enumerable_thread_specific<StrataScratch> scratch;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Totals& total = totals.local();
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t f = candidates[i];
      const double cosine = scene.facets.normal[f] ^ towardSun;
      if (!work.contains(f) || !scene.facets.valid[f] || cosine <= 0) continue;
      const Triangle t = triangleOf(scene, f);
      // The error F may have at a given F: the tolerance of each channel's reference, as F.
      const auto allowed = [&](double F) {
        double error = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < channels; ++c) {
          const double full = tau_d[c] * E0[c] * cosine;  // (2) with F = 1
          if (full > 0) error = std::min(error, tolerance * std::max(full * F, darkFloor[c]) / full);
        }
        return error;
      };
      AdaptiveLitFraction fraction(tracer, t, towardSun, splitMix64Hash(f * 0x9e3779b97f4a7c15ull), scratch.local());
      const Estimate e = fraction.estimate(allowed);
      total.rays += e.rays;
      double relative = 0;
      for (std::size_t c = 0; c < channels; ++c) {
        const double full = tau_d[c] * E0[c] * cosine;
        const double reference = std::max(full * e.fraction, darkFloor[c]);
        if (reference > 0)
          relative = std::max(relative, AccuracySettings::kCoverage * e.standardError * full / reference);
      }
      if (e.fraction > 0 && e.fraction < 1) ++total.cut;
      for (std::size_t c = 0; c < channels; ++c) {
        const double full = tau_d[c] * E0[c] * cosine;
        E_dir.row(f)[c] = static_cast<float>(full * e.fraction);  // (2), area-averaged F
        E_dir_err.row(f)[c] = static_cast<float>(AccuracySettings::kCoverage * e.standardError * full);
      }
      total.above += relative > tolerance;
      total.largest = std::max(total.largest, relative);
      total.squares += relative * relative;
    }
  });
  Totals all;
  totals.combine_each([&](const Totals& t) {
    all.rays += t.rays;
    all.cut += t.cut;
    all.above += t.above;
    all.largest = std::max(all.largest, t.largest);
    all.squares += t.squares;
  });
  summary.facetsCut = all.cut;
  summary.aboveTolerance = all.above;
  summary.largest = all.largest;
  summary.rms = all.cut ? std::sqrt(all.squares / all.cut) : 0;
  summary.rays = all.rays;
  stats.rays += all.rays;
  stats.seconds += secondsSince(start);
  return summary;
}

}  // namespace plenoscene
