// The exact pair sum of formulas (8)–(12): every pair of facets that face each other is
// tested for visibility with one Embree ray between their centroids (shared by both
// directions of the pair). The factor uses the correct solid angle s·cos θs / r², and
// Lambert's exact contour form (form_factor.h) for pairs closer than
// nearFieldRatio·√s, where the point form diverges. O(N²) pair tests: the reference
// estimator, for scenes of up to some 10⁵ facets.
#pragma once

#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/transport_matrix.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

namespace plenoscene {

// The entries of the pairs (t, s > t) whose lower facet t lies in `pairs`, in both rows
// t and s: the sum of the matrices of ranges that split the facets is the matrix of all.
TransportMatrix buildExactTransport(const Scene& scene, const RayTracer& tracer, double nearFieldRatio,
                                    StageStats& stats, bool showProgress, WorkRange pairs = WorkRange::everything());

}  // namespace plenoscene
