#include "irradiance/stratified_sky_irradiance.h"

#include "core/local_frame.h"
#include "core/progress.h"
#include "core/split_mix.h"
#include "core/units.h"
#include "core/wall_clock.h"
#include "irradiance/open_irradiance.h"
#include "irradiance/open_sky_integral.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace plenoscene {

SkyErrorControl SkyErrorControl::of(const Scene& scene) {
  SkyErrorControl c;
  c.tolerance = scene.sky.tolerance > 0 ? scene.sky.tolerance : scene.accuracy.componentShare();
  for (double E : openHorizontalIrradiance(scene)) c.darkFloor.push_back(AccuracySettings::kDarkFloor * E);
  c.zenithStrata = scene.sky.zenithStrata;
  c.maxDepth = scene.sky.maxDepth;
  c.seed = scene.sky.seed;
  return c;
}

namespace {

constexpr double kCoverage = 2;  // E_sky_err = 2σ: ≈ 95 % of a normal error
constexpr int kRounds = 3;       // of refinement and resampling

struct Stratum {
  int level;
  std::uint32_t i, j;  // in the level's grid of (n1·2^level) × (4 n1·2^level) strata
  int hidden;          // how many of its two points geometry hides from the sky (0, 1, 2)
  bool decided;        // its points decided that it is not split: they are biased, and resampled
};

// A direction whose visibility is already known (a lattice node of formula 13).
struct Hint {
  double u1, u2;
  bool hidden;
};

// Per-thread scratch of one facet.
struct Scratch {
  std::vector<Stratum> leaves, next;
  std::vector<float> values, nextValues;  // [leaf · 2C + point · C + c]: (1 − V) times the stratum's mean Ls
  std::vector<char> divided;              // per leaf: split at this step
  std::unordered_map<std::uint64_t, int> hiddenAt;  // every stratum sampled, by key(level, i, j)
  Vec3f openNormal{0, 0, 0};                        // E_open of the last normal seen
  std::vector<double> open;
  std::vector<Vec3d> directions_d;
  std::vector<Vec3f> directions;
  std::vector<std::uint32_t> rayOfPoint;  // per new point: its ray, or ~0 when the sky does not cover it
  std::vector<std::uint8_t> occluded;
  std::unique_ptr<SkyAccumulator> accumulator;
  FilteredRays filtered;
  std::vector<Hint> hints;
  std::unordered_map<std::uint64_t, std::size_t> leafAt;  // leaf index by key(level, i, j)
  std::vector<float> meanLs;
};

std::uint64_t key(int level, std::uint32_t i, std::uint32_t j) {
  return (std::uint64_t(level) << 56) | (std::uint64_t(i) << 28) | j;
}

struct FacetResult {
  double relative = 0;  // largest over channels of err / reference
  std::uint64_t rays = 0, directions = 0;
};

class FacetSky {
 public:
  FacetSky(const Scene& scene, const RayTracer& tracer, const SkyErrorControl& control, const RayFilter* filter,
           const KnownVisibility* hints)
      : scene_(scene), tracer_(tracer), control_(control), filter_(filter), hints_(hints),
        sky_(scene.atmosphere->sky()), channels_(scene.grid.size()), openSky_(sky_, channels_) {}

  FacetResult compute(std::size_t f, const float* E_dir, float* E, float* err, Scratch& s) const {
    const FacetTable& facets = scene_.facets;
    Facet facet{f, LocalFrame::fromNormal(Vec3d(facets.normal[f].x, facets.normal[f].y, facets.normal[f].z)),
                rayOriginAbove(facets, f), splitMix64Hash(control_.seed ^ splitMix64Hash(f + 1)), 0};
    facet.azimuthShift = random(facet);
    collectHints(facet, s);
    FacetResult result;
    if (s.open.size() != channels_ || s.openNormal != facets.normal[f]) {
      s.open.resize(channels_);
      s.openNormal = facets.normal[f];
      openSky_.irradiance(facet.frame.normal, s.open.data());
    }
    s.leaves.clear();
    s.values.clear();
    s.hiddenAt.clear();
    s.meanLs.resize(channels_);
    for (std::uint32_t i = 0; i < std::uint32_t(control_.zenithStrata); ++i) {
      for (std::uint32_t j = 0; j < std::uint32_t(4 * control_.zenithStrata); ++j) {
        s.leaves.push_back({0, i, j, 0, false});
      }
    }
    s.values.resize(s.leaves.size() * 2 * channels_);
    sample(facet, s, s.leaves, s.values, 0, result);
    std::vector<double> sum(channels_), variance(channels_), reference(channels_);
    // Refine while the estimate exceeds the tolerance; then resample the leaves kept by a
    // decision and, if that reveals more variance, refine again (a few rounds at most).
    result.relative = estimate(s, E_dir, sum, variance, reference);
    for (int round = 0; round < kRounds; ++round) {
      // Within the tolerance, strata a lattice node contradicts are still split: their
      // points may have missed an occluder the node has seen.
      while (refine(facet, s, reference, result, result.relative <= control_.tolerance)) {
        result.relative = estimate(s, E_dir, sum, variance, reference);
      }
      if (!resampleDecided(facet, s, result)) break;
      result.relative = estimate(s, E_dir, sum, variance, reference);
      if (result.relative <= control_.tolerance) break;
    }
    for (std::size_t c = 0; c < channels_; ++c) {
      E[c] = static_cast<float>(sum[c]);
      err[c] = static_cast<float>(kCoverage * std::sqrt(variance[c]));
    }
    return result;
  }

 private:
  struct Facet {
    std::size_t index;
    LocalFrame frame;
    Vec3f origin;
    std::uint64_t stream;
    std::uint64_t draws;
    double azimuthShift = 0;
  };

  static double random(Facet& facet) { return (splitMix64Hash(facet.stream + facet.draws++) >> 11) * 0x1.0p-53; }

  int zenithCount(int level) const { return control_.zenithStrata << level; }
  int azimuthCount(int level) const { return 4 * control_.zenithStrata << level; }
  double area(int level) const { return 1.0 / (double(zenithCount(level)) * azimuthCount(level)); }

  // Two uniform points in each stratum of `strata` (from index `first`): (1 − V) times the
  // stratum's mean Ls into `values`, how many geometry hides into Stratum::hidden and hiddenAt.
  void sample(Facet& facet, Scratch& s, std::vector<Stratum>& strata, std::vector<float>& values, std::size_t first,
              FacetResult& result) const {
    const std::size_t points = 2 * (strata.size() - first);
    s.directions_d.resize(points);
    s.directions.resize(points);
    s.rayOfPoint.resize(points);
    s.occluded.resize(points);
    std::size_t rays = 0;
    for (std::size_t p = 0; p < points; ++p) {
      const Stratum& st = strata[first + p / 2];
      // One point in each half of the stratum (split in azimuth): the pair's variance
      // estimate below is then that of collapsed strata, an overestimate (Cochran §5A.11).
      const double u1 = (st.i + random(facet)) / zenithCount(st.level);
      const double u2 = (st.j + 0.5 * (p % 2 + random(facet))) / azimuthCount(st.level);
      const Vec3d d = pointAt(facet, u1, u2);
      s.rayOfPoint[p] = ~0u;
      if (!sky_.covers(d)) continue;
      s.rayOfPoint[p] = static_cast<std::uint32_t>(rays);
      s.directions_d[rays] = d;
      s.directions[rays++] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
    }
    result.rays += occludedFromFacet(tracer_, filter_, facet.index, facet.origin, s.directions.data(), rays,
                                     std::numeric_limits<float>::infinity(), s.occluded.data(), s.filtered);
    result.directions += points;
    for (std::size_t p = 0; p < points; p += 2) {
      Stratum& st = strata[first + p / 2];
      const auto hidden = [&](std::size_t q) { return s.rayOfPoint[q] != ~0u && s.occluded[s.rayOfPoint[q]]; };
      const bool first_hidden = hidden(p), second_hidden = hidden(p + 1);
      st.hidden = first_hidden + second_hidden;
      s.hiddenAt[key(st.level, st.i, st.j)] = st.hidden;
      float* y = &values[(2 * first + p) * channels_];
      std::fill_n(y, 2 * channels_, 0.f);
      if (st.hidden == 0) continue;
      meanRadiance(facet, st, s, s.meanLs.data());
      if (first_hidden) std::copy_n(s.meanLs.data(), channels_, y);
      if (second_hidden) std::copy_n(s.meanLs.data(), channels_, y + channels_);
    }
  }

  // The mean of Ls over the stratum (zero where the sky model has none) by the 2 × 2
  // Gauss–Legendre rule in (u1, u2): what a hidden point stands for. The points decide how
  // much of the stratum is hidden, the rule how bright its sky is, so a fully hidden
  // stratum costs no variance however steeply Ls varies across it (the circumsolar sky).
  void meanRadiance(const Facet& facet, const Stratum& st, Scratch& s, float* out) const {
    constexpr double kGauss[2] = {0.5 - 0.5 / 1.7320508075688772, 0.5 + 0.5 / 1.7320508075688772};
    Vec3d directions[4];
    double weights[4];
    std::uint8_t open[4] = {0, 0, 0, 0};
    std::size_t n = 0;
    for (double a : kGauss) {
      for (double b : kGauss) {
        const Vec3d d = pointAt(facet, (st.i + a) / zenithCount(st.level), (st.j + b) / azimuthCount(st.level));
        if (!sky_.covers(d)) continue;
        directions[n] = d;
        weights[n++] = 0.25;
      }
    }
    s.accumulator->addVisible(directions, weights, open, n);
    s.accumulator->finish(out);
  }

  // The world direction at (u1, u2) of the facet's square (Malley's mapping, φ0 applied).
  static Vec3d pointAt(const Facet& facet, double u1, double u2) {
    const double r = std::sqrt(u1), phi = 2 * kPi * (u2 + facet.azimuthShift);
    return facet.frame.worldFromLocal({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u1))});
  }

  // E_sky = E_open − hidden and its variance, per channel, and the reference of the
  // tolerance; returns the largest relative error.
  double estimate(const Scratch& s, const float* E_dir, std::vector<double>& sum, std::vector<double>& variance,
                  std::vector<double>& reference) const {
    totals(s, sum, variance);
    double relative = 0;
    for (std::size_t c = 0; c < channels_; ++c) {
      sum[c] = std::max(0.0, s.open[c] - sum[c]);
      reference[c] = std::max(double(E_dir[c]) + sum[c], control_.darkFloor[c]);
      if (reference[c] > 0) relative = std::max(relative, kCoverage * std::sqrt(variance[c]) / reference[c]);
    }
    return relative;
  }

  // Fresh points for the leaves whose points decided they are not split (conditioned on
  // that decision, their points are biased toward uniform strata); false when none.
  bool resampleDecided(Facet& facet, Scratch& s, FacetResult& result) const {
    s.next.clear();
    s.nextValues.clear();
    std::size_t kept = 0;
    for (std::size_t l = 0; l < s.leaves.size(); ++l) {
      if (s.leaves[l].decided) continue;
      s.next.push_back(s.leaves[l]);
      s.nextValues.insert(s.nextValues.end(), &s.values[2 * l * channels_], &s.values[2 * (l + 1) * channels_]);
      ++kept;
    }
    if (kept == s.leaves.size()) return false;
    for (const Stratum& st : s.leaves) {
      if (!st.decided) continue;
      s.next.push_back(st);
      s.next.back().decided = false;
    }
    s.nextValues.resize(s.next.size() * 2 * channels_);
    sample(facet, s, s.next, s.nextValues, kept, result);
    std::swap(s.leaves, s.next);
    std::swap(s.values, s.nextValues);
    return true;
  }

  // The hidden sky π∫∫(1 − V)·Ls and its variance over the leaves, per channel.
  void totals(const Scratch& s, std::vector<double>& sum, std::vector<double>& variance) const {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(variance.begin(), variance.end(), 0.0);
    for (std::size_t l = 0; l < s.leaves.size(); ++l) {
      const double w = kPi * area(s.leaves[l].level);
      const float* y1 = &s.values[2 * l * channels_];
      const float* y2 = y1 + channels_;
      for (std::size_t c = 0; c < channels_; ++c) {
        sum[c] += w * 0.5 * (double(y1[c]) + y2[c]);
        const double d = w * (double(y1[c]) - y2[c]);
        variance[c] += 0.25 * d * d;
      }
    }
  }

  // How many points geometry hides in the stratum at (level, i, j), from it or its nearest
  // sampled ancestor; -1 outside the square. Azimuth is periodic.
  int hiddenNear(const Scratch& s, int level, long i, long j) const {
    if (i < 0 || i >= zenithCount(level)) return -1;
    const long n2 = azimuthCount(level);
    j = ((j % n2) + n2) % n2;
    for (int l = level; l >= 0; --l, i >>= 1, j >>= 1) {
      const auto it = s.hiddenAt.find(key(l, std::uint32_t(i), std::uint32_t(j)));
      if (it != s.hiddenAt.end()) return it->second;
    }
    return -1;
  }

  // The lattice nodes of (13) whose visibility ray has been traced, at their (u1, u2) in
  // this facet's square, with whether geometry hides them.
  void collectHints(const Facet& facet, Scratch& s) const {
    s.hints.clear();
    if (!hints_) return;
    const SkyQuadrature& lattice = *hints_->lattice;
    for (std::size_t k = 0; k < lattice.size(); ++k) {
      const Vec3d& d = lattice.localDirections[k];
      if (!sky_.covers(facet.frame.worldFromLocal(d))) continue;
      double u2 = std::atan2(d.y, d.x) / (2 * kPi) - facet.azimuthShift;
      u2 -= std::floor(u2);
      s.hints.push_back({1 - d.z * d.z, u2, !hints_->visibility->visible(facet.index, k)});
    }
  }

  // Marks the leaves below maxDepth that a traced lattice node falls in and disagrees with
  // both their points.
  void markContradicted(Scratch& s, std::vector<char>& divided) const {
    s.leafAt.clear();
    for (std::size_t l = 0; l < s.leaves.size(); ++l)
      s.leafAt[key(s.leaves[l].level, s.leaves[l].i, s.leaves[l].j)] = l;
    for (const Hint& h : s.hints) {
      for (int level = 0; level < control_.maxDepth; ++level) {
        const auto i = static_cast<std::uint32_t>(h.u1 * zenithCount(level));
        const auto j = static_cast<std::uint32_t>(h.u2 * azimuthCount(level));
        const auto it = s.leafAt.find(key(level, i, j));
        if (it == s.leafAt.end()) continue;
        const Stratum& st = s.leaves[it->second];
        if (st.hidden != 1 && h.hidden != (st.hidden == 2)) divided[it->second] = 1;
        break;
      }
    }
  }

  // A uniform stratum next to one hidden differently.
  bool edgeAt(const Scratch& s, const Stratum& st) const {
    const long i = st.i, j = st.j;
    for (const auto& [di, dj] : {std::pair{-1L, 0L}, {1L, 0L}, {0L, -1L}, {0L, 1L}}) {
      const int other = hiddenNear(s, st.level, i + di, j + dj);
      if (other >= 0 && other != st.hidden) return true;  // hidden where its neighbour is not
    }
    return false;
  }

  // The leaf's variance relative to the variance the tolerance allows (the largest over
  // channels): the leaves' sum is ≤ 1 when the facet meets the tolerance.
  double normalisedVariance(const Scratch& s, std::size_t l, const std::vector<double>& reference) const {
    const double w = kPi * area(s.leaves[l].level);
    const float* y1 = &s.values[2 * l * channels_];
    double v = 0;
    for (std::size_t c = 0; c < channels_; ++c) {
      const double allowed = control_.tolerance * reference[c] / kCoverage;
      if (allowed <= 0) continue;
      const double d = w * (double(y1[c]) - y1[channels_ + c]);
      v = std::max(v, 0.25 * d * d / (allowed * allowed));
    }
    return v;
  }

  // Marks the leaves to split: with `contradictedOnly`, those a lattice node contradicts;
  // otherwise also the largest contributors to the variance, in order, until the rest
  // would meet a quarter of the tolerance's variance, and the uniform leaves whose
  // neighbour is hidden differently (an edge between points that may cross either).
  std::size_t chooseSplits(Scratch& s, const std::vector<double>& reference, bool contradictedOnly,
                           std::vector<char>& divided) const {
    const std::size_t L = s.leaves.size();
    divided.assign(L, 0);
    markContradicted(s, divided);
    std::vector<std::pair<double, std::size_t>> contributors;
    double total = 0;
    for (std::size_t l = 0; l < L; ++l) {
      const Stratum& st = s.leaves[l];
      if (st.level >= control_.maxDepth) continue;
      if (!contradictedOnly && st.hidden != 1 && edgeAt(s, st)) divided[l] = 1;
      if (contradictedOnly || st.hidden != 1) continue;
      const double v = normalisedVariance(s, l, reference);
      contributors.push_back({v, l});
      total += v;
    }
    std::sort(contributors.begin(), contributors.end(), std::greater<>());
    for (const auto& [v, l] : contributors) {
      if (total <= 0.25) break;
      divided[l] = 1;
      total -= 0.75 * v;  // a split stratum keeps about a quarter of its variance
    }
    return static_cast<std::size_t>(std::count(divided.begin(), divided.end(), 1));
  }

  // Splits the leaves chooseSplits marks, each into 2 × 2 with fresh points; false when none.
  bool refine(Facet& facet, Scratch& s, const std::vector<double>& reference, FacetResult& result,
              bool contradictedOnly) const {
    const std::size_t split = chooseSplits(s, reference, contradictedOnly, s.divided);
    s.next.clear();
    s.nextValues.clear();
    for (std::size_t l = 0; l < s.leaves.size(); ++l) {
      if (s.divided[l]) continue;
      s.next.push_back(s.leaves[l]);
      s.next.back().decided = true;
      s.nextValues.insert(s.nextValues.end(), &s.values[2 * l * channels_], &s.values[2 * (l + 1) * channels_]);
    }
    if (split == 0) return false;
    const std::size_t first = s.next.size();
    for (std::size_t l = 0; l < s.leaves.size(); ++l) {
      if (!s.divided[l]) continue;
      const Stratum& st = s.leaves[l];
      for (std::uint32_t di = 0; di < 2; ++di) {
        for (std::uint32_t dj = 0; dj < 2; ++dj)
          s.next.push_back({st.level + 1, 2 * st.i + di, 2 * st.j + dj, 0, false});
      }
    }
    s.nextValues.resize(s.next.size() * 2 * channels_);
    sample(facet, s, s.next, s.nextValues, first, result);
    std::swap(s.leaves, s.next);
    std::swap(s.values, s.nextValues);
    return true;
  }

  const Scene& scene_;
  const RayTracer& tracer_;
  const SkyErrorControl& control_;
  const RayFilter* filter_;
  const KnownVisibility* hints_;
  const SkyRadiance& sky_;
  std::size_t channels_;
  OpenSkyIntegral openSky_;
};

}  // namespace

SkyErrorSummary computeSkyIrradianceToTolerance(const Scene& scene, const RayTracer& tracer,
                                                const SkyErrorControl& control, WorkRange work, const RayFilter* filter,
                                                const SpectralField& E_dir, SpectralField& E_sky,
                                                SpectralField& E_sky_err, StageStats& stats, bool showProgress,
                                                const KnownVisibility* known) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  const FacetSky facetSky(scene, tracer, control, filter, known);
  tbb::enumerable_thread_specific<Scratch> scratch([&] {
    Scratch s;
    s.accumulator = scene.atmosphere->sky().makeAccumulator();
    return s;
  });
  struct Totals {
    std::uint64_t rays = 0, directions = 0, facets = 0, above = 0;
    double largest = 0, sumSquares = 0;
  };
  tbb::combinable<Totals> totals;
  std::vector<std::uint32_t> shortFacets;
  std::mutex shortMutex;
  Progress progress("sky", work.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(work.begin, work.end, 8), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    Scratch& s = scratch.local();
    Totals& t = totals.local();
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (!facets.valid[f]) {
        std::fill_n(E_sky.row(f), E_sky.channels(), 0.f);
        std::fill_n(E_sky_err.row(f), E_sky_err.channels(), 0.f);
        continue;
      }
      const FacetResult r = facetSky.compute(f, E_dir.row(f), E_sky.row(f), E_sky_err.row(f), s);
      t.rays += r.rays;
      t.directions += r.directions;
      ++t.facets;
      t.largest = std::max(t.largest, r.relative);
      t.sumSquares += r.relative * r.relative;
      if (r.relative > control.tolerance) {
        ++t.above;
        const std::lock_guard<std::mutex> lock(shortMutex);
        shortFacets.push_back(static_cast<std::uint32_t>(f));
      }
    }
    progress.add(range.size());
  });
  Totals all;
  totals.combine_each([&](const Totals& t) {
    all.rays += t.rays;
    all.directions += t.directions;
    all.facets += t.facets;
    all.above += t.above;
    all.largest = std::max(all.largest, t.largest);
    all.sumSquares += t.sumSquares;
  });
  std::sort(shortFacets.begin(), shortFacets.end());
  if (shortFacets.size() > 20) shortFacets.resize(20);
  SkyErrorSummary summary;
  summary.largest = all.largest;
  summary.rms = all.facets ? std::sqrt(all.sumSquares / all.facets) : 0;
  summary.facets = all.facets;
  summary.aboveTolerance = all.above;
  summary.shortFacets = shortFacets;
  summary.meanDirections = all.facets ? double(all.directions) / all.facets : 0;
  stats.name = "sky";
  stats.method = fmt::format(
      "error control: stratified pairs, {} x {} strata split 2 x 2 at visibility edges to depth {}, tolerance {:g}, "
      "rtcOccluded16",
      control.zenithStrata, 4 * control.zenithStrata, control.maxDepth, control.tolerance);
  stats.rays = all.rays;
  stats.raysSkipped = all.directions - all.rays;
  stats.errorEstimate = summary.largest;
  stats.errorMeaning = "largest E_sky_err (2 standard errors) relative to max(E_dir + E_sky, 5 % of open E_in)";
  stats.seconds = secondsSince(start);
  return summary;
}

}  // namespace plenoscene
