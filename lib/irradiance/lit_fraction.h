// The direct sun on facets that a shadow edge cuts: the area average of formula (2),
//   E_dir = τd E0 cos θs' · F,   F = (1/A) ∫_facet V_sun dA,
// instead of V_sun at the centroid. On each facet whose sun rays may be blocked (the effects
// planner's test covers the rays of every point of the facet), F is estimated over strata of
// the triangle (the area-preserving map of the unit square, √r1 and r2; Osada et al. 2002),
// two random points per stratum: 8 × 8 strata first; when their points agree, no shadow edge
// is taken to cross the facet and F is 0 or 1 (a shadow smaller than a stratum can fall
// between them). Otherwise the strata on the edge (points that disagree, or a neighbour lit
// differently) are split in 2 × 2 while two standard errors exceed the tolerance relative to
// max(E_dir, 5 % of an open horizontal facet's E_in), down to strata of 1/512 of the square's
// side and 16 384 strata per facet; the leaves are then sampled afresh, so that the
// decisions do not bias the estimate (stratified sampling with two points per stratum: an
// unbiased variance, Cochran 1977 §5A.12). E_dir_err is two standard errors; 0 on uncut
// facets.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

inline constexpr int kLitFractionStartPoints = 8;            // n × n strata first
inline constexpr int kLitFractionMaxPoints = 512;            // strata per side at the finest
inline constexpr std::size_t kLitFractionMaxStrata = 16384;  // per facet
inline constexpr int kLitFractionStartRays = 2 * kLitFractionStartPoints * kLitFractionStartPoints;

struct LitFractionSummary {
  std::size_t facetsCut = 0;       // facets whose corners and centroid disagree
  std::size_t aboveTolerance = 0;  // of them, still above the tolerance at the limits
  double largest = 0, rms = 0;     // estimated error relative to the reference, over the facets cut
  std::uint64_t rays = 0;          // traced, over every candidate facet
};

// Replaces E_dir on the facets of `candidates` (within `facets`) that a shadow edge cuts
// by the lit fraction's average, and writes E_dir_err (W m-2 nm-1) of every facet in `facets`.
LitFractionSummary averageOverShadowEdges(const Scene& scene, const RayTracer& tracer, WorkRange facets,
                                          const std::vector<std::uint32_t>& candidates, double tolerance,
                                          const std::vector<double>& darkFloor, SpectralField& E_dir,
                                          SpectralField& E_dir_err, StageStats& stats);

}  // namespace plenoscene
