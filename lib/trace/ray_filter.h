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

// Every direction within a half-angle of a unit axis.
struct DirectionCone {
  Vec3d axis;
  double cosHalf, sinHalf;
};

class RayFilter {
 public:
  static constexpr int kMaxCones = 4;

  virtual ~RayFilter() = default;
  // trace[k] = 1 for the rays from `origin` (facet f's ray origin) along directions[k]
  // that must be traced, 0 for those taken as escaping; returns the number of 1s.
  // Thread-safe.
  virtual std::size_t select(std::size_t f, const Vec3f& origin, const Vec3f* directions, std::size_t count,
                             std::uint8_t* trace) const = 0;
  // Cones from `origin` that hold every direction in which select() may pick a ray of
  // facet f: writes at most kMaxCones into `cones` and returns how many (0: it picks none),
  // or -1 when no such bound is known. Thread-safe.
  virtual int boundingCones(std::size_t /*f*/, const Vec3f& /*origin*/, DirectionCone* /*cones*/) const { return -1; }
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
