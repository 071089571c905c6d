// The local origin (scene/geo_origin.h): geo-referenced coordinates are recentred in
// double precision, so a scene far from the world origin simulates like the same scene
// near it.
#include "core/units.h"
#include "generate/obj_writer.h"
#include "io/coordinate_reference.h"
#include "scene/geo_origin.h"
#include "scene/obj_loader.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

json sphereOverGround(double dx, double dy, double dz) {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 20000, {dx, dy, dz}), sphere(2, 2400, {dx, dy, dz + 12})});
  return document;
}

}  // namespace

TEST_CASE("Local origin: world origin for small scenes, rounded bounding-box centre for far ones", "[geo_origin]") {
  // Reference: the rule in geo_origin.h (10 km threshold; centre rounded to whole metres).
  TriangleMesh near;
  near.vertices = {{-5, -5, 0}, {9999, 5, 3}};
  CHECK(chooseLocalOrigin(near) == Vec3d(0, 0, 0));
  TriangleMesh far;
  far.vertices = {{500000.2, 4000000.7, 10.2}, {500100.4, 4000001.9, 11.0}};
  CHECK(chooseLocalOrigin(far) == Vec3d(500050, 4000001, 0));  // z = 0: heights stay heights
}

TEST_CASE("Local origin: the sphere-over-ground scene shifted by (500000, 4000000, 0) m gives the same fields",
          "[geo_origin]") {
  // Reference: translation invariance — E_dir and E_sky depend on relative positions only.
  // In float, 4 000 000 m would keep only 0.25 m; recentred, every local coordinate is
  // below 10 m and keeps ~1 µm, so the two runs agree to float rounding (1e-5 allowed).
  const Scene here = makeScene(sphereOverGround(0, 0, 0));
  const Scene there = makeScene(sphereOverGround(500000, 4000000, 0));
  // The bounding box's centre, rounded, in x and y; z = 0.
  CHECK(there.mesh.origin_m == Vec3d(500000, 4000000, 0));
  CHECK(here.mesh.origin_m == Vec3d(0, 0, 0));

  const Irradiance a = computeIrradiance(here), b = computeIrradiance(there);
  REQUIRE(a.E_dir.facetCount == b.E_dir.facetCount);
  const auto differs = [](float x, float y) { return std::abs(x - y) > 1e-5 * std::max(std::abs(x), 1e-6f); };
  std::size_t mismatches = 0, shadowed = 0;
  for (std::size_t f = 0; f < a.E_dir.facetCount; ++f) {
    // Same facet, same place: local centroid + origin.
    const Vec3f& ca = here.facets.centroid_m[f];
    const Vec3f& cb = there.facets.centroid_m[f];
    REQUIRE(std::abs(cb.z - ca.z) < 1e-5);
    REQUIRE(std::abs(cb.x - ca.x) < 1e-5);
    for (std::size_t c = 0; c < 2; ++c) {
      if (differs(a.E_dir.at(f, c), b.E_dir.at(f, c)) || differs(a.E_sky.at(f, c), b.E_sky.at(f, c))) {
        ++mismatches;
        UNSCOPED_INFO("facet " << f << " channel " << c << ": E_dir " << a.E_dir.at(f, c) << " vs " << b.E_dir.at(f, c)
                               << ", E_sky " << a.E_sky.at(f, c) << " vs " << b.E_sky.at(f, c));
      }
    }
    if (f < 20000 && a.E_dir.at(f, 0) == 0) ++shadowed;
  }
  CHECK(mismatches == 0);
  CHECK(shadowed > 2000);  // the comparison covers shadowed facets, not only lit ones

  // The comparison can tell: an origin 900 km away leaves float vertices 6 cm apart, and
  // the fields change on many facets. At the world origin, 4 000 000 m away (0.25 m apart),
  // the scene is refused.
  json unrecentred = sphereOverGround(500000, 4000000, 0);
  unrecentred["georeference"] = {{"origin_m", {0, 0, 0}}};
  CHECK_THROWS_WITH(makeScene(unrecentred), Catch::Contains("from the local origin (0, 0, 0) m"));
  unrecentred["georeference"] = {{"origin_m", {500000, 3100000, 0}}};
  const Scene coarse = makeScene(unrecentred);
  const Irradiance c = computeIrradiance(coarse);
  std::size_t coarseMismatches = 0;
  for (std::size_t f = 0; f < a.E_dir.facetCount; ++f) {
    if (differs(a.E_dir.at(f, 0), c.E_dir.at(f, 0)) || differs(a.E_sky.at(f, 0), c.E_sky.at(f, 0))) ++coarseMismatches;
  }
  CAPTURE(coarseMismatches);
  CHECK(coarseMismatches > 100);
}

TEST_CASE("Local origin: the sphere-over-ground scene as OBJ files in UTM coordinates gives the same fields",
          "[geo_origin]") {
  // Reference: translation invariance, as above, through the OBJ reader: vertices read in
  // double (tinyobjloader's double build) keep 0.1 mm at y = 4 000 000 m, as written; in
  // float they would move by up to 0.25 m and make facets degenerate.
  const TempDirectory dir;
  const Scene primitives = makeScene(sphereOverGround(0, 0, 0));
  const auto objScene = [&](double dx, double dy) {
    json document = baseScene();
    document["materials"]["sphere"] = {{"reflectance", 0.3}};
    json geometry = json::array();
    for (const auto& [name, material, item] :
         {std::tuple{"ground", "grey", rectangle(10, 10, 20000)}, {"sphere", "sphere", sphere(2, 2400, {0, 0, 12})}}) {
      json one = baseScene();
      one["geometry"] = json::array({item});
      TriangleMesh mesh;
      const Scene s = makeScene(one);
      for (const Vec3f& v : s.mesh.vertices_m) mesh.vertices.emplace_back(v.x + dx, v.y + dy, v.z);
      mesh.triangles = s.mesh.triangles;
      const std::string file = (dir.path() / (std::string(name) + std::to_string(dx) + ".obj")).string();
      writeObj(file, mesh, "test mesh");
      geometry.push_back({{"type", "obj"}, {"file", file}, {"material", material}});
    }
    document["geometry"] = geometry;
    return makeScene(document);
  };
  const Scene here = objScene(0, 0), there = objScene(500000, 4000000);
  CHECK(there.mesh.origin_m == Vec3d(500000, 4000000, 0));
  CHECK(there.facets.degenerateCount == 0);
  REQUIRE(here.facets.size() == primitives.facets.size());
  const Irradiance a = computeIrradiance(here), b = computeIrradiance(there);
  std::size_t mismatches = 0;
  for (std::size_t f = 0; f < a.E_dir.facetCount; ++f) {
    for (std::size_t c = 0; c < 2; ++c) {
      for (const auto& [x, y] : {std::pair{a.E_dir.at(f, c), b.E_dir.at(f, c)}, {a.E_sky.at(f, c), b.E_sky.at(f, c)}}) {
        mismatches += std::abs(x - y) > 1e-5 * std::max(std::abs(x), 1e-6f);
      }
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("OBJ: a vertex coordinate that is not a finite number is an error naming the file and line", "[geo_origin]") {
  // tinyobjloader itself would read "nan" as 0.
  const TempDirectory dir;
  for (const char* bad : {"v nan 1 1", "v 1 inf 1", "v 1 2", "v 1 2 3x", "v 1e400 0 0"}) {
    const std::string file =
        dir.write("bad.obj", "# test\nv 0 0 0\nv 1 0 0\n" + std::string(bad) + "\nf 1 2 3\n").string();
    CAPTURE(bad);
    CHECK_THROWS_WITH(loadObj(file, 0), Catch::Contains(file + ":4: vertex coordinate"));
  }
  const std::string good = dir.write("good.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0.5 1.0\nf 1 2 3\n").string();
  CHECK(loadObj(good, 0).triangles.size() == 1);
}

TEST_CASE("OBJ: a coordinate that tinyobjloader's parser turns into NaN is an error naming the vertex",
          "[geo_origin]") {
  // "0e530" is 0 by strtod, but tinyobjloader computes 0 * 10^530 = NaN (found by the OBJ fuzz target).
  const TempDirectory dir;
  const std::string file = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0e530\nf 1 2 3\n").string();
  CHECK_THROWS_WITH(loadObj(file, 0), Catch::Contains(file + ": vertex 3 coordinate z"));
}

TEST_CASE("North: a sun placed by date and place turns from true to grid north by the meridian convergence",
          "[geo_origin]") {
  // Reference: on a transverse Mercator projection the convergence is γ = atan(tan Δλ · sin φ)
  // to the first order in the ellipsoid's eccentricity (Snyder 1987, "Map Projections: A
  // Working Manual", eq. 8-15 with e' = 0), Δλ from the zone's central meridian (3° E for
  // UTM 31N): 0 on it, positive east of it in the northern hemisphere.
  const auto expected = [](double latitude, double longitude) {
    return degreesFromRadians(
        std::atan(std::tan(radiansFromDegrees(longitude - 3)) * std::sin(radiansFromDegrees(latitude))));
  };
  CHECK(meridianConvergence_deg("EPSG:32631", 45, 3) == Approx(0).margin(1e-6));
  for (const auto& [latitude, longitude] : {std::pair{45.0, 6.0}, {45.0, 0.5}, {60.0, 5.5}, {10.0, 5.9}}) {
    CAPTURE(latitude, longitude);
    CHECK(meridianConvergence_deg("EPSG:32631", latitude, longitude) ==
          Approx(expected(latitude, longitude)).margin(0.01));
  }
  CHECK(meridianConvergence_deg("EPSG:4326", 45, 6) == 0);  // geographic: no grid
  // The scene's sun: the same date and place with and without the CRS differ by γ in azimuth.
  json d = baseScene();
  d["sun"] = {{"date_time_utc", "2024-06-21T10:00Z"}, {"latitude_deg", 45}, {"longitude_deg", 6}};
  d["geometry"] = json::array({rectangle(10, 10, 2)});
  const Scene trueNorth = makeScene(d);
  d["georeference"] = {{"crs", "EPSG:32631"}};
  const Scene gridNorth = makeScene(d);
  CHECK(degreesFromRadians(gridNorth.sun.azimuth_rad - trueNorth.sun.azimuth_rad) ==
        Approx(expected(45, 6)).margin(0.01));
  CHECK(gridNorth.sun.zenith_rad == trueNorth.sun.zenith_rad);
  CHECK((*gridNorth.atmosphereModel)["sun"]["meridian_convergence_deg"].get<double>() ==
        Approx(expected(45, 6)).margin(0.01));
  d["sun"]["meridian_convergence_deg"] = 1.5;  // stated by the scene: kept
  CHECK(degreesFromRadians(makeScene(d).sun.azimuth_rad - trueNorth.sun.azimuth_rad) == Approx(1.5));
}
