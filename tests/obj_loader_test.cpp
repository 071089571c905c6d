// Wavefront OBJ input (scene/obj_loader.h): faces triangulated, indices checked.
#include "core/error.h"
#include "scene/obj_loader.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("OBJ: a quad becomes two triangles covering its area", "[obj_loader]") {
  // Reference: the planar quad (0,0,0) (2,0,0) (2,3,0) (0,3,0) has area 6; a triangle face
  // in a second object adds area 0.5.
  TempDirectory dir;
  const auto file = dir.write("quad.obj",
                              "o quad\nv 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nf 1 2 3 4\n"
                              "o tri\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 5/1 6/1 7/1\nvt 0 0\n");
  const TriangleMesh m = loadObj(file.string(), 2);
  REQUIRE(m.triangleCount() == 3);
  double area = 0;
  for (const auto& t : m.triangles) {
    area += 0.5 * ((m.vertices[t[1]] - m.vertices[t[0]]) % (m.vertices[t[2]] - m.vertices[t[0]])).length();
  }
  CHECK(area == Approx(6.5));
  CHECK(m.materialOfTriangle == std::vector<std::uint32_t>{2, 2, 2});
}

TEST_CASE("OBJ: missing files, bad indices and empty files are errors naming the file", "[obj_loader]") {
  TempDirectory dir;
  REQUIRE_THROWS_WITH(loadObj((dir.path() / "absent.obj").string(), 0),
                      Catch::Contains("absent.obj") && Catch::Contains("no such OBJ file"));
  const auto empty = dir.write("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  REQUIRE_THROWS_WITH(loadObj(empty.string(), 0), Catch::Contains("empty.obj") && Catch::Contains("no faces"));
  const auto bad = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  REQUIRE_THROWS_WITH(loadObj(bad.string(), 0), Catch::Contains("bad.obj"));
}
