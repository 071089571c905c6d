// Visibility queries against the scene's facets (Embree 3). The Embree scene is built
// once and shared read-only: every method may be called from many threads at once
// (each call keeps its intersection context on its own stack).
#pragma once

#include "core/direction.h"
#include "scene/facet_table.h"

#include <cstdint>
#include <memory>

namespace plenoscene {

// Embree's BVH build: `Medium` is a binned SAH build, `High` adds spatial splits (slower
// to build, fewer node visits per ray).
enum class BuildQuality { Medium, High };
const char* nameOf(BuildQuality quality);

class RayTracer {
 public:
  // The build for a scene of `triangles` facets (docs/performance.md).
  static BuildQuality qualityFor(std::size_t triangles);
  // The version of the Embree library the tracer was built with.
  static const char* embreeVersion();

  // Degenerate facets are left out of the Embree scene.
  RayTracer(const LocalMesh& mesh, const FacetTable& facets) : RayTracer(mesh, facets, qualityFor(facets.size())) {}
  RayTracer(const LocalMesh& mesh, const FacetTable& facets, BuildQuality quality);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // occluded[k] = 1 where geometry lies on the ray from `origin` along unit directions[k]
  // within (0, tfar); rays in packets of 16.
  void occludedFromPoint(const Vec3f& origin, const Vec3f* directions, std::size_t count, float tfar,
                         std::uint8_t* occluded) const;

  // The same for rays with their own origins.
  void occluded(const Vec3f* origins, const Vec3f* directions, std::size_t count, float tfar,
                std::uint8_t* occluded) const;

  // The same with a far distance per ray (point-to-point visibility).
  void occluded(const Vec3f* origins, const Vec3f* directions, const float* tfar, std::size_t count,
                std::uint8_t* occluded) const;

  // facet[k] = the first facet hit by the ray from `origin` along directions[k], or -1;
  // rays in packets of 16.
  void firstHitsFromPoint(const Vec3f& origin, const Vec3f* directions, std::size_t count, std::int32_t* facet) const;

  struct Hit {
    std::int64_t facet = -1;  // -1: the ray escaped
    float distance_m = 0;
  };
  Hit firstHit(const Vec3f& origin, const Vec3f& direction, float tfar) const;

  BuildQuality buildQuality() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Where a ray leaving facet f toward the side of its normal starts: the centroid moved
// along the normal by 2e-5 × (largest |coordinate| + √area). Float rounding of vertices
// and hit points grows with the coordinates' magnitude; near the origin the facet's own
// size bounds it. This keeps rays off their own facet without excluding it by id.
Vec3f rayOriginAbove(const FacetTable& facets, std::size_t f);

// Flush denormals to zero in the calling thread, as Embree recommends for its callers.
void enableFlushToZeroForThisThread();

}  // namespace plenoscene
