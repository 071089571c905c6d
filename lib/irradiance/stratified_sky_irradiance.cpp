#include "irradiance/stratified_sky_irradiance.h"

#include "core/local_frame.h"
#include "core/progress.h"
#include "core/split_mix.h"
#include "core/stamped_hash_map.h"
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

constexpr int kRounds = 3;       // of refinement and resampling
constexpr std::uint32_t kNone = ~0u;

struct SinCos {
  double c, s;
};

// cos and sin of a + b.
SinCos rotated(const SinCos& a, const SinCos& b) { return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s}; }

// cos and sin of |x| ≤ π/4 by their Taylor series to x¹⁰ and x⁹ (remainders below 2e-9).
SinCos smallAngle(double x) {
  const double x2 = x * x;
  return {1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30 * (1 - x2 / 56 * (1 - x2 / 90)))),
          x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72))))};
}

// The strata of one level of the square: rows of u1 = sin²θ, columns of azimuth.
struct Level {
  std::uint32_t rows, columns;
  double area;        // of one stratum in the square
  double halfColumn;  // rad: half a column's azimuth
  std::vector<SinCos> columnCentre;           // azimuth of each column's centre, before the facet's shift
  std::vector<SinCos> rowCentre, rowCone;     // per row: θ at its middle; half-angle of a cone holding its strata
};

Level levelOf(std::uint32_t rows, std::uint32_t columns) {
  Level level{rows, columns, 1.0 / (double(rows) * columns), kPi / columns, {}, {}, {}};
  for (std::uint32_t j = 0; j < columns; ++j) {
    const double phi = 2 * kPi * (j + 0.5) / columns;
    level.columnCentre.push_back({std::cos(phi), std::sin(phi)});
  }
  for (std::uint32_t i = 0; i < rows; ++i) {
    const double low = std::asin(std::sqrt(double(i) / rows)), high = std::asin(std::sqrt(double(i + 1) / rows));
    const double middle = 0.5 * (low + high);
    // From the centre to any point of a stratum: along its meridian, then along its parallel.
    const double cone = std::min(kPi, 0.5 * (high - low) + std::sin(high) * level.halfColumn + 1e-9);
    level.rowCentre.push_back({std::cos(middle), std::sin(middle)});
    level.rowCone.push_back({std::cos(cone), std::sin(cone)});
  }
  return level;
}

struct Stratum {
  std::uint32_t i, j;  // in its level's rows and columns
  std::uint8_t level;
  std::uint8_t hidden;  // how many of its two points geometry hides from the sky (0, 1, 2)
  bool open;            // no cone of possible occluders meets it: exactly open, no points
  bool leaf;
  bool edge;          // uniform, next to a stratum hidden differently
  bool contradicted;  // a traced lattice node in it disagrees with both its points
  std::uint32_t radiance;  // offset of its mean Ls in Scratch::radiance, or kNone

  bool mixed() const { return hidden == 1; }
};

// A direction whose visibility is already known (a lattice node of formula 13).
struct Hint {
  double u1, u2;
  bool hidden;
};

std::uint64_t key(int level, std::uint32_t i, std::uint32_t j) {
  return (std::uint64_t(level) << 56) | (std::uint64_t(i) << 28) | j;
}

// Strata of one 4 × 4 block of a level get 16 consecutive slots: neighbours share cache lines.
struct StratumHash {
  std::uint64_t operator()(std::uint64_t k) const {
    constexpr std::uint64_t kLow = (3ull << 28) | 3ull;
    const std::uint64_t block = splitMix64Hash(k & ~kLow);
    return (block << 4) | ((k >> 26) & 12) | (k & 3);
  }
};

// Per-thread scratch of one facet.
struct Scratch {
  std::vector<Stratum> strata;  // every stratum of the facet's tree; the leaves partition the square
  StampedHashMap<StratumHash> indexOf;  // stratum by key(level, i, j), above level 0
  std::vector<std::uint32_t> fresh, mixed, pending, split;
  std::vector<std::pair<double, std::uint32_t>> contributors;
  std::vector<float> radiance;  // mean Ls of the strata with a hidden point, C floats each
  std::vector<double> hidden, variance, sum, reference;  // per channel
  Vec3f openNormal{0, 0, 0};                           // E_open of the last normal seen
  std::vector<double> open;
  std::vector<Vec3f> directions;
  std::vector<std::uint32_t> rayOfPoint;  // per point: its ray, or kNone when the sky does not cover it
  std::vector<std::uint8_t> occluded;
  std::unique_ptr<SkyAccumulator> accumulator;
  FilteredRays filtered;
  std::vector<Hint> hints, unsortedHints;        // sorted by their cell of level 0
  std::vector<std::uint32_t> hintsFrom, filled;  // per cell of level 0: its first hint
  DirectionCone cones[RayFilter::kMaxCones];
  int coneCount = -1;  // -1: no bound on where occluders are
};

struct FacetResult {
  double relative = 0;  // largest over channels of err / reference
  std::uint64_t rays = 0, directions = 0;
};

class FacetSky {
 public:
  FacetSky(const Scene& scene, const RayTracer& tracer, const SkyErrorControl& control, const RayFilter* filter,
           const KnownVisibility* hints)
      : scene_(scene), tracer_(tracer), control_(control), filter_(filter), hints_(hints),
        sky_(scene.atmosphere->sky()), channels_(scene.grid.size()), openSky_(sky_, channels_) {
    const auto rows = static_cast<std::uint32_t>(control.zenithStrata);
    for (int l = 0; l <= control.maxDepth; ++l) levels_.push_back(levelOf(rows << l, (4 * rows) << l));
  }

  FacetResult compute(std::size_t f, const float* E_dir, float* E, float* err, Scratch& s) const {
    const FacetTable& facets = scene_.facets;
    Facet facet{f, LocalFrame::fromNormal(Vec3d(facets.normal[f].x, facets.normal[f].y, facets.normal[f].z)),
                rayOriginAbove(facets, f), splitMix64Hash(control_.seed ^ splitMix64Hash(f + 1)), 0, 0, {1, 0}};
    facet.azimuthShift = random(facet);
    facet.shift = {std::cos(2 * kPi * facet.azimuthShift), std::sin(2 * kPi * facet.azimuthShift)};
    s.coneCount = filter_ ? filter_->boundingCones(f, facet.origin, s.cones) : -1;
    if (s.open.size() != channels_ || s.openNormal != facets.normal[f]) {
      s.open.resize(channels_);
      s.openNormal = facets.normal[f];
      openSky_.irradiance(facet.frame.normal, s.open.data());
    }
    FacetResult result;
    if (s.coneCount == 0) {  // nothing above the facet's plane can hide its sky
      for (std::size_t c = 0; c < channels_; ++c) E[c] = static_cast<float>(s.open[c]), err[c] = 0;
      return result;
    }
    collectHints(facet, s);
    start(facet, s);
    sampleFresh(facet, s, result);
    // Refine while the estimate exceeds the tolerance; then resample the leaves, whose
    // points decided where to split and are biased by that, and, if the fresh points reveal
    // more variance, refine again (a few rounds at most).
    result.relative = estimate(s, E_dir);
    for (int round = 0; round < kRounds; ++round) {
      // Within the tolerance, strata a lattice node contradicts are still split: their
      // points may have missed an occluder the node has seen.
      while (refine(facet, s, result, result.relative <= control_.tolerance)) result.relative = estimate(s, E_dir);
      if (!resampleLeaves(facet, s, result)) break;
      result.relative = estimate(s, E_dir);
      if (result.relative <= control_.tolerance) break;
    }
    recomputeTotals(s);  // the running sums, free of the rounding of their updates
    result.relative = estimate(s, E_dir);
    for (std::size_t c = 0; c < channels_; ++c) {
      E[c] = static_cast<float>(s.sum[c]);
      err[c] = static_cast<float>(AccuracySettings::kCoverage * std::sqrt(s.variance[c]));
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
    double azimuthShift;  // φ0 / 2π
    SinCos shift;         // of φ0
  };

  static double random(Facet& facet) { return (splitMix64Hash(facet.stream + facet.draws++) >> 11) * 0x1.0p-53; }

  // The world direction at fractions (a, b) of a stratum's row and column (Malley's
  // mapping, φ0 applied).
  Vec3d pointAt(const Facet& facet, const Stratum& st, double a, double b) const {
    const Level& level = levels_[st.level];
    const double u1 = (st.i + a) / level.rows, r = std::sqrt(u1);
    const SinCos phi = rotated(rotated(level.columnCentre[st.j], facet.shift), smallAngle((2 * b - 1) * level.halfColumn));
    return facet.frame.worldFromLocal({r * phi.c, r * phi.s, std::sqrt(std::max(0.0, 1 - u1))});
  }

  // Whether a cone of possible occluders meets the stratum (cone against cone).
  bool mayBeHidden(const Facet& facet, const Scratch& s, const Stratum& st) const {
    if (s.coneCount < 0) return true;
    const Level& level = levels_[st.level];
    const SinCos theta = level.rowCentre[st.i], cone = level.rowCone[st.i];
    const SinCos phi = rotated(level.columnCentre[st.j], facet.shift);
    const Vec3d centre = facet.frame.worldFromLocal({theta.s * phi.c, theta.s * phi.s, theta.c});
    for (int k = 0; k < s.coneCount; ++k) {
      const DirectionCone& c = s.cones[k];
      // The cones meet when the angle between their axes is at most the sum of their half-angles.
      const SinCos sum = rotated(cone, {c.cosHalf, c.sinHalf});
      if (sum.s < 0 || (centre ^ c.axis) >= sum.c) return true;
    }
    return false;
  }

  void add(Scratch& s, int level, std::uint32_t i, std::uint32_t j) const {
    s.fresh.push_back(static_cast<std::uint32_t>(s.strata.size()));
    s.strata.push_back({i, j, static_cast<std::uint8_t>(level), 0, false, true, false, false, kNone});
  }

  // The strata of level 0, those no occluder can reach marked open.
  void start(const Facet& facet, Scratch& s) const {
    s.strata.clear();
    s.indexOf.clear();
    s.fresh.clear();
    s.mixed.clear();
    s.pending.clear();
    s.radiance.clear();
    s.hidden.assign(channels_, 0.0);
    s.variance.assign(channels_, 0.0);
    for (std::uint32_t i = 0; i < levels_[0].rows; ++i) {
      for (std::uint32_t j = 0; j < levels_[0].columns; ++j) add(s, 0, i, j);
    }
    markOpen(facet, s);
  }

  void markOpen(const Facet& facet, Scratch& s) const {
    for (std::uint32_t k : s.fresh) s.strata[k].open = !mayBeHidden(facet, s, s.strata[k]);
  }

  // Two uniform points in each fresh stratum that is not open, one in each half of its
  // azimuth (the pair's variance estimate is then that of collapsed strata, an overestimate:
  // Cochran §5A.11); their visibility, each stratum's mean Ls where a point is hidden, and
  // the strata's share of the totals. Then the edges and contradictions the fresh strata show.
  void sampleFresh(Facet& facet, Scratch& s, FacetResult& result) const {
    s.directions.clear();
    s.rayOfPoint.clear();
    for (std::uint32_t k : s.fresh) {
      const Stratum& st = s.strata[k];
      if (st.open) continue;
      for (int p = 0; p < 2; ++p) {
        const double a = random(facet);
        const Vec3d d = pointAt(facet, st, a, 0.5 * (p + random(facet)));
        s.rayOfPoint.push_back(sky_.covers(d) ? static_cast<std::uint32_t>(s.directions.size()) : kNone);
        if (s.rayOfPoint.back() != kNone) s.directions.push_back(toFloat(d));
      }
    }
    s.occluded.resize(s.directions.size());
    result.rays += occludedFromFacet(tracer_, filter_, facet.index, facet.origin, s.directions.data(),
                                     s.directions.size(), std::numeric_limits<float>::infinity(), s.occluded.data(),
                                     s.filtered);
    result.directions += s.rayOfPoint.size();
    std::size_t point = 0;
    const auto hidden = [&](std::size_t q) { return s.rayOfPoint[q] != kNone && s.occluded[s.rayOfPoint[q]]; };
    for (std::uint32_t k : s.fresh) {
      Stratum& st = s.strata[k];
      if (st.level > 0) s.indexOf.set(key(st.level, st.i, st.j), k);
      if (st.open) continue;
      st.hidden = static_cast<std::uint8_t>(hidden(point) + hidden(point + 1));
      point += 2;
      if (st.hidden > 0 && st.radiance == kNone) meanRadiance(facet, s, st);
      addToTotals(s, st, 1);
      if (st.mixed()) s.mixed.push_back(k);
    }
    for (std::uint32_t k : s.fresh) {
      markEdges(s, k);
      markContradicted(s, k);
    }
    s.fresh.clear();
  }

  // The mean of Ls over the stratum (zero where the sky model has none) by the 2 × 2
  // Gauss–Legendre rule in (u1, u2): what a hidden point stands for. The points decide how
  // much of the stratum is hidden, the rule how bright its sky is, so a fully hidden
  // stratum costs no variance however steeply Ls varies across it (the circumsolar sky).
  void meanRadiance(const Facet& facet, Scratch& s, Stratum& st) const {
    constexpr double kGauss[2] = {0.5 - 0.5 / 1.7320508075688772, 0.5 + 0.5 / 1.7320508075688772};
    Vec3d directions[4];
    const double weights[4] = {0.25, 0.25, 0.25, 0.25};
    const std::uint8_t open[4] = {0, 0, 0, 0};
    std::size_t n = 0;
    for (double a : kGauss) {
      for (double b : kGauss) {
        const Vec3d d = pointAt(facet, st, a, b);
        if (sky_.covers(d)) directions[n++] = d;
      }
    }
    st.radiance = static_cast<std::uint32_t>(s.radiance.size());
    s.radiance.resize(s.radiance.size() + channels_);
    s.accumulator->addVisible(directions, weights, open, n);
    s.accumulator->finish(&s.radiance[st.radiance]);
  }

  // The stratum's part of the hidden sky π∫∫(1 − V)·Ls and of its variance, times `sign`:
  // π a (y1 + y2)/2 and (π a)² (y1 − y2)²/4 with y = (1 − V)·(mean Ls).
  void addToTotals(Scratch& s, const Stratum& st, double sign) const {
    if (st.hidden == 0) return;
    const double w = kPi * levels_[st.level].area;
    const float* Ls = &s.radiance[st.radiance];
    for (std::size_t c = 0; c < channels_; ++c) {
      s.hidden[c] += sign * w * 0.5 * st.hidden * Ls[c];
      if (st.mixed()) s.variance[c] += sign * 0.25 * (w * Ls[c]) * (w * Ls[c]);
    }
  }

  void recomputeTotals(Scratch& s) const {
    s.hidden.assign(channels_, 0.0);
    s.variance.assign(channels_, 0.0);
    for (const Stratum& st : s.strata) {
      if (st.leaf) addToTotals(s, st, 1);
    }
  }

  // E_sky = E_open − hidden per channel into Scratch::sum, and the reference of the
  // tolerance; returns the largest relative error.
  double estimate(Scratch& s, const float* E_dir) const {
    s.sum.resize(channels_);
    s.reference.resize(channels_);
    double relative = 0;
    for (std::size_t c = 0; c < channels_; ++c) {
      s.variance[c] = std::max(0.0, s.variance[c]);
      s.sum[c] = std::max(0.0, s.open[c] - s.hidden[c]);
      s.reference[c] = std::max(double(E_dir[c]) + s.sum[c], control_.darkFloor[c]);
      if (s.reference[c] > 0) relative = std::max(relative, AccuracySettings::kCoverage * std::sqrt(s.variance[c]) / s.reference[c]);
    }
    return relative;
  }

  // The stratum at (level, i, j), or its nearest sampled ancestor; kNone outside the
  // square. Azimuth is periodic.
  std::uint32_t sampledNear(const Scratch& s, int level, long i, long j) const {
    if (i < 0 || i >= long(levels_[level].rows)) return kNone;
    const long n2 = levels_[level].columns;
    j = ((j % n2) + n2) % n2;
    for (int l = level; l > 0; --l, i >>= 1, j >>= 1) {
      if (const std::uint32_t* k = s.indexOf.find(key(l, std::uint32_t(i), std::uint32_t(j)))) return *k;
    }
    return static_cast<std::uint32_t>(i * levels_[0].columns + j);  // level 0 comes first, row by row
  }

  // The stratum next to stratum k by (di, dj) at its level, or the nearest sampled ancestor
  // of that cell: a sibling directly (the four children of a split are added in a row).
  std::uint32_t neighbour(const Scratch& s, std::uint32_t k, long di, long dj) const {
    const Stratum& st = s.strata[k];
    if (st.level > 0) {
      const long ci = long(st.i & 1) + di, cj = long(st.j & 1) + dj;
      if (ci >= 0 && ci < 2 && cj >= 0 && cj < 2) {
        const std::uint32_t first = k - 2 * (st.i & 1) - (st.j & 1);
        const Stratum& eldest = s.strata[first];
        if (eldest.level == st.level && eldest.i == (st.i & ~1u) && eldest.j == (st.j & ~1u)) return first + 2 * ci + cj;
      }
    }
    return sampledNear(s, st.level, long(st.i) + di, long(st.j) + dj);
  }

  bool splittable(const Stratum& st) const { return st.leaf && !st.open && st.level < control_.maxDepth; }

  // A uniform stratum next to one hidden differently lies on an edge that may pass between
  // its points: the fresh stratum and its neighbour are marked (whichever is uniform).
  void markEdges(Scratch& s, std::uint32_t k) const {
    const Stratum st = s.strata[k];
    for (const auto& [di, dj] : {std::pair{-1L, 0L}, {1L, 0L}, {0L, -1L}, {0L, 1L}}) {
      const std::uint32_t other = neighbour(s, k, di, dj);
      if (other == kNone || s.strata[other].hidden == st.hidden) continue;
      for (std::uint32_t side : {k, other}) {
        Stratum& marked = s.strata[side];
        if (!splittable(marked) || marked.mixed() || marked.edge) continue;
        marked.edge = true;
        s.pending.push_back(side);
      }
    }
  }

  // A traced lattice node in a uniform fresh stratum that disagrees with both its points.
  void markContradicted(Scratch& s, std::uint32_t k) const {
    Stratum& st = s.strata[k];
    if (!splittable(st) || st.mixed() || s.hintsFrom.empty()) return;
    const Level& level = levels_[st.level];
    const std::uint32_t cell = (st.i >> st.level) * levels_[0].columns + (st.j >> st.level);
    for (std::uint32_t h = s.hintsFrom[cell]; h < s.hintsFrom[cell + 1]; ++h) {
      const Hint& hint = s.hints[h];
      if (std::uint32_t(hint.u1 * level.rows) != st.i || std::uint32_t(hint.u2 * level.columns) != st.j) continue;
      if (hint.hidden == (st.hidden == 2)) continue;
      st.contradicted = true;
      s.pending.push_back(k);
      return;
    }
  }

  // The lattice nodes of (13) whose visibility ray has been traced, at their (u1, u2) in
  // this facet's square, with whether geometry hides them, sorted by their cell of level 0.
  void collectHints(const Facet& facet, Scratch& s) const {
    s.hints.clear();
    s.hintsFrom.clear();
    if (!hints_) return;
    const SkyQuadrature& lattice = *hints_->lattice;
    const Level& top = levels_[0];
    const auto cellOf = [&](const Hint& h) {
      return std::min(std::uint32_t(h.u1 * top.rows), top.rows - 1) * top.columns +
             std::min(std::uint32_t(h.u2 * top.columns), top.columns - 1);
    };
    s.unsortedHints.clear();
    for (std::size_t k = 0; k < lattice.size(); ++k) {
      const Vec3d& d = lattice.localDirections[k];
      if (!sky_.covers(facet.frame.worldFromLocal(d))) continue;
      double u2 = std::atan2(d.y, d.x) / (2 * kPi) - facet.azimuthShift;
      u2 -= std::floor(u2);
      s.unsortedHints.push_back({std::min(1 - d.z * d.z, 1 - 1e-12), std::min(u2, 1 - 1e-12),
                                 !hints_->visibility->visible(facet.index, k)});
    }
    // Counting sort by cell.
    s.hintsFrom.assign(top.rows * top.columns + 1, 0);
    for (const Hint& h : s.unsortedHints) ++s.hintsFrom[cellOf(h) + 1];
    for (std::size_t c = 1; c < s.hintsFrom.size(); ++c) s.hintsFrom[c] += s.hintsFrom[c - 1];
    s.hints.resize(s.unsortedHints.size());
    s.filled.assign(s.hintsFrom.begin(), s.hintsFrom.end() - 1);
    for (const Hint& h : s.unsortedHints) s.hints[s.filled[cellOf(h)]++] = h;
  }

  // The mixed leaf's variance relative to the variance the tolerance allows (the largest
  // over channels): the leaves' sum is ≤ 1 when the facet meets the tolerance.
  double normalisedVariance(const Scratch& s, const Stratum& st) const {
    const double w = kPi * levels_[st.level].area;
    const float* Ls = &s.radiance[st.radiance];
    double v = 0;
    for (std::size_t c = 0; c < channels_; ++c) {
      const double allowed = control_.tolerance * s.reference[c] / AccuracySettings::kCoverage;
      if (allowed > 0) v = std::max(v, 0.25 * (w * Ls[c]) * (w * Ls[c]) / (allowed * allowed));
    }
    return v;
  }

  void choose(Scratch& s, std::uint32_t k) const {
    s.strata[k].leaf = false;
    s.split.push_back(k);
  }

  // The leaves to split: with `contradictedOnly`, those a lattice node contradicts;
  // otherwise also the uniform leaves on an edge, and the largest contributors to the
  // variance, in order, until the rest would meet a quarter of the tolerance's variance.
  void chooseSplits(Scratch& s, bool contradictedOnly) const {
    s.split.clear();
    std::size_t kept = 0;
    for (std::uint32_t k : s.pending) {
      const Stratum& st = s.strata[k];
      if (!splittable(st) || !(st.edge || st.contradicted)) continue;
      if (st.contradicted || !contradictedOnly) choose(s, k);
      else s.pending[kept++] = k;
    }
    s.pending.resize(kept);
    if (contradictedOnly) return;
    s.contributors.clear();
    double total = 0;
    kept = 0;
    for (std::uint32_t k : s.mixed) {
      const Stratum& st = s.strata[k];
      if (!st.leaf || !st.mixed()) continue;
      s.mixed[kept++] = k;
      if (st.level >= control_.maxDepth) continue;
      const double v = normalisedVariance(s, st);
      s.contributors.push_back({v, k});
      total += v;
    }
    s.mixed.resize(kept);
    std::sort(s.contributors.begin(), s.contributors.end(), std::greater<>());
    for (const auto& [v, k] : s.contributors) {
      if (total <= 0.25) break;
      choose(s, k);
      total -= 0.75 * v;  // a split stratum keeps about a quarter of its variance
    }
  }

  // Splits the leaves chooseSplits marks, each into 2 × 2 with fresh points; false when none.
  bool refine(Facet& facet, Scratch& s, FacetResult& result, bool contradictedOnly) const {
    chooseSplits(s, contradictedOnly);
    if (s.split.empty()) return false;
    for (std::uint32_t k : s.split) {
      const Stratum parent = s.strata[k];
      addToTotals(s, parent, -1);
      for (std::uint32_t di = 0; di < 2; ++di) {
        for (std::uint32_t dj = 0; dj < 2; ++dj) add(s, parent.level + 1, 2 * parent.i + di, 2 * parent.j + dj);
      }
    }
    markOpen(facet, s);
    sampleFresh(facet, s, result);
    return true;
  }

  // Fresh points for every leaf that is not open; false when there is none.
  bool resampleLeaves(Facet& facet, Scratch& s, FacetResult& result) const {
    s.fresh.clear();
    s.mixed.clear();
    for (std::uint32_t k = 0; k < s.strata.size(); ++k) {
      Stratum& st = s.strata[k];
      if (!st.leaf || st.open) continue;
      addToTotals(s, st, -1);
      st.edge = st.contradicted = false;
      s.fresh.push_back(k);
    }
    s.pending.clear();
    if (s.fresh.empty()) return false;
    sampleFresh(facet, s, result);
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
  std::vector<Level> levels_;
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
