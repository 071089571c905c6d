#include "simulate/effects_planner.h"

#include "core/local_frame.h"
#include "core/units.h"
#include "irradiance/bounce_bounds.h"
#include "irradiance/cosine_weighted_lattice.h"
#include "irradiance/sky_quadrature.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

constexpr const char* kUnit = "W m-2 nm-1";

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json boundJson(const EffectBound& b) {
  return {{"W_m-2_nm-1", finiteOrNull(b.absolute)}, {"relative", finiteOrNull(b.relative)}, {"rigorous", b.rigorous}};
}

// Per channel, the largest of a + b over facets.
std::vector<double> largestSum(const SpectralField& a, const SpectralField& b) {
  using Largest = std::vector<double>;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, a.facetCount, 1024), Largest(a.channels(), 0.0),
      [&](const auto& range, Largest m) {
        for (std::size_t f = range.begin(); f != range.end(); ++f) {
          for (std::size_t c = 0; c < m.size(); ++c) m[c] = std::max(m[c], double(a.at(f, c)) + b.at(f, c));
        }
        return m;
      },
      [](Largest x, const Largest& y) {
        for (std::size_t c = 0; c < x.size(); ++c) x[c] = std::max(x[c], y[c]);
        return x;
      });
}

}  // namespace

// Counts, per thread, what a filter let through (a stage asks once per facet).
class EffectsPlanner::CountingFilter : public RayFilter {
 public:
  FilterCounts counts() const {
    FilterCounts total;
    for (const FilterCounts& c : counts_) {
      total.facetsTraced += c.facetsTraced, total.facetsSkipped += c.facetsSkipped;
      total.raysTraced += c.raysTraced, total.raysSkipped += c.raysSkipped;
    }
    return total;
  }

 protected:
  std::size_t counted(std::size_t selected, std::size_t count) const {
    FilterCounts& c = counts_.local();
    (selected > 0 ? c.facetsTraced : c.facetsSkipped) += 1;
    c.raysTraced += selected;
    c.raysSkipped += count - selected;
    return selected;
  }
  static std::size_t all(std::uint8_t value, std::size_t count, std::uint8_t* trace) {
    std::fill_n(trace, count, value);
    return value ? count : 0;
  }

 private:
  mutable tbb::enumerable_thread_specific<FilterCounts> counts_;
};

// Rays into a facet's upper hemisphere (sky view, gathering): none from a facet with an
// empty upper hemisphere; otherwise those that may meet a box of the geometry above it.
class EffectsPlanner::HemisphereFilter : public CountingFilter {
 public:
  HemisphereFilter(EffectMode mode, const OccluderBounds& bounds, const std::vector<std::uint8_t>& open,
                   const std::vector<std::uint8_t>& traceAll)
      : mode_(mode), bounds_(bounds), open_(open), traceAll_(traceAll) {}
  std::size_t select(std::size_t f, const Vec3f& origin, const Vec3f* directions, std::size_t count,
                     std::uint8_t* trace) const override {
    if (mode_ == EffectMode::On || (mode_ == EffectMode::Auto && traceAll_[f]))
      return counted(all(1, count, trace), count);
    if (mode_ == EffectMode::Off || open_[f]) return counted(all(0, count, trace), count);
    return counted(bounds_.above(f).mayBlock(origin, directions, count, trace), count);
  }
  int boundingCones(std::size_t f, const Vec3f& origin, DirectionCone* cones) const override {
    if (mode_ == EffectMode::On || (mode_ == EffectMode::Auto && traceAll_[f])) return -1;
    if (mode_ == EffectMode::Off || open_[f]) return 0;
    return bounds_.above(f).boundingCones(origin, cones);
  }

 private:
  EffectMode mode_;
  const OccluderBounds& bounds_;
  const std::vector<std::uint8_t>& open_;
  const std::vector<std::uint8_t>& traceAll_;
};

EffectsPlanner::EffectsPlanner(const Scene& scene) : scene_(scene), bounds_(scene.mesh, scene.facets) {
  const FacetTable& facets = scene.facets;
  const std::size_t n = facets.size();
  open_.assign(n, 1);
  mayBeShadowed_.assign(n, 0);
  traceAll_.assign(n, 0);
  viewBound_.assign(n, 0.f);
  const bool sunUp = scene.sun.zenith_rad < kPi / 2;
  const Vec3f towardSun = toFloat(scene.sun.towardSun());
  const CosineWeightedLattice probes(kProbeDirections);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
    Vec3f directions[kProbeDirections];
    std::uint8_t blocked[kProbeDirections];
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (!facets.valid[f]) continue;
      // A quick, loose search first: a superset of the boxes. When even it leaves the
      // hemisphere empty the facet is open; when it may block most of the probes, every ray
      // is traced and its view bound will do; otherwise the precise boxes filter the rays.
      OccluderSet set = bounds_.above(f, OccluderBounds::kCoarseBudget);
      if (set.empty()) continue;
      const Vec3f origin = rayOriginAbove(facets, f);
      probes.directionsFor(facets.normal[f], 0, f, directions);
      traceAll_[f] = set.mayBlock(origin, directions, kProbeDirections, blocked) > kTraceAllAbove;
      if (traceAll_[f] ? !bounds_.anyAbove(f) : (set = bounds_.above(f)).empty()) {
        traceAll_[f] = 0;
        continue;
      }
      open_[f] = 0;
      // With area-averaged shadow edges the test covers the rays from every point of the
      // facet (any of them may be cut); otherwise the centroid's ray, the one traced.
      mayBeShadowed_[f] = sunUp && (facets.normal[f] ^ towardSun) > 0 &&
                          (scene.accuracy.areaAveragedShadowEdges ? bounds_.mayShadowAnyPoint(f, origin, towardSun)
                                                                  : bounds_.mayBlock(f, origin, towardSun));
      const double bound = set.projectedSolidAngleBound(toDouble(facets.centroid_m[f]), toDouble(facets.normal[f]));
      viewBound_[f] = std::nextafter(static_cast<float>(bound), std::numeric_limits<float>::infinity());
    }
  });
  for (std::size_t f = 0; f < n; ++f) {
    openCount_ += facets.valid[f] && open_[f];
    sunFacingCount_ += sunUp && facets.valid[f] && (facets.normal[f] ^ towardSun) > 0;
    if (mayBeShadowed_[f] && scene.effects.shadows == EffectMode::Auto) {
      mayBeShadowedList_.push_back(static_cast<std::uint32_t>(f));
    }
  }
  const EffectsSettings& e = scene.effects;
  skyFilter_ = std::make_unique<HemisphereFilter>(e.skyView, bounds_, open_, traceAll_);
  // Forcing the background off skips the stage; "on" traces every gathering ray.
  gatheringFilter_ =
      std::make_unique<HemisphereFilter>(e.background == EffectMode::On ? EffectMode::On : EffectMode::Auto, bounds_,
                                         open_, traceAll_);
}

EffectsPlanner::~EffectsPlanner() = default;

std::size_t EffectsPlanner::bytes() const {
  return bounds_.bytes() + open_.size() + mayBeShadowed_.size() + mayBeShadowedList_.size() * sizeof(std::uint32_t) +
         traceAll_.size() + viewBound_.size() * sizeof(float);
}

const std::vector<std::uint32_t>* EffectsPlanner::shadowRayFacets() const {
  const EffectMode mode = scene_.effects.shadows;
  return mode == EffectMode::On ? nullptr : (mode == EffectMode::Off ? &noFacets_ : &mayBeShadowedList_);
}
const RayFilter& EffectsPlanner::skyRays() const { return *skyFilter_; }
const RayFilter& EffectsPlanner::gatheringRays() const { return *gatheringFilter_; }

BackgroundDecision EffectsPlanner::planBackground(const SpectralField& E_dir, const SpectralField& E_sky) const {
  const FacetTable& facets = scene_.facets;
  const std::size_t channels = scene_.grid.size();
  const std::size_t validFacets = facets.size() - facets.degenerateCount;
  BackgroundDecision d;
  if (openCount_ < validFacets) {
    // E_bkg(t) ≤ W_t · L_max: W_t bounds ∫cos θ dω toward the geometry above t, and every
    // source sends at most R·E_in/π with E_in ≤ max(E_dir + E_sky) + max E_bkg, so
    // max E_bkg ≤ W·R·E1/(π − W·R) for W = max W_t.
    const double W = *std::max_element(viewBound_.begin(), viewBound_.end());
    const std::vector<double> E1 = largestSum(E_dir, E_sky);
    std::vector<double> largestRadiance(channels);
    for (std::size_t c = 0; c < channels; ++c) {
      double R = 0;
      for (const Material& m : scene_.materials)
        R = std::max(R, largestRadianceFactor(*m.reflectance, c, d.bound.rigorous));
      const double g = W * R / kPi;
      const double largestBkg = g < 1 ? g * E1[c] / (1 - g) : std::numeric_limits<double>::infinity();
      largestRadiance[c] = R / kPi * (E1[c] + largestBkg);
    }
    tbb::combinable<EffectBound> bound;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 1024), [&](const auto& range) {
      EffectBound& b = bound.local();
      for (std::size_t f = range.begin(); f != range.end(); ++f) {
        if (viewBound_[f] == 0) continue;
        for (std::size_t c = 0; c < channels; ++c) {
          b.include(viewBound_[f] * largestRadiance[c], double(E_dir.at(f, c)) + E_sky.at(f, c));
        }
      }
    });
    bound.combine_each([&](const EffectBound& b) { d.bound.include(b); });
  }
  const bool allOpen = openCount_ == validFacets;
  const EffectMode mode =
      scene_.background.estimator == BackgroundSettings::Estimator::None ? EffectMode::Off : scene_.effects.background;
  if (mode == EffectMode::On) {
    d.reason = "forced on";
  } else if (mode == EffectMode::Off) {
    d.compute = false;
    d.reason = scene_.background.estimator == BackgroundSettings::Estimator::None
                   ? "accuracy.background.estimator = none"
                   : "forced off";
  } else if (allOpen) {
    d.compute = false;
    d.reason = "no facet has geometry above its plane: no facet sees another, E_bkg = 0 exactly";
  } else {
    d.compute = !d.bound.below(scene_.effects.tolerance);
    d.reason = fmt::format(
        "bound on E_bkg from the form-factor sums (projected solid angle of the geometry above each "
        "facet) {} the tolerance",
        d.compute ? "reaches" : "is below");
  }
  return d;
}

SpectralField EffectsPlanner::skyAtRisk() const {
  const FacetTable& facets = scene_.facets;
  const SkyQuadrature quadrature = SkyQuadrature::make(scene_.sky);
  const SkyRadiance& sky = scene_.atmosphere->sky();
  SpectralField atRisk("sky_at_risk", kUnit, scene_.grid, facets.size());
  struct Scratch {
    std::vector<Vec3d> directions;
    std::vector<double> weights;
    std::vector<std::uint8_t> excluded;
    std::unique_ptr<SkyAccumulator> accumulator;
  };
  tbb::enumerable_thread_specific<Scratch> scratch([&] {
    return Scratch{std::vector<Vec3d>(quadrature.size()), std::vector<double>(quadrature.size()),
                   std::vector<std::uint8_t>(quadrature.size()), sky.makeAccumulator()};
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 16), [&](const auto& range) {
    Scratch& s = scratch.local();
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      if (!facets.valid[f] || open_[f]) continue;
      const OccluderSet set = bounds_.above(f);
      const Vec3f origin = rayOriginAbove(facets, f);
      const LocalFrame frame = LocalFrame::fromNormal(toDouble(facets.normal[f]));
      std::size_t n = 0;
      for (std::size_t k = 0; k < quadrature.size(); ++k) {
        const Vec3d d = frame.worldFromLocal(quadrature.localDirections[k]);
        if (!sky.covers(d)) continue;
        s.directions[n] = d;
        s.weights[n] = quadrature.weights[k];
        s.excluded[n++] = !set.mayBlock(origin, toFloat(d));
      }
      s.accumulator->addVisible(s.directions.data(), s.weights.data(), s.excluded.data(), n);
      s.accumulator->finish(atRisk.row(f));
    }
  });
  return atRisk;
}

namespace {

nlohmann::json entry(const std::string& effect, const std::string& term, const std::string& mode,
                     const std::string& decision, const std::string& reason, const EffectBound& cost) {
  return {{"effect", effect},     {"term", term},     {"mode", mode},
          {"decision", decision}, {"reason", reason}, {"cost_bound", boundJson(cost)}};
}

nlohmann::json withCounts(nlohmann::json j, const FilterCounts& c) {
  j["facets_traced"] = c.facetsTraced;
  j["facets_skipped"] = c.facetsSkipped;
  j["rays_traced"] = c.raysTraced;
  j["rays_skipped"] = c.raysSkipped;
  return j;
}

const char* decisionOf(const FilterCounts& c) {
  return c.facetsSkipped == 0 ? "computed" : (c.facetsTraced == 0 ? "skipped" : "computed where needed");
}

// The cost of taking `atRisk` as received where it may not be, through every bounce of the
// run's transport, against E_in.
EffectBound costThroughBounces(const Scene& scene, const SpectralField& atRisk, bool fromSun, const SpectralField& E_in,
                               const BackgroundResult& background) {
  if (background.transport.rows() > 0) {
    return BounceBounds(scene, background.transport).throughBounces(atRisk, fromSun, true, E_in);
  }
  EffectBound b;
  for (std::size_t i = 0; i < atRisk.values.size(); ++i) b.include(atRisk.values[i], E_in.values[i]);
  return b;
}

}  // namespace

nlohmann::json EffectsPlanner::shadowsEntry(const SpectralField& E_dir, const SpectralField& E_in,
                                            const BackgroundResult& background,
                                            const LitFractionSummary& litFraction) const {
  const EffectMode mode = scene_.effects.shadows;
  const bool byArea = scene_.accuracy.areaAveragedShadowEdges;
  std::string reason =
      byArea ? "no point of the facet has a sun ray that meets a box of the geometry above its plane (the boxes "
               "widened by the facet's radius): F = 1 without a ray; each facet listed gets its lit fraction "
               "(from 8 x 8 strata of two rays, refined on the shadow edge)"
             : "a sun ray that meets no box of the geometry above the facet's plane cannot be blocked: F = 1 "
               "without a ray (bit-identical to tracing it)";
  EffectBound cost;
  if (scene_.sun.zenith_rad >= kPi / 2) {
    reason = "sun at or below the horizon: E_dir = 0, no ray";
  } else if (mode == EffectMode::Off) {
    reason = "forced off: F = 1 on every facet facing the sun";
    SpectralField atRisk = E_dir;  // the sunlight of the facets whose sun ray may be blocked
    for (std::size_t f = 0; f < scene_.facets.size(); ++f) {
      if (!mayBeShadowed_[f]) std::fill_n(atRisk.row(f), atRisk.channels(), 0.f);
    }
    cost = costThroughBounces(scene_, atRisk, true, E_in, background);
  } else if (mode == EffectMode::On) {
    reason = byArea ? "forced on: the lit fraction of every facet facing the sun"
                    : "forced on: a shadow ray from every facet facing the sun";
  }
  // A ray per facet listed with centroid edges. With area-averaged edges, the rays the lit
  // fraction traced, and for each facet skipped the 8 × 8 it would have traced at least.
  FilterCounts counts;
  const std::vector<std::uint32_t>* traced = shadowRayFacets();
  counts.facetsTraced = counts.raysTraced = traced ? traced->size() : sunFacingCount_;
  counts.facetsSkipped = counts.raysSkipped = sunFacingCount_ - counts.facetsTraced;
  if (byArea) {
    counts.raysTraced = litFraction.rays;
    counts.raysSkipped = counts.facetsSkipped * kLitFractionStartRays;
  }
  return withCounts(entry("shadows", "F in E_dir (2)", nameOf(mode), decisionOf(counts), reason, cost), counts);
}

nlohmann::json EffectsPlanner::skyViewEntry(const SpectralField& E_in, const BackgroundResult& background) const {
  const EffectMode mode = scene_.effects.skyView;
  std::string reason = fmt::format(
      "{} facets have no geometry above their plane and trace no sky-view ray; a ray that "
      "meets no box of the geometry above the facet is not traced: V = 1 (bit-identical "
      "to tracing it)",
      openCount_);
  EffectBound cost;
  if (mode == EffectMode::Off) {
    reason = "forced off: V = 1 for every sky direction";
    cost = costThroughBounces(scene_, skyAtRisk(), false, E_in, background);
  } else if (mode == EffectMode::On) {
    reason = "forced on: a ray for every sky direction of every facet";
  }
  const FilterCounts counts = skyFilter_->counts();
  return withCounts(entry("sky_view", "V in E_sky (4)-(5)", nameOf(mode), decisionOf(counts), reason, cost), counts);
}

nlohmann::json EffectsPlanner::backgroundEntry(const BackgroundDecision& decision) const {
  nlohmann::json j = entry("background", "E_bkg (6)-(12)", nameOf(scene_.effects.background),
                           decision.compute ? "computed" : "skipped", decision.reason,
                           decision.compute ? EffectBound{} : decision.bound);
  j["bound_if_skipped"] = boundJson(decision.bound);
  j["tolerance"] = scene_.effects.tolerance;
  if (decision.compute && scene_.background.estimator == BackgroundSettings::Estimator::Gathering) {
    const FilterCounts counts = gatheringFilter_->counts();
    j = withCounts(j, counts);
    j["reason"] = decision.reason + fmt::format(
                                        "; {} facets have no geometry above their plane and cast no gathering "
                                        "ray; gathering rays that meet no box are not traced (bit-identical)",
                                        openCount_);
    if (counts.facetsSkipped > 0) j["decision"] = "computed where needed";
  }
  return j;
}

nlohmann::json EffectsPlanner::skyViaBackgroundEntry(const BackgroundResult& background) const {
  const bool allowed = scene_.background.skyViaBackground;
  const EffectMode mode = allowed ? scene_.effects.skyViaBackground : EffectMode::Off;
  const std::string reason = mode == EffectMode::Auto
                                 ? fmt::format("bound on the sky part of (6) through every bounce {} the tolerance",
                                               background.skyViaBackground ? "reaches" : "is below")
                             : allowed ? "forced " + nameOf(mode)
                                       : "accuracy.background.sky_via_background = false";
  nlohmann::json j =
      entry("sky_via_background", "E_bkg_sky (6)", nameOf(mode), background.skyViaBackground ? "computed" : "skipped",
            reason, background.skyViaBackground ? EffectBound{} : background.skyViaBackgroundBound);
  j["bound_if_skipped"] = boundJson(background.skyViaBackgroundBound);
  j["tolerance"] = scene_.effects.tolerance;
  return j;
}

nlohmann::json EffectsPlanner::furtherBouncesEntry(const BackgroundResult& background) const {
  const BackgroundSettings& b = scene_.background;
  const EffectMode mode = scene_.effects.furtherBounces;
  const std::string reason =
      b.bounces > 0 ? fmt::format("accuracy.background.bounces = {}", b.bounces)
      : mode == EffectMode::Auto
          ? fmt::format("bounced until the bound on what further bounces add fell below the tolerance {}", b.tolerance)
      : mode == EffectMode::Off ? "forced off: one bounce"
                                : fmt::format("forced on: up to max_bounces = {}", b.maxBounces);
  nlohmann::json j =
      entry("further_bounces", "bounces 2, 3, ... of E_bkg", b.bounces > 0 ? "fixed" : nameOf(mode),
            background.bounces > 1 ? "computed where needed" : "skipped", reason, background.furtherBouncesBound);
  j["bounces_done"] = background.bounces;
  j["tolerance"] = b.tolerance;
  return j;
}

nlohmann::json EffectsPlanner::report(const SpectralField& E_dir, const SpectralField& E_in,
                                      const BackgroundDecision& decision, const BackgroundResult& background,
                                      const LitFractionSummary& litFraction) const {
  nlohmann::json list = nlohmann::json::array();
  list.push_back(shadowsEntry(E_dir, E_in, background, litFraction));
  list.push_back(skyViewEntry(E_in, background));
  list.push_back(backgroundEntry(decision));
  if (decision.compute) {  // decided in the background stage
    list.push_back(skyViaBackgroundEntry(background));
    list.push_back(furtherBouncesEntry(background));
  }
  // Nothing to decide in simulate.
  list.push_back(entry("path_terms", "tau_u, L_path (14)", "auto", "skipped",
                       "simulate evaluates L_o at the surface, a zero-distance query: tau_u = 1, L_path = 0 without "
                       "calling the atmosphere (Atmosphere::path also returns exactly these for coincident points)",
                       EffectBound{}));
  list.push_back(entry("wavelengths", "every term", "auto", "computed",
                       fmt::format("only the {} channels the scene's wavelengths key asks for", scene_.grid.size()),
                       EffectBound{}));
  return list;
}

}  // namespace plenoscene
