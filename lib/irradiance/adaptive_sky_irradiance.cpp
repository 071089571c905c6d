#include "irradiance/adaptive_sky_irradiance.h"

#include "core/error.h"
#include "core/local_frame.h"
#include "core/progress.h"
#include "core/units.h"
#include "irradiance/sky_quadrature.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace plenoscene {
// The types of AdaptiveSkyIntegrator::Impl's members: Impl has external linkage, so they may
// not live in an anonymous namespace.
namespace adaptive_sky {

// Corners on the facet's horizon are looked at from just inside the hemisphere, 0.057°
// above the facet's plane: the plane itself is the domain's boundary, not an edge.
constexpr double kHighestCornerZenith = kPi / 2 - 1e-3;

// V at the fine-lattice corners of one facet: open addressing with linear probing,
// emptied in O(1) per facet by a generation stamp. Values: 1 visible sky, 0 blocked or
// no sky, −1 unknown, −2 to be traced.
class CornerTable {
 public:
  CornerTable() { resize(1024); }
  void clear() {
    if (++generation_ == 0) {
      std::fill(stamps_.begin(), stamps_.end(), 0u);
      generation_ = 1;
    }
    count_ = 0;
  }
  std::int8_t& operator[](std::uint64_t key) {
    if (2 * (count_ + 1) > keys_.size()) grow();
    const std::size_t i = slot(key);
    if (stamps_[i] != generation_) {
      stamps_[i] = generation_, keys_[i] = key, values_[i] = -1;
      ++count_;
    }
    return values_[i];
  }

 private:
  std::size_t slot(std::uint64_t key) const {
    const std::size_t mask = keys_.size() - 1;
    std::size_t i = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 32) & mask;
    while (stamps_[i] == generation_ && keys_[i] != key) i = (i + 1) & mask;
    return i;
  }
  void resize(std::size_t size) {
    keys_.assign(size, 0);
    stamps_.assign(size, 0);
    values_.assign(size, 0);
  }
  void grow() {
    std::vector<std::uint64_t> keys;
    std::vector<std::int8_t> values;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (stamps_[i] == generation_) keys.push_back(keys_[i]), values.push_back(values_[i]);
    }
    resize(2 * keys_.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::size_t i = slot(keys[k]);
      stamps_[i] = generation_, keys_[i] = keys[k], values_[i] = values[k];
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> stamps_;
  std::vector<std::int8_t> values_;
  std::uint32_t generation_ = 1;
  std::size_t count_ = 0;
};

// Directions and weights for one sky accumulator (V is in the weights: nothing is left out).
struct Nodes {
  std::vector<Vec3d> directions;
  std::vector<double> weights;
  std::vector<std::uint8_t> noneLeftOut;
  void clear() { directions.clear(), weights.clear(); }
  void add(const Vec3d& d, double w) { directions.push_back(d), weights.push_back(w); }
  void sumInto(SkyAccumulator& a) {
    noneLeftOut.assign(directions.size(), 0);
    a.addVisible(directions.data(), weights.data(), noneLeftOut.data(), directions.size());
  }
};

}  // namespace adaptive_sky

using adaptive_sky::CornerTable;
using adaptive_sky::kHighestCornerZenith;
using adaptive_sky::Nodes;

std::string AdaptiveSkySettings::description() const {
  return fmt::format("cells {} x {}, depth {}, {} edge steps", zenithCells, azimuthCells, maxDepth, edgeSteps);
}

// Corners live on a fine lattice of n_θ·2^D × n_φ·2^D equal steps: index a along θ
// (0..A), b along φ (periodic, 0..B−1). Base corners sit in a dense table, finer ones in
// the CornerTable.
struct AdaptiveSkyIntegrator::Impl {
  struct Cell {
    std::int64_t a, b;  // lower corner on the fine lattice
    int level;          // 0: base cell; its side is 2^(D − level) fine steps
  };
  // A side of a mixed leaf whose corners differ: the edge crosses it at t ∈ (lo, hi),
  // t measured from the side's first corner, narrowed by bisection.
  struct Crossing {
    std::int64_t a, b;  // first corner (fine lattice)
    bool alongPhi;      // the side runs along φ from (a, b), else along θ
    std::int8_t firstValue;
    double lo = 0, hi = 1;
  };

  const Scene& scene;
  const RayTracer& tracer;
  const SkyRadiance& sky;
  std::size_t rings, sectors;
  int depth, shift;  // R = 2^shift fine steps per base cell side
  int edgeSteps;
  std::int64_t R, A, B;
  double stepTheta, stepPhi;                                    // rad per fine step
  std::vector<std::pair<double, double>> thetaTable, phiTable;  // sin, cos at half-steps
  std::vector<Vec3d> cornerDirections;                          // base corners, facet frame: (rings + 1) × sectors
  SkyQuadrature openRule;                // Gauss n_θ × n_φ, for the sky as if nothing blocked it
  std::vector<std::int8_t> baseCorners;  // 1 blocked, 0 not (sky or no sky), −1 unknown, −2 asked for
  CornerTable fineCorners;
  std::vector<Cell> cells, next, mixedLeaves;
  std::vector<Crossing> crossings;
  std::unordered_map<std::uint64_t, std::uint32_t> crossingOf;  // side key → index
  std::vector<std::uint32_t> tracedCrossing;
  std::vector<std::pair<std::int64_t, std::int64_t>> pending, traced;
  std::vector<Vec3f> rayDirections;
  std::vector<std::uint8_t> occluded;
  Nodes openNodes, blockedNodes;
  std::unique_ptr<SkyAccumulator> openSum, blockedSum;
  std::vector<float> blockedSpectrum;
  LocalFrame frame;

  Impl(const Scene& scene_, const RayTracer& tracer_, const AdaptiveSkySettings& settings)
      : scene(scene_), tracer(tracer_), sky(scene_.atmosphere->sky()) {
    if (settings.zenithCells < 1 || settings.azimuthCells < 1 || settings.maxDepth < 0 || settings.maxDepth > 20 ||
        settings.edgeSteps < 0 || settings.edgeSteps > 30) {
      throw InputError(
          fmt::format("adaptive sky rule: expected cells >= 1, a depth in [0, 20] and edge steps in [0, 30], got {}",
                      settings.description()));
    }
    rings = std::size_t(settings.zenithCells), sectors = std::size_t(settings.azimuthCells);
    depth = shift = settings.maxDepth;
    edgeSteps = settings.edgeSteps;
    R = std::int64_t{1} << shift, A = std::int64_t(rings) * R, B = std::int64_t(sectors) * R;
    stepTheta = kPi / 2 / double(A), stepPhi = 2 * kPi / double(B);
    if (A + B <= (std::int64_t{1} << 20)) {
      for (std::int64_t i = 0; i <= 2 * A; ++i) {
        const double theta = std::min(0.5 * double(i) * stepTheta, kHighestCornerZenith);
        thetaTable.emplace_back(std::sin(theta), std::cos(theta));
      }
      for (std::int64_t j = 0; j < 2 * B; ++j)
        phiTable.emplace_back(std::sin(0.5 * double(j) * stepPhi), std::cos(0.5 * double(j) * stepPhi));
    }
    for (std::size_t i = 0; i <= rings; ++i) {
      for (std::size_t j = 0; j < sectors; ++j)
        cornerDirections.push_back(cornerLocal(std::int64_t(i) * R, std::int64_t(j) * R));
    }
    openRule = SkyQuadrature::make(
        SkySampling::productRule(QuadratureRule::GaussLegendre, settings.zenithCells, settings.azimuthCells));
    baseCorners.resize((rings + 1) * sectors);
    openSum = sky.makeAccumulator();
    blockedSum = sky.makeAccumulator();
    blockedSpectrum.resize(scene.grid.size());
  }

  // Directions at half-steps of the fine lattice (corners and cell centres), from tables
  // of the sines and cosines when the lattice is small enough to tabulate.
  Vec3d halfStepLocal(std::int64_t twiceA, std::int64_t twiceB) const {
    if (twiceB >= 2 * B) twiceB -= 2 * B;
    if (thetaTable.empty()) {
      return directionFromAngles(std::min(0.5 * double(twiceA) * stepTheta, kHighestCornerZenith),
                                 0.5 * double(twiceB) * stepPhi);
    }
    const auto& [sinTheta, cosTheta] = thetaTable[std::size_t(twiceA)];
    const auto& [sinPhi, cosPhi] = phiTable[std::size_t(twiceB)];
    return {sinTheta * cosPhi, sinTheta * sinPhi, cosTheta};
  }
  Vec3d cornerLocal(std::int64_t a, std::int64_t b) const { return halfStepLocal(2 * a, 2 * b); }
  Vec3d centre(const Cell& c) const {
    const std::int64_t side = R >> c.level;
    return halfStepLocal(2 * c.a + side, 2 * c.b + side);
  }
  // ∫ cos θ sin θ dθ dφ over the cell, (3)–(5): ½ (sin²θ₁ − sin²θ₀) Δφ.
  double measure(const Cell& c) const {
    const std::int64_t side = R >> c.level;
    const double s0 = std::sin(double(c.a) * stepTheta), s1 = std::sin(double(c.a + side) * stepTheta);
    return 0.5 * (s1 * s1 - s0 * s0) * double(side) * stepPhi;
  }

  // b lies within one cell side of [0, B): a corner of a cell at the last azimuth wraps.
  std::int8_t& corner(std::int64_t a, std::int64_t b) {
    if (b >= B) b -= B;
    if (a == 0) return baseCorners[0];
    const std::int64_t fine = R - 1;
    if ((a & fine) == 0 && (b & fine) == 0)
      return baseCorners[std::size_t(a >> shift) * sectors + std::size_t(b >> shift)];
    return fineCorners[std::uint64_t(a) * std::uint64_t(B) + std::uint64_t(b)];
  }

  void request(std::int64_t a, std::int64_t b) {
    std::int8_t& v = corner(a, b);
    if (v != -1) return;
    v = -2;
    pending.emplace_back(a, b);
  }

  // Whether geometry hides the sky at every pending corner: no ray where the sky model has
  // no radiance.
  std::uint64_t tracePending(const Vec3f& origin) {
    rayDirections.clear();
    traced.clear();
    for (const auto& [a, b] : pending) {
      const bool base = (a & (R - 1)) == 0 && (b & (R - 1)) == 0;
      const Vec3d d = frame.worldFromLocal(
          base ? cornerDirections[std::size_t(a >> shift) * sectors + std::size_t(b >> shift)] : cornerLocal(a, b));
      if (!sky.covers(d)) {
        corner(a, b) = 0;
        continue;
      }
      rayDirections.emplace_back(float(d.x), float(d.y), float(d.z));
      traced.emplace_back(a, b);
    }
    occluded.resize(rayDirections.size());
    tracer.occludedFromPoint(origin, rayDirections.data(), rayDirections.size(), std::numeric_limits<float>::infinity(),
                             occluded.data());
    for (std::size_t k = 0; k < traced.size(); ++k) corner(traced[k].first, traced[k].second) = occluded[k] ? 1 : 0;
    pending.clear();
    return rayDirections.size();
  }

  // A hidden share of a last-level cell, with Ls at its centre, to be taken off the open sky.
  void addHidden(const Cell& cell, double share) {
    const Vec3d d = frame.worldFromLocal(centre(cell));
    if (sky.covers(d)) blockedNodes.add(d, -share * measure(cell));
  }

  // A cell whose corners agree is hidden or not. A hidden one is integrated by 2 × 2
  // Gauss–Legendre points on Ls cos θ sin θ (O(h⁴) per cell: near the sun, Ls is steep).
  void emit(const Cell& cell, const std::int8_t (&v)[4]) {
    if (v[0] != 1) return;
    const double side = double(R >> cell.level), offset = 0.5 * side * (1 - 1 / std::sqrt(3.0));
    const double halfTheta = 0.5 * side * stepTheta, halfPhi = 0.5 * side * stepPhi;
    for (double da : {offset, side - offset}) {
      const double theta = (double(cell.a) + da) * stepTheta;
      for (double db : {offset, side - offset}) {
        const Vec3d d = frame.worldFromLocal(directionFromAngles(theta, (double(cell.b) + db) * stepPhi));
        if (sky.covers(d)) blockedNodes.add(d, -halfTheta * halfPhi * std::cos(theta) * std::sin(theta));
      }
    }
  }

  // Sides of a last-level leaf (one fine step): 0 θ-side at b, 1 φ-side at a + 1,
  // 2 θ-side at b + 1, 3 φ-side at a — counter-clockwise in (θ, φ).
  std::uint64_t sideKey(std::int64_t a, std::int64_t b, bool alongPhi) const {
    if (b >= B) b -= B;
    return (std::uint64_t(a) * std::uint64_t(B) + std::uint64_t(b)) * 2 + (alongPhi ? 1 : 0);
  }
  struct SideStart {
    std::int64_t a, b;
    bool alongPhi;
  };
  static SideStart sideOf(const Cell& leaf, int k) {
    switch (k) {
      case 0: return {leaf.a, leaf.b, false};
      case 1: return {leaf.a + 1, leaf.b, true};
      case 2: return {leaf.a, leaf.b + 1, false};
      default: return {leaf.a, leaf.b, true};
    }
  }
  std::array<std::int8_t, 4> cornersOf(const Cell& leaf) {  // counter-clockwise from (a, b)
    return {corner(leaf.a, leaf.b), corner(leaf.a + 1, leaf.b), corner(leaf.a + 1, leaf.b + 1),
            corner(leaf.a, leaf.b + 1)};
  }
  Vec3d sidePoint(const Crossing& c, double t) const {
    const double a = double(c.a) + (c.alongPhi ? 0 : t), b = double(c.b) + (c.alongPhi ? t : 0);
    return directionFromAngles(std::min(a * stepTheta, kHighestCornerZenith), b * stepPhi);
  }

  // Where the edge crosses each side of the mixed leaves: `edgeSteps` bisection rays per
  // side, shared by the two leaves of a side, traced in one batch per step.
  std::uint64_t locateEdges(const Vec3f& origin) {
    for (const Cell& leaf : mixedLeaves) {
      const auto v = cornersOf(leaf);
      for (int k = 0; k < 4; ++k) {
        if (v[k] == v[(k + 1) % 4]) continue;
        const SideStart s = sideOf(leaf, k);
        const auto [it, added] = crossingOf.try_emplace(sideKey(s.a, s.b, s.alongPhi), std::uint32_t(crossings.size()));
        if (added) crossings.push_back({s.a, s.b, s.alongPhi, corner(s.a, s.b)});
      }
    }
    std::uint64_t rays = 0;
    for (int step = 0; step < edgeSteps; ++step) {
      rayDirections.clear();
      tracedCrossing.clear();
      for (std::size_t i = 0; i < crossings.size(); ++i) {
        Crossing& c = crossings[i];
        const double mid = 0.5 * (c.lo + c.hi);
        const Vec3d d = frame.worldFromLocal(sidePoint(c, mid));
        if (!sky.covers(d)) {
          (c.firstValue == 0 ? c.lo : c.hi) = mid;
          continue;
        }
        rayDirections.emplace_back(float(d.x), float(d.y), float(d.z));
        tracedCrossing.push_back(std::uint32_t(i));
      }
      occluded.resize(rayDirections.size());
      tracer.occludedFromPoint(origin, rayDirections.data(), rayDirections.size(),
                               std::numeric_limits<float>::infinity(), occluded.data());
      for (std::size_t k = 0; k < tracedCrossing.size(); ++k) {
        Crossing& c = crossings[tracedCrossing[k]];
        const double mid = 0.5 * (c.lo + c.hi);
        (std::int8_t(occluded[k] ? 1 : 0) == c.firstValue ? c.lo : c.hi) = mid;
      }
      rays += rayDirections.size();
    }
    return rays;
  }

  // A mixed leaf: its hidden part is the polygon of its hidden corners and the edge's
  // crossings, walked counter-clockwise in (θ, φ) (the shoelace area: the edge taken as
  // straight within the leaf).
  void emitMixed(const Cell& leaf) {
    const auto v = cornersOf(leaf);
    static constexpr double kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    double x[8], y[8];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      if (v[k] == 1) x[n] = kCorner[k][0], y[n++] = kCorner[k][1];
      if (v[k] == v[(k + 1) % 4]) continue;
      const SideStart s = sideOf(leaf, k);
      const Crossing& c = crossings[crossingOf.at(sideKey(s.a, s.b, s.alongPhi))];
      const double t = 0.5 * (c.lo + c.hi);
      const double along[4][2] = {{t, 0}, {1, t}, {t, 1}, {0, t}};  // the side's point at t from its first corner
      x[n] = along[k][0], y[n++] = along[k][1];
    }
    double area = 0;
    for (int i = 0; i < n; ++i) area += x[i] * y[(i + 1) % n] - x[(i + 1) % n] * y[i];
    addHidden(leaf, std::clamp(0.5 * std::abs(area), 0.0, 1.0));
  }

  // The open sky by the Gauss rule, its covered nodes in the same order for every facet
  // of one normal (a gridded sky then reuses its radiance lookups from facet to facet).
  void collectOpenSky() {
    openNodes.clear();
    for (std::size_t k = 0; k < openRule.size(); ++k) {
      const Vec3d d = frame.worldFromLocal(openRule.localDirections[k]);
      if (sky.covers(d)) openNodes.add(d, openRule.weights[k]);
    }
  }

  std::uint64_t integrate(std::size_t f, float* out) {
    const Vec3f& n = scene.facets.normal[f];
    frame = LocalFrame::fromNormal(Vec3d(n.x, n.y, n.z));
    const Vec3f origin = rayOriginAbove(scene.facets, f);
    std::fill(baseCorners.begin(), baseCorners.end(), std::int8_t{-1});
    blockedNodes.clear();
    fineCorners.clear();
    cells.clear();
    mixedLeaves.clear();
    crossings.clear();
    crossingOf.clear();
    for (std::size_t i = 0; i < rings; ++i) {
      for (std::size_t j = 0; j < sectors; ++j) cells.push_back({std::int64_t(i) * R, std::int64_t(j) * R, 0});
    }
    for (std::size_t i = 0; i <= rings; ++i) {
      for (std::size_t j = 0; j < sectors; ++j) request(std::int64_t(i) * R, std::int64_t(j) * R);
    }
    std::uint64_t rays = tracePending(origin);
    while (!cells.empty()) {
      next.clear();
      for (const Cell& cell : cells) {
        const std::int64_t side = R >> cell.level;
        const std::int8_t v[4] = {corner(cell.a, cell.b), corner(cell.a + side, cell.b), corner(cell.a, cell.b + side),
                                  corner(cell.a + side, cell.b + side)};
        const bool uniform = v[0] == v[1] && v[1] == v[2] && v[2] == v[3];
        if (uniform) {
          emit(cell, v);
          continue;
        }
        if (cell.level == depth) {
          mixedLeaves.push_back(cell);
          continue;
        }
        const std::int64_t half = side / 2;
        next.push_back({cell.a, cell.b, cell.level + 1});
        next.push_back({cell.a + half, cell.b, cell.level + 1});
        next.push_back({cell.a, cell.b + half, cell.level + 1});
        next.push_back({cell.a + half, cell.b + half, cell.level + 1});
        request(cell.a + half, cell.b);
        request(cell.a + half, cell.b + side);
        request(cell.a, cell.b + half);
        request(cell.a + side, cell.b + half);
        request(cell.a + half, cell.b + half);
      }
      rays += tracePending(origin);
      cells.swap(next);
    }
    rays += locateEdges(origin);
    for (const Cell& leaf : mixedLeaves) emitMixed(leaf);
    collectOpenSky();
    openNodes.sumInto(*openSum);        // (4), (5) with V = 1 ...
    blockedNodes.sumInto(*blockedSum);  // ... less Ls·cos θ dω where geometry hides the sky
    openSum->finish(out);
    blockedSum->finish(blockedSpectrum.data());
    for (std::size_t c = 0; c < blockedSpectrum.size(); ++c) out[c] += blockedSpectrum[c];
    return rays;
  }
};

AdaptiveSkyIntegrator::AdaptiveSkyIntegrator(const Scene& scene, const RayTracer& tracer,
                                             const AdaptiveSkySettings& settings)
    : impl_(std::make_unique<Impl>(scene, tracer, settings)) {}
AdaptiveSkyIntegrator::~AdaptiveSkyIntegrator() = default;
AdaptiveSkyIntegrator::AdaptiveSkyIntegrator(AdaptiveSkyIntegrator&&) noexcept = default;

std::uint64_t AdaptiveSkyIntegrator::integrate(std::size_t facet, float* out) { return impl_->integrate(facet, out); }

SpectralField computeAdaptiveSkyIrradiance(const Scene& scene, const RayTracer& tracer,
                                           const AdaptiveSkySettings& settings, StageStats& stats, bool showProgress) {
  const auto start = std::chrono::steady_clock::now();
  const FacetTable& facets = scene.facets;
  SpectralField E_sky("E_sky", "W m-2 nm-1", scene.grid, facets.size());
  stats.name = "sky (adaptive)";
  stats.method = settings.description() + ", rtcOccluded16";
  tbb::enumerable_thread_specific<AdaptiveSkyIntegrator> integrators(
      [&] { return AdaptiveSkyIntegrator(scene, tracer, settings); });
  tbb::combinable<std::uint64_t> rays([] { return std::uint64_t{0}; });
  Progress progress("sky (adaptive)", facets.size(), showProgress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 16), [&](const auto& range) {
    enableFlushToZeroForThisThread();
    AdaptiveSkyIntegrator& integrator = integrators.local();
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (facets.valid[f]) rays.local() += integrator.integrate(f, E_sky.row(f));
    }
    progress.add(range.size());
  });
  stats.rays = rays.combine(std::plus<>());
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return E_sky;
}

}  // namespace plenoscene
