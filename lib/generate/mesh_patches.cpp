#include "generate/mesh_patches.h"

#include "scene/primitives.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

void appendGridPatch(TriangleMesh& mesh, const Vec3d& origin, const Vec3d& u, const Vec3d& v, long nu, long nv) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (long j = 0; j <= nv; ++j) {
    for (long i = 0; i <= nu; ++i) mesh.vertices.push_back(origin + u * (double(i) / nu) + v * (double(j) / nv));
  }
  const auto vertex = [&](long i, long j) { return first + static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (long j = 0; j < nv; ++j) {
    for (long i = 0; i < nu; ++i) {
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
}

void appendSubdividedTriangle(TriangleMesh& mesh, const Vec3d& a, const Vec3d& b, const Vec3d& c, long m) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  // Vertex (i, j), i + j ≤ m, at a + (b − a)·i/m + (c − a)·j/m, stored row by row in j.
  std::vector<std::uint32_t> rowStart;
  for (long j = 0; j <= m; ++j) {
    rowStart.push_back(static_cast<std::uint32_t>(mesh.vertices.size()) - first);
    for (long i = 0; i + j <= m; ++i)
      mesh.vertices.push_back(a + (b - a) * (double(i) / m) + (c - a) * (double(j) / m));
  }
  const auto vertex = [&](long i, long j) { return first + rowStart[j] + static_cast<std::uint32_t>(i); };
  for (long j = 0; j < m; ++j) {
    for (long i = 0; i + j < m; ++i) {
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
      if (i + j + 1 < m) mesh.triangles.push_back({vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
}

void appendSpheroid(TriangleMesh& mesh, const Vec3d& centre, double a, double c, long m) {
  const TriangleMesh sphere = makeUvSphere(1.0, 4 * m * m, 0);
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3d& p : sphere.vertices) mesh.vertices.push_back(centre + Vec3d(a * p.x, a * p.y, c * p.z));
  for (const auto& t : sphere.triangles) mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
}

std::pair<long, long> gridCellsFor(double facets, double length_u, double length_v) {
  const double cells = std::max(1.0, facets / 2);
  const long nu = std::max(1L, std::lround(std::sqrt(cells * length_u / length_v)));
  const long nv = std::max(1L, std::lround(cells / nu));
  return {nu, nv};
}

long triangleSubdivisionFor(double facets) { return std::max(1L, std::lround(std::sqrt(facets))); }

long spheroidBandsFor(double facets) { return std::max(3L, std::lround(std::sqrt(facets / 4))); }

}  // namespace plenoscene
