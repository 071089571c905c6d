// Hemisphere gathering: from each target facet t, K_t cosine-weighted directions (a rank-1
// Fibonacci lattice with a random Cranley–Patterson shift per facet: stratified and
// unbiased); each ray that reaches the front of a facet brings that facet's radiance toward
// the target with weight π/K_t (the estimator of ∫ L cos θ dω for the pdf cos θ/π).
// O(N·K) rays instead of O(N²) pairs.
#pragma once

#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/transport_matrix.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// Rays `filter` leaves out count as escaping (they reach no facet) without tracing.
// raysOfRow[t] rays from each target facet t in `targets` (0: an empty row); the other rows
// are empty. A facet's rays depend on the seed, the facet and its ray count only, so rows
// traced in separate ranges equal those traced in one.
TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer,
                                        const std::vector<std::uint32_t>& raysOfRow, std::uint64_t seed,
                                        StageStats& stats, bool showProgress, const RayFilter* filter = nullptr,
                                        WorkRange targets = WorkRange::everything());

// The same with K rays from every facet.
TransportMatrix buildGatheringTransport(const Scene& scene, const RayTracer& tracer, int raysPerFacet,
                                        std::uint64_t seed, StageStats& stats, bool showProgress,
                                        const RayFilter* filter = nullptr, WorkRange targets = WorkRange::everything());

// `base` with the rows that `replacement` holds rays for (raysOfRow > 0) taken from it.
TransportMatrix replaceRows(const TransportMatrix& base, const TransportMatrix& replacement);

}  // namespace plenoscene
