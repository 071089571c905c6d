// Visibility queries (trace/ray_tracer.h) against ray–plane geometry worked by hand.
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// A 2 × 2 m square at z = 0 in 8 triangles (2 × 2 cells), centred on the origin.
Scene square() {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(2, 2, 8)});
  return makeScene(document);
}

// Barycentric point-in-triangle test in the xy plane.
bool containsXY(const Scene& scene, std::size_t facet, double x, double y) {
  const auto& t = scene.mesh.triangles[facet];
  const Vec3f &a = scene.mesh.vertices_m[t[0]], &b = scene.mesh.vertices_m[t[1]], &c = scene.mesh.vertices_m[t[2]];
  const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
  const double l1 = ((b.y - c.y) * (x - c.x) + (c.x - b.x) * (y - c.y)) / d;
  const double l2 = ((c.y - a.y) * (x - c.x) + (a.x - c.x) * (y - c.y)) / d;
  return l1 >= 0 && l2 >= 0 && l1 + l2 <= 1;
}

}  // namespace

TEST_CASE("Ray tracer: first hit on a plane at the distance of ray-plane geometry", "[ray_tracer]") {
  // Reference: a ray o + t d meets z = 0 at t = −o_z/d_z, at the point o + t d.
  const Scene scene = square();
  RayTracer tracer(scene.mesh, scene.facets);

  const RayTracer::Hit down = tracer.firstHit({0.3f, 0.4f, 5.f}, {0, 0, -1}, 100.f);
  REQUIRE(down.facet >= 0);
  CHECK(down.distance_m == Approx(5).epsilon(1e-6));
  CHECK(containsXY(scene, static_cast<std::size_t>(down.facet), 0.3, 0.4));

  const Vec3d d = Vec3d(0.5, 0.2, -1).normalized();
  const RayTracer::Hit oblique =
      tracer.firstHit({0, 0, 1}, Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)),
                      100.f);
  REQUIRE(oblique.facet >= 0);
  CHECK(oblique.distance_m == Approx(std::sqrt(0.25 + 0.04 + 1)).epsilon(1e-6));
  CHECK(containsXY(scene, static_cast<std::size_t>(oblique.facet), 0.5, 0.2));

  CHECK(tracer.firstHit({0.3f, 0.4f, 5.f}, {0, 0, -1}, 4.9f).facet == -1);  // tfar short of the plane
  CHECK(tracer.firstHit({0.3f, 0.4f, 5.f}, {0, 0, 1}, 100.f).facet == -1);  // away from it
  CHECK(tracer.firstHit({3.f, 0.f, 5.f}, {0, 0, -1}, 100.f).facet == -1);   // beside it
}

TEST_CASE("Ray tracer: occlusion over packets of 16 with a partial last packet", "[ray_tracer]") {
  // Reference: from (0, 0, 1), a ray toward (x, 0, 0) with |x| < 1 crosses the square and
  // one toward z > 0 cannot. 37 rays = two full packets and a packet of 5.
  const Scene scene = square();
  RayTracer tracer(scene.mesh, scene.facets);
  std::vector<Vec3f> directions;
  std::vector<std::uint8_t> expected;
  for (int k = 0; k < 37; ++k) {
    const bool hits = k % 3 != 1;
    const float x = -0.9f + 0.05f * static_cast<float>(k);  // |x| < 1 for every k
    const Vec3f v = hits ? Vec3f(x, 0, -1) : Vec3f(x, 0.1f, 1);
    directions.push_back(v.normalized());
    expected.push_back(hits ? 1 : 0);
  }
  std::vector<std::uint8_t> occluded(37, 7);
  tracer.occludedFromPoint({0.05f, 0.05f, 1}, directions.data(), directions.size(),
                           std::numeric_limits<float>::infinity(), occluded.data());
  CHECK(occluded == expected);

  std::vector<std::int32_t> facet(37, 99);
  tracer.firstHitsFromPoint({0.05f, 0.05f, 1}, directions.data(), directions.size(), facet.data());
  for (int k = 0; k < 37; ++k) {
    CAPTURE(k);
    CHECK((facet[k] >= 0) == (expected[k] == 1));
  }

  // Point-to-point: the plane lies 1 m below; a ray 0.99 m long stops short of it.
  const Vec3f origins[2] = {{0.5f, 0.5f, 1}, {0.5f, 0.5f, 1}};
  const Vec3f down[2] = {{0, 0, -1}, {0, 0, -1}};
  const float tfar[2] = {0.99f, 1.01f};
  std::uint8_t result[2] = {7, 7};
  tracer.occluded(origins, down, tfar, 2, result);
  CHECK(result[0] == 0);
  CHECK(result[1] == 1);
}

TEST_CASE("Ray tracer: a ray leaving a facet starts just above it and does not hit it", "[ray_tracer]") {
  // Reference: the header's rule, offset 2e-5 (max |coordinate| + √area) along the normal.
  const Scene scene = square();
  RayTracer tracer(scene.mesh, scene.facets);
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    const Vec3f c = scene.facets.centroid_m[f];
    const Vec3f o = rayOriginAbove(scene.facets, f);
    const float magnitude = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    CHECK(o.z == Approx(2e-5 * (magnitude + std::sqrt(scene.facets.area_m2[f]))).epsilon(1e-5));
    // Grazing directions (5° above the plane) leave without touching the square.
    const float s = std::sin(0.087f), co = std::cos(0.087f);
    CHECK(tracer.firstHit(o, {co, 0, s}, 100.f).facet == -1);
    CHECK(tracer.firstHit(o, {-co, 0, s}, 100.f).facet == -1);
  }
}
