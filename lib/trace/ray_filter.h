// Which of a facet's rays a stage must trace. The effects planner (lib/simulate/
// effects_planner.h) hands one to the sky and the gathering stages (the direct stage gets a
// list of facets instead): a ray it leaves out is taken as escaping (unoccluded, no hit)
// without tracing, either because it provably meets no geometry (bit-identical to tracing
// it) or because the effect is forced off.
#pragma once

#include "core/direction.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

class RayFilter {
 public:
  virtual ~RayFilter() = default;
  // trace[k] = 1 for the rays from `origin` (facet f's ray origin) along directions[k]
  // that must be traced, 0 for those taken as escaping; returns the number of 1s.
  // Thread-safe.
  virtual std::size_t select(std::size_t f, const Vec3f& origin, const Vec3f* directions, std::size_t count,
                             std::uint8_t* trace) const = 0;
};

// Per-thread scratch of the functions below.
struct FilteredRays {
  std::vector<std::uint8_t> trace;
  std::vector<Vec3f> directions;
  std::vector<std::uint8_t> occluded;
  std::vector<std::int32_t> hits;
};

// RayTracer::occludedFromPoint for the rays `filter` selects (every ray without a filter);
// the others get occluded = 0. Returns the number of rays traced.
std::size_t occludedFromFacet(const RayTracer& tracer, const RayFilter* filter, std::size_t f, const Vec3f& origin,
                              const Vec3f* directions, std::size_t count, float tfar, std::uint8_t* occluded,
                              FilteredRays& scratch);

// RayTracer::firstHitsFromPoint for the rays `filter` selects; the others get facet = -1.
std::size_t firstHitsFromFacet(const RayTracer& tracer, const RayFilter* filter, std::size_t f, const Vec3f& origin,
                               const Vec3f* directions, std::size_t count, std::int32_t* facet, FilteredRays& scratch);

}  // namespace plenoscene
