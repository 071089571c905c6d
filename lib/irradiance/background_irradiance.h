// The third term of formula (1): irradiance from the other facets of the scene.
// Bounce 1 carries the radiance each facet sends toward the target from the sun it
// receives and, separately, from the sky it receives (formula 6); bounce n + 1 carries
// the radiance from bounce n. The sun and sky parts stay apart through every bounce.
// The radiance toward the target comes from the source facet's reflectance model.
#pragma once

#include "core/effect_bound.h"
#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/gathering_refinement.h"
#include "irradiance/transport_matrix.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

namespace plenoscene {

struct BackgroundResult {
  SpectralField E_bkg_sun;  // sun via background, all bounces
  SpectralField E_bkg_sky;  // sky via background, all bounces
  SpectralField E_bkg;      // (12): their sum
  SpectralField
      E_bkg_stderr;  // gathering: standard error of bounce 1 (dominant), rays as independent samples; zero for exact
  GatheringErrorSummary gatheringError;  // gathering: the estimate (2 E_bkg_stderr) against the tolerance
  int bounces = 0;
  double lastBounceShare = 0;  // largest over facets and channels of (last bounce) / E_in
  double residualBound = 0;    // the most further bounces could add to any facet, W m-2 nm-1
  // The effects planner's decisions inside the stage (bounce_bounds.h):
  bool skyViaBackground = false;      // the sky part of (6) was propagated
  EffectBound skyViaBackgroundBound;  // what it adds at most, relative to E_dir + E_sky
  EffectBound furtherBouncesBound;    // what the bounces not done add at most, relative to E_in
  TransportMatrix transport;          // kept: the outgoing radiance (13) weights each entry by the BRF
  std::size_t matrixEntries = 0;
  std::size_t matrixBytes = 0;
  std::vector<StageStats> stages;
};

// E_dir and E_sky: the first two terms of (1) on every facet. Gathering rays `gatheringRays`
// leaves out count as escaping. Sky-via-background and the bounce count follow
// scene.effects (docs/scene-format.md §8c).
BackgroundResult computeBackgroundIrradiance(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                                             const SpectralField& E_sky, bool showProgress,
                                             const RayFilter* gatheringRays = nullptr);

// The result without a background: E_bkg = 0 on every facet, no transport.
BackgroundResult noBackground(const Scene& scene);

// One term of a bounce: the radiance the sources send from irradiance E_source —
// directional from the sun when `fromSun`, diffuse otherwise — gathered into E_out.
struct BounceTerm {
  const SpectralField* E_source;
  bool fromSun;
  SpectralField* E_out;
};

// One bounce through a transport matrix: E_t = Σ_e weight_e · L(source_e → t) for each
// term, L from the source facet's reflectance model. When the matrix comes from
// gathering and `stderr_out` is given, it receives the standard error of the sum of the
// terms, per facet and channel. Only the rows of `targets` are written.
void gatherBounce(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                  SpectralField* stderr_out, WorkRange targets = WorkRange::everything());
// The same for the listed rows only (each below matrix.rows()).
void gatherBounce(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                  SpectralField* stderr_out, const std::vector<std::uint32_t>& rows);

}  // namespace plenoscene
