// The facet table (scene/facet_table.h): per-facet geometry, and degenerate triangles
// counted, kept out of the ray tracer, and given zero irradiance rather than NaN.
#include "scene/facet_table.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("Facet table: centroid, unit normal and area of a triangle", "[facet_table]") {
  // Reference: for the triangle (1,0,0) (0,2,0) (0,0,3): centroid (1/3, 2/3, 1),
  // cross product (6, 3, 2) of length 7, so area 7/2 and normal (6, 3, 2)/7.
  TriangleMesh m;
  m.vertices = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  m.triangles = {{0, 1, 2}};
  m.materialOfTriangle = {4};
  const FacetTable t = FacetTable::build(m, Vec3d(0, 0, 1));  // local = world − (0, 0, 1)
  REQUIRE(t.size() == 1);
  CHECK(t.area_m2[0] == Approx(3.5));
  CHECK(t.normal[0].x == Approx(6.0 / 7));
  CHECK(t.normal[0].y == Approx(3.0 / 7));
  CHECK(t.normal[0].z == Approx(2.0 / 7));
  CHECK(t.centroid_m[0].z == Approx(0));
  CHECK(t.material[0] == 4);
  CHECK(t.degenerateCount == 0);
}

TEST_CASE("Facet table: degenerate OBJ faces are counted and get E_dir = E_sky = 0, not NaN", "[facet_table]") {
  // Reference: a triangle of zero area has no normal; the header's contract is to mark it
  // invalid, count it and leave it out. The good face is an open horizontal unit right
  // triangle: E_dir = τd E0 (zenith sun) and E_sky = π Ls (formula 5 with V = 1).
  TempDirectory dir;
  dir.write("faces.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\n"              // 1-3: a good triangle
            "v 0.1 0.1 1\nv 0.2 0.2 1\nv 0.3 0.3 1\n"  // 4-6: collinear points above it
            "f 1 2 3\n"
            "f 4 5 6\n"    // zero area (collinear)
            "f 1 1 2\n");  // zero area (repeated vertex)
  json document = baseScene();
  document["accuracy"] = skySampling("gauss", 12, 8);
  document["geometry"] = json::array({{{"type", "obj"}, {"file", "faces.obj"}, {"material", "grey"}}});
  const Scene scene = sceneFromJson(document, (dir.path() / "scene.json").string(), dir.path().string());
  REQUIRE(scene.facets.size() == 3);
  CHECK(scene.facets.degenerateCount == 2);
  CHECK(scene.facets.valid[0] == 1);
  CHECK(scene.facets.valid[1] == 0);
  CHECK(scene.facets.valid[2] == 0);

  const Irradiance r = computeIrradiance(scene);
  const AtmosphereValues v;
  for (std::size_t c = 0; c < 2; ++c) {
    const double w = c == 0 ? 450 : 650;
    CHECK(r.E_dir.at(0, c) == Approx(linear(v.E0_400, v.E0_700, w) * linear(v.tau_400, v.tau_700, w)).epsilon(1e-6));
    CHECK(r.E_sky.at(0, c) == Approx(3.14159265358979 * linear(v.Ls_400, v.Ls_700, w)).epsilon(1e-6));
    for (std::size_t f = 1; f < 3; ++f) {
      CAPTURE(f, c);
      CHECK(r.E_dir.at(f, c) == 0);
      CHECK(r.E_sky.at(f, c) == 0);
    }
  }
  for (float x : r.E_dir.values) CHECK(std::isfinite(x));
  for (float x : r.E_sky.values) CHECK(std::isfinite(x));
  CHECK(r.directStats.rays == 1);      // no shadow ray for a degenerate facet
  CHECK(r.skyStats.rays == 12u * 8u);  // sky rays for the good facet only
}
