// The facets of a scene as a structure of arrays indexed by facet id (= triangle index),
// in the local frame: world coordinates minus the geo-referencing origin.
#pragma once

#include "core/direction.h"
#include "scene/triangle_mesh.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// What one facet costs a run at least, measured at 5 M facets (docs/performance.md, memory
// after each stage): facet table 33 B, local mesh 18 B, Embree's tree and copy 81 B, E_dir and
// E_sky at one wavelength 8 B.
constexpr double kLeastBytesPerFacet = 140;

struct FacetTable {
  std::vector<Vec3f> centroid_m;  // local frame
  std::vector<Vec3f> normal;      // unit, right-hand rule on the vertex order
  std::vector<float> area_m2;
  std::vector<std::uint32_t> material;
  std::vector<std::uint8_t> valid;  // 0 for a degenerate triangle (zero area, non-finite vertex)
  std::size_t degenerateCount = 0;

  std::size_t size() const { return area_m2.size(); }

  // Geometry is computed in double from world coordinates before rounding to float.
  // A triangle is degenerate if a vertex is not finite or its area is below 1e-9 times
  // the square of its longest edge (its normal would be noise).
  static FacetTable build(const TriangleMesh& world, const Vec3d& origin_m);
};

// Vertices in the local frame, rounded to float for Embree and the outputs.
struct LocalMesh {
  Vec3d origin_m;  // world position of the local origin
  std::vector<Vec3f> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  static LocalMesh build(const TriangleMesh& world, const Vec3d& origin_m);
};

}  // namespace plenoscene
