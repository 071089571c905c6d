// Triangles in world coordinates (metres, double precision, so that geo-referenced
// coordinates such as UTM keep millimetres), each with a material id.
#pragma once

#include "core/direction.h"

#include <array>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct TriangleMesh {
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> materialOfTriangle;

  std::size_t triangleCount() const { return triangles.size(); }
  void append(const TriangleMesh& other);
};

}  // namespace plenoscene
