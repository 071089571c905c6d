#include "scene/facet_table.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

bool isFinite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

FacetTable FacetTable::build(const TriangleMesh& world, const Vec3d& origin_m) {
  FacetTable table;
  const std::size_t n = world.triangleCount();
  table.centroid_m.resize(n);
  table.normal.resize(n);
  table.area_m2.resize(n);
  table.valid.resize(n);
  table.material = world.materialOfTriangle;
  for (std::size_t f = 0; f < n; ++f) {
    const auto& t = world.triangles[f];
    const Vec3d a = world.vertices[t[0]] - origin_m, b = world.vertices[t[1]] - origin_m,
                c = world.vertices[t[2]] - origin_m;
    const Vec3d cross = (b - a) % (c - a);
    const double longestEdge2 = std::max({(b - a).length2(), (c - b).length2(), (a - c).length2()});
    const double area = 0.5 * cross.length();
    const bool ok =
        isFinite(a) && isFinite(b) && isFinite(c) && std::isfinite(area) && area > 0 && area > 1e-9 * longestEdge2;
    table.valid[f] = ok ? 1 : 0;
    if (!ok) {
      ++table.degenerateCount;
      table.centroid_m[f] = Vec3f(0, 0, 0);
      table.normal[f] = Vec3f(0, 0, 1);
      table.area_m2[f] = 0;
      continue;
    }
    const Vec3d centroid = (a + b + c) / 3.0;
    const Vec3d normal = cross / (2 * area);
    table.centroid_m[f] =
        Vec3f(static_cast<float>(centroid.x), static_cast<float>(centroid.y), static_cast<float>(centroid.z));
    table.normal[f] = Vec3f(static_cast<float>(normal.x), static_cast<float>(normal.y), static_cast<float>(normal.z));
    table.area_m2[f] = static_cast<float>(area);
  }
  return table;
}

LocalMesh LocalMesh::build(const TriangleMesh& world, const Vec3d& origin_m) {
  LocalMesh local;
  local.origin_m = origin_m;
  local.triangles = world.triangles;
  local.vertices_m.reserve(world.vertices.size());
  for (const Vec3d& v : world.vertices) {
    const Vec3d p = v - origin_m;
    // Non-finite vertices belong only to degenerate facets, which Embree never sees.
    local.vertices_m.emplace_back(std::isfinite(p.x) ? static_cast<float>(p.x) : 0.f,
                                  std::isfinite(p.y) ? static_cast<float>(p.y) : 0.f,
                                  std::isfinite(p.z) ? static_cast<float>(p.z) : 0.f);
  }
  return local;
}

}  // namespace plenoscene
