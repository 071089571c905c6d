#include "scene/triangle_mesh.h"

namespace plenoscene {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  materialOfTriangle.insert(materialOfTriangle.end(), other.materialOfTriangle.begin(), other.materialOfTriangle.end());
}

}  // namespace plenoscene
