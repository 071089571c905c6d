// Procedural geometry (scene/primitives.h): facet counts, areas and orientation.
#include "core/error.h"
#include "core/units.h"
#include "scene/primitives.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace plenoscene;

namespace {

Vec3d crossOf(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3d a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
  return (b - a) % (c - a);
}

double totalArea(const TriangleMesh& m) {
  double area = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) area += 0.5 * crossOf(m, t).length();
  return area;
}

}  // namespace

TEST_CASE("Rectangle: facet count, total area, +z normals and extent", "[primitives]") {
  // Reference: the header's contract (2·nx·ny triangles in the z = 0 plane covering
  // size_x × size_y, normal +z) and the rectangle's area size_x · size_y.
  for (const auto& [sx, sy, count] : {std::tuple{10.0, 10.0, 20000L}, std::tuple{10.0, 5.0, 400L},
                                      std::tuple{3.0, 7.0, 2L}, std::tuple{1.0, 2.0, 6L}}) {
    CAPTURE(sx, sy, count);
    const TriangleMesh m = makeRectangle(sx, sy, count, 3);
    REQUIRE(m.triangleCount() == static_cast<std::size_t>(count));
    REQUIRE(m.materialOfTriangle.size() == m.triangleCount());
    CHECK(m.materialOfTriangle.front() == 3);
    CHECK(totalArea(m) == Approx(sx * sy).epsilon(1e-12));
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
      const Vec3d c = crossOf(m, t);
      REQUIRE(c.z > 0);
      REQUIRE(std::abs(c.x) + std::abs(c.y) == 0);
    }
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const Vec3d& v : m.vertices) {
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
      ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
      REQUIRE(v.z == 0);
    }
    CHECK(xmin == Approx(-sx / 2));
    CHECK(xmax == Approx(sx / 2));
    CHECK(ymin == Approx(-sy / 2));
    CHECK(ymax == Approx(sy / 2));
  }
  // 10 × 5 m in 400 facets: 200 cells, nx/ny = 2 exactly for 20 × 10 square cells of 0.5 m.
  const TriangleMesh m = makeRectangle(10, 5, 400, 0);
  CHECK(m.vertices.size() == 21u * 11u);
  CHECK(0.5 * crossOf(m, 0).length() == Approx(0.125));
}

TEST_CASE("Rectangle rejects odd and non-positive facet counts", "[primitives]") {
  // Reference: header contract (two triangles per cell).
  REQUIRE_THROWS_WITH(makeRectangle(1, 1, 201, 0), Catch::Contains("even") && Catch::Contains("201"));
  REQUIRE_THROWS_AS(makeRectangle(1, 1, 0, 0), InputError);
  REQUIRE_THROWS_AS(makeRectangle(0, 1, 2, 0), InputError);
}

TEST_CASE("UV sphere: triangle count as requested", "[primitives]") {
  // Reference: the header's contract, `triangleCount` = 2·segments·(rings − 1).
  for (long count : {2400L, 24L, 12L, 600L, 20000L}) {
    CAPTURE(count);
    const TriangleMesh m = makeUvSphere(1.0, count, 0);
    CHECK(m.triangleCount() == static_cast<std::size_t>(count));
  }
}

TEST_CASE("UV sphere: vertices on the sphere, outward normals, area approaches 4 pi R^2 from below", "[primitives]") {
  // Reference: a polyhedron inscribed in a sphere is convex and lies inside it, so its
  // surface area is below 4πR² (surface area is monotone for nested convex bodies).
  // Bound from the other side: a triangle with its vertices on the sphere lies in a plane
  // at distance R cos ρ from the centre, ρ the angular radius of its circumcircle
  // (sin ρ = r_c/R, r_c = abc/(4·area)); every point of it is at least that far, so it
  // subtends at most area/(R² cos²ρ). The triangles tile all 4π sr as seen from the
  // centre, hence Σ area >= 4πR² cos²ρ_max: the deficit is at most sin²ρ_max.
  // The deficit of a UV sphere falls like h², i.e. like 1/N in the triangle count N.
  const double R = 2.0;
  double previousDeficitTimesN = 0;
  for (long count : {600L, 2400L, 9600L, 38400L}) {
    const TriangleMesh m = makeUvSphere(R, count, 0);
    double maxSin2Rho = 0;
    for (const Vec3d& v : m.vertices) REQUIRE(v.length() == Approx(R).epsilon(1e-14));
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
      const auto& tri = m.triangles[t];
      const Vec3d a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
      const Vec3d centroid = (a + b + c) / 3.0;
      REQUIRE((crossOf(m, t) ^ centroid) > 0);  // outward, right-hand rule on the vertex order
      const double circumradius = (b - a).length() * (c - b).length() * (a - c).length() / (2 * crossOf(m, t).length());
      maxSin2Rho = std::max(maxSin2Rho, circumradius * circumradius / (R * R));
    }
    const double N = static_cast<double>(m.triangleCount());
    const double deficit = 1 - totalArea(m) / (4 * kPi * R * R);
    CAPTURE(count, deficit, maxSin2Rho, deficit * N);
    CHECK(deficit > 0);
    CHECK(deficit <= maxSin2Rho);
    // 1/N convergence: deficit · N settles (within 10 % from one level to the next).
    if (previousDeficitTimesN > 0) CHECK(deficit * N == Approx(previousDeficitTimesN).epsilon(0.1));
    previousDeficitTimesN = deficit * N;
  }
  // The paper's sphere (2400 triangles) keeps its area within 0.5 %.
  CHECK(1 - totalArea(makeUvSphere(R, 2400, 0)) / (4 * kPi * R * R) < 5e-3);
}

TEST_CASE("UV sphere rejects counts it cannot split", "[primitives]") {
  // Reference: header contract (even counts of at least 8 that split as 2·segments·(rings−1)).
  REQUIRE_THROWS_AS(makeUvSphere(1, 7, 0), InputError);
  REQUIRE_THROWS_AS(makeUvSphere(1, 2 * 601, 0), InputError);  // 601 is prime
  REQUIRE_THROWS_AS(makeUvSphere(-1, 2400, 0), InputError);
}
