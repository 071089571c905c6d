#include "irradiance/lit_fraction.h"

#include "core/split_mix.h"
#include "core/units.h"
#include "core/wall_clock.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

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

// Lit (1) or not (0) at each origin toward the sun.
void litAt(const RayTracer& tracer, const Vec3f& towardSun, const std::vector<Vec3f>& origins,
           std::vector<std::uint8_t>& lit) {
  const std::vector<Vec3f> directions(origins.size(), towardSun);
  std::vector<std::uint8_t> occluded(origins.size());
  tracer.occluded(origins.data(), directions.data(), origins.size(), std::numeric_limits<float>::infinity(),
                  occluded.data());
  lit.resize(origins.size());
  for (std::size_t k = 0; k < origins.size(); ++k) lit[k] = !occluded[k];
}

struct Estimate {
  double fraction = 0, standardError = 0;
  std::uint64_t rays = 0;
};

// F from n × n stratified points; collapsed pairs of strata along r2 give the variance.
Estimate stratifiedFraction(const RayTracer& tracer, const Triangle& t, const Vec3f& towardSun, int n,
                            std::uint64_t stream) {
  std::vector<Vec3f> origins;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = (splitMix64Hash(stream++) >> 11) * 0x1.0p-53, v = (splitMix64Hash(stream++) >> 11) * 0x1.0p-53;
      origins.push_back(pointAt(t, (i + u) / n, (j + v) / n));
    }
  }
  std::vector<std::uint8_t> lit;
  litAt(tracer, towardSun, origins, lit);
  Estimate e;
  e.rays = origins.size();
  const double w = 1.0 / (double(n) * n);
  double variance = 0;
  for (std::size_t k = 0; k < lit.size(); k += 2) {
    e.fraction += w * (lit[k] + lit[k + 1]);
    const double d = w * (double(lit[k]) - lit[k + 1]);
    variance += d * d;  // a pair of strata of weight 2w as one: (2w)²·(y1 − y2)²/4
  }
  e.standardError = std::sqrt(variance);
  return e;
}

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
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Totals& total = totals.local();
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t f = candidates[i];
      const double cosine = scene.facets.normal[f] ^ towardSun;
      if (!work.contains(f) || !scene.facets.valid[f] || cosine <= 0) continue;
      const Triangle t = triangleOf(scene, f);
      Estimate e;
      double relative = 0;
      for (int n = kLitFractionStartPoints; n <= kLitFractionMaxPoints; n *= 2) {
        e = stratifiedFraction(tracer, t, towardSun, n, splitMix64Hash(f * 0x9e3779b97f4a7c15ull + n));
        total.rays += e.rays;
        if (n == kLitFractionStartPoints && (e.fraction == 0 || e.fraction == 1)) break;  // no shadow edge found
        relative = 0;
        for (std::size_t c = 0; c < channels; ++c) {
          const double full = tau_d[c] * E0[c] * cosine;  // (2) with F = 1
          const double reference = std::max(full * e.fraction, darkFloor[c]);
          if (reference > 0)
            relative = std::max(relative, AccuracySettings::kCoverage * e.standardError * full / reference);
        }
        if (relative <= tolerance) break;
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
