// Gathering to the tolerance (accuracy.tolerance): each facet's background gets the share
// tolerance/√3 of its error budget, relative to max(E_in, 5 % of an open horizontal facet's
// E_in). Its estimated error is two standard errors of the first bounce (formula 6, sun and
// sky parts), the row's rays taken as independent samples (for the shifted lattice of
// gathering_transport.h an upper estimate where the radiance varies smoothly). Rows above the
// share are traced again with more rays, K_t × (estimate / share)² rounded up to a power of
// two (4 to 64 times as many), from 64 up to accuracy.background.max_rays, until every row is
// within its share or at the limit. A row traced again gets fresh rays, so its final estimate
// does not depend on the draws that chose its ray count.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/transport_matrix.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// What error control achieved over the valid facets.
struct GatheringErrorSummary {
  double share = 0;                        // the tolerance each facet's background is held to
  double largest = 0;                      // largest estimated error (2 E_bkg_stderr) / reference
  double rms = 0;                          // its RMS over the valid facets
  std::size_t facets = 0;                  // valid facets
  std::size_t aboveTolerance = 0;          // facets whose estimate exceeds the share
  std::vector<std::uint32_t> shortFacets;  // the first of them (at most 20)
  double meanRays = 0;                     // rays asked per valid facet
  std::uint32_t mostRays = 0;              // the largest K_t
  int rounds = 0;                          // of tracing again
};

// The estimated error of each facet relative to max(E_in, the dark floor), largest over
// channels: 2 · E_bkg_stderr / max(E_dir + E_sky + E_bkg, floor).
std::vector<double> relativeGatheringError(const Scene& scene, const SpectralField& E_bkg_stderr,
                                           const SpectralField& E_dir, const SpectralField& E_sky,
                                           const SpectralField& E_bkg);

// Gathering as the scene asks: accuracy.background.rays per facet, then, unless "rays" fixes
// K, the rows above the share traced again as above. The rays go into `stats`; `summary`
// gets the rounds of tracing again.
TransportMatrix buildSceneGatheringTransport(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                                             const SpectralField& E_sky, const RayFilter* filter, StageStats& stats,
                                             bool showProgress, GatheringErrorSummary& summary);

// The summary of the final estimate.
void summariseGatheringError(const Scene& scene, const TransportMatrix& matrix, const std::vector<double>& relative,
                             GatheringErrorSummary& summary);

}  // namespace plenoscene
