// The effects planner: before tracing, `simulate` decides for each effect of formula (1)
// whether it is needed, per facet where that pays, from cheap conservative bounds against
// the scene's tolerance (docs/scene-format.md §8c, docs/design.md):
//   shadows      a facet's sun ray that meets no box of the geometry above its plane
//                (trace/occluder_bounds.h) cannot be blocked: F = 1 without a ray;
//   sky_view     likewise for each sky-view ray; a facet whose upper hemisphere holds no
//                geometry traces none (V = 1, the unoccluded sum, bit-identical);
//   background   none when no facet can see another, or when a bound on E_bkg from the
//                form-factor sums (projected solid angle of those boxes) is below the
//                tolerance; facets with an empty upper hemisphere cast no gathering ray
//                and gathering rays that meet no box are not traced;
//   sky_via_background, further_bounces: decided in the background stage from the
//                transport matrix (irradiance/bounce_bounds.h).
// "on" and "off" force an effect; the report states what forcing it off may cost.
#pragma once

#include "core/effect_bound.h"
#include "core/spectral_field.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/lit_fraction.h"
#include "scene/scene.h"
#include "trace/occluder_bounds.h"
#include "trace/ray_filter.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace plenoscene {

// Facets and rays a stage traced or left out, over all threads.
struct FilterCounts {
  std::uint64_t facetsTraced = 0, facetsSkipped = 0, raysTraced = 0, raysSkipped = 0;
};

struct BackgroundDecision {
  bool compute = true;
  std::string reason;
  EffectBound bound;  // on the exact E_bkg, relative to E_dir + E_sky
};

class EffectsPlanner {
 public:
  // Builds the occluder bounds and scans every facet (thread-parallel).
  explicit EffectsPlanner(const Scene& scene);
  ~EffectsPlanner();

  // The facets whose shadow ray computeDirectIrradiance traces: with shadows "auto", those
  // facing the sun whose sun ray may be blocked; none when forced off; null (every facet
  // facing the sun) when forced on.
  const std::vector<std::uint32_t>* shadowRayFacets() const;
  const RayFilter& skyRays() const;
  const RayFilter& gatheringRays() const;

  // After the direct and sky stages.
  BackgroundDecision planBackground(const SpectralField& E_dir, const SpectralField& E_sky) const;

  // The "effects" list of report.json, once E_in is known.
  // `litFraction`: what the direct stage traced with area-averaged shadow edges.
  nlohmann::json report(const SpectralField& E_dir, const SpectralField& E_in, const BackgroundDecision& decision,
                        const BackgroundResult& background, const LitFractionSummary& litFraction) const;

  std::size_t openFacets() const { return openCount_; }  // facets whose upper hemisphere holds no geometry
  std::size_t bytes() const;                             // the bounds and the per-facet flags

 private:
  class CountingFilter;
  class HemisphereFilter;

  // Σ w·Ls over the sky nodes whose ray may be blocked, per facet (for sky_view = off).
  SpectralField skyAtRisk() const;
  // The report's entries.
  nlohmann::json shadowsEntry(const SpectralField& E_dir, const SpectralField& E_in, const BackgroundResult& background,
                              const LitFractionSummary& litFraction) const;
  nlohmann::json skyViewEntry(const SpectralField& E_in, const BackgroundResult& background) const;
  nlohmann::json backgroundEntry(const BackgroundDecision& decision) const;
  nlohmann::json skyViaBackgroundEntry(const BackgroundResult& background) const;
  nlohmann::json furtherBouncesEntry(const BackgroundResult& background) const;

  const Scene& scene_;
  OccluderBounds bounds_;
  std::vector<std::uint8_t> open_;                           // per facet: nothing above its plane
  std::vector<std::uint8_t> mayBeShadowed_;                  // per facet: faces the sun and its sun ray may be blocked
  std::vector<std::uint32_t> mayBeShadowedList_, noFacets_;  // those facets (shadows "auto" only); none
  std::size_t sunFacingCount_ = 0;                           // valid facets facing the sun
  // Per facet: the coarse boxes above it may block more than kTraceAllAbove of
  // kProbeDirections cosine-weighted directions, so its sky and gathering rays are all traced
  // without asking the boxes (filtering would skip few rays and cost more than it saves),
  // and the precise search is not made; its view bound comes from the coarse boxes.
  std::vector<std::uint8_t> traceAll_;
  static constexpr int kProbeDirections = 16;
  static constexpr int kTraceAllAbove = 8;
  std::vector<float> viewBound_;  // per facet: projected solid angle bound of the geometry above (sr)
  std::size_t openCount_ = 0;
  std::unique_ptr<HemisphereFilter> skyFilter_, gatheringFilter_;
};

}  // namespace plenoscene
