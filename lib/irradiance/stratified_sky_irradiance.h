// Formula (5) to a tolerance, per facet, with an error estimate.
//
// With Malley's mapping (sin²θ = u1, φ = 2π(u2 + φ0)) the cosine-weighted hemisphere is the
// unit square and E_sky = E_open − π ∫∫ (1 − V)·Ls du1 du2, E_open the sky of the open facet
// (open_sky_integral.h, which integrates the world horizon across a tilted facet), so only
// the sky that geometry hides is sampled and an open stratum costs no variance. The square
// is cut into strata, n1 × 4n1 at the start; each stratum s of area a_s gets two
// independent uniform points y1, y2 ((1 − V)·Ls there),
//   hidden ≈ Σ_s π a_s (y1 + y2)/2,   Var ≈ Σ_s (π a_s)² (y1 − y2)²/4
// (stratified sampling with two points per stratum: an unbiased estimate of the variance;
// Cochran 1977, "Sampling Techniques", §5A.12), and E_sky_err = 2·√Var (≈ 95 %). While the
// error exceeds the tolerance relative to the facet's reference, the strata are split in
// 2 × 2 where visibility changes — the two points disagree, or a neighbouring stratum is
// hidden where this one is not (an occluder's rim, a shaft's mouth) — or whose own variance
// exceeds its share (bright sky behind an occluder), to the depth limit; the lattice
// directions of (13), already traced, mark edges too. The strata kept by a decision get
// fresh points at the end (conditioned on the decision their points are biased), and
// refinement resumes if these disagree. A stratum that no cone of possible occluders
// reaches (RayFilter::boundingCones) is open exactly and gets no points. φ0 and the points are random per facet (a hash of
// seed and facet), so an occluder smaller than both the strata and the lattice spacing is
// found with the probability of its area, never systematically missed: the estimate
// stays unbiased, but its error estimate may then miss it.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

struct SkyErrorControl {
  double tolerance = 2e-3;        // of err / reference, reference = max(E_dir + E_sky, darkFloor)
  std::vector<double> darkFloor;  // per channel, W m-2 nm-1 (5 % of an open horizontal facet's E_in)
  int zenithStrata = 8;           // n1 at the start (4 n1 in azimuth)
  int maxDepth = 5;               // 2 × 2 splits at most
  std::uint64_t seed = 1;

  static SkyErrorControl of(const Scene& scene);  // from accuracy.tolerance and accuracy.sky
};

// What error control achieved over the facets computed.
struct SkyErrorSummary {
  double largest = 0;                      // largest estimated error / reference
  double rms = 0;                          // its RMS over the valid facets
  std::size_t facets = 0;                  // valid facets
  std::size_t aboveTolerance = 0;          // facets whose estimate exceeds the tolerance at the depth limit
  std::vector<std::uint32_t> shortFacets;  // the first of them (at most 20)
  double meanDirections = 0;               // sample directions per facet
};

// Visibility already traced toward the nodes of a direction set (the bits of formula 13):
// a node that disagrees with both points of the stratum it falls in marks an edge there.
struct KnownVisibility {
  const SkyQuadrature* lattice;
  const SkyVisibility* visibility;
};

// E_sky and E_sky_err (W m-2 nm-1) of the facets in `facets`, into their rows of the
// caller's fields of every facet. E_dir (of every facet) enters the reference only.
SkyErrorSummary computeSkyIrradianceToTolerance(const Scene& scene, const RayTracer& tracer,
                                                const SkyErrorControl& control, WorkRange facets,
                                                const RayFilter* filter, const SpectralField& E_dir,
                                                SpectralField& E_sky, SpectralField& E_sky_err, StageStats& stats,
                                                bool showProgress, const KnownVisibility* known = nullptr);

}  // namespace plenoscene
