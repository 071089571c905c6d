// The scene file reader (scene/scene_file.cpp, scene/scene.h): what a valid file turns
// into, and that each bad input is rejected with a message naming the file and the key.
#include "core/error.h"
#include "core/units.h"
#include "lightfield/lobe_bases.h"
#include "scene/background_estimators.h"
#include "scene/geometry_types.h"
#include "scene/scene.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Contains;

namespace {

json withGround(json document) {
  document["geometry"] = json::array({rectangle(2, 2, 8)});
  return document;
}

}  // namespace

TEST_CASE("Scene file: wavelengths, materials, sun and atmosphere are read and sampled", "[scene_file]") {
  json document = withGround(baseScene());
  document["wavelengths"] = {{"range_nm", {400, 700, 100}}};
  document["materials"] = {{"grey", {{"reflectance", {{"wavelengths_nm", {400, 700}}, {"values", {0.2, 0.8}}}}}}};
  document["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 45}};
  const Scene scene = makeScene(document);

  // Reference: range 400..700 step 100 is 4 channels; linear interpolation of the tables
  // (0.2 + 0.6 (λ−400)/300 for the reflectance, scene_fixtures.h for the atmosphere).
  REQUIRE(scene.grid.size() == 4);
  CHECK(scene.grid[2].centre_nm == 600);
  REQUIRE(scene.materials.size() == 1);
  CHECK(scene.materials[0].name == "grey");
  REQUIRE(scene.materials[0].reflectance->channels() == 4);
  CHECK(scene.materials[0].reflectance->name() == "lambertian");
  CHECK(scene.materials[0].reflectance->brf({0, 0, 1}, {0, 0, 1}, 1) == Approx(0.4));
  const AtmosphereValues v;
  CHECK(scene.atmosphere->extraterrestrialIrradiance()[1] == Approx(linear(v.E0_400, v.E0_700, 500)));
  CHECK(scene.atmosphere->directTransmittance(0.3)[2] == Approx(linear(v.tau_400, v.tau_700, 600)));
  CHECK(scene.atmosphere->sky().radiance({0, 0, 1})[3] == Approx(v.Ls_700));
  CHECK(scene.atmosphere->sky().radiance({0, 0, -1})[3] == 0);  // isotropic sky: none below the horizon
  // Reference: METHOD.md §1, zenith from Up, azimuth from East toward North.
  const Vec3d s = scene.sun.towardSun();
  CHECK(s.x == Approx(0.5 * std::cos(kPi / 4)));
  CHECK(s.y == Approx(0.5 * std::cos(kPi / 4)));
  CHECK(s.z == Approx(std::sqrt(3.0) / 2));
  CHECK(scene.facets.size() == 8);
}

TEST_CASE("Scene file: Gaussian bands average the tables through their response", "[scene_file]") {
  // Reference: every table here is linear in λ, so a symmetric band average equals the
  // value at the band centre (see tabulated_spectrum_test.cpp).
  json document = withGround(baseScene());
  document["wavelengths"] = {{"bands", {{{"centre_nm", 500}, {"fwhm_nm", 30}}, {{"centre_nm", 620}, {"fwhm_nm", 10}}}}};
  const Scene scene = makeScene(document);
  REQUIRE(scene.grid.size() == 2);
  CHECK(scene.grid[0].fwhm_nm == 30);
  const AtmosphereValues v;
  CHECK(scene.atmosphere->extraterrestrialIrradiance()[0] == Approx(linear(v.E0_400, v.E0_700, 500)).epsilon(1e-12));
  CHECK(scene.atmosphere->sky().radiance({0, 0, 1})[1] == Approx(linear(v.Ls_400, v.Ls_700, 620)).epsilon(1e-12));
}

TEST_CASE("Scene file: sky sampling splits a total sample count as n_theta x n_phi, n_phi ~ 4 n_theta",
          "[scene_file]") {
  // Reference: the rule stated in scene_file.cpp (n_θ the divisor of N closest to √(N/4));
  // the paper's Table 1 counts 180 and 720 become 6 × 30 and 12 × 60, and 1620 = 20 × 81.
  for (const auto& [samples, zenith, azimuth] :
       {std::tuple{180, 6, 30}, std::tuple{720, 12, 60}, std::tuple{1620, 20, 81}, std::tuple{24, 2, 12}}) {
    json document = withGround(baseScene());
    document["accuracy"] = {{"sky", {{"rule", "rectangle"}, {"samples", samples}}}};
    const Scene scene = makeScene(document);
    CAPTURE(samples);
    CHECK(scene.sky.zenithRule == QuadratureRule::Rectangle);
    CHECK(scene.sky.zenithSamples == zenith);
    CHECK(scene.sky.azimuthSamples == azimuth);
  }
  json document = withGround(baseScene());
  document["accuracy"] = skySampling("trapezoid", 9, 40);
  const Scene scene = makeScene(document);
  CHECK(scene.sky.zenithRule == QuadratureRule::Trapezoid);
  CHECK(scene.sky.zenithSamples == 9);
  CHECK(scene.sky.azimuthSamples == 40);
}

TEST_CASE("Scene file: placement scales, rotates and translates geometry", "[scene_file]") {
  // Reference: geometry — a 4 × 1 m rectangle turned 90° about z spans 1 m in x and 4 m in y
  // (either sense of rotation); turned 90° about x its normal is ±y.
  json document = baseScene();
  document["geometry"] =
      json::array({rectangle(4, 1, 2, {10, 20, 3}, {0, 0, 90}), rectangle(1, 1, 2, {0, 0, 0}, {90, 0, 0})});
  const Scene scene = makeScene(document);
  REQUIRE(scene.facets.size() == 4);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (std::size_t v = 0; v < 4; ++v) {  // the first rectangle's 2 × 2 vertices come first
    const Vec3f& p = scene.mesh.vertices_m[v];
    xmin = std::min<double>(xmin, p.x), xmax = std::max<double>(xmax, p.x);
    ymin = std::min<double>(ymin, p.y), ymax = std::max<double>(ymax, p.y);
    CHECK(p.z == Approx(3));
  }
  CHECK(xmin == Approx(9.5));
  CHECK(xmax == Approx(10.5));
  CHECK(ymin == Approx(18));
  CHECK(ymax == Approx(22));
  CHECK(std::abs(scene.facets.normal[2].y) == Approx(1).epsilon(1e-6));
  CHECK(scene.facets.normal[2].z == Approx(0).margin(1e-6));
}

TEST_CASE("Scene file: OBJ geometry with scale and translate_m, relative to the scene's directory", "[scene_file]") {
  // Reference: the triangle (0,0,0) (1,0,0) (0,1,0) scaled by 2 has area 2 and centroid
  // (2/3, 2/3, 0); translated by (10, 0, 1).
  TempDirectory dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  json document = baseScene();
  document["geometry"] = json::array(
      {{{"type", "obj"}, {"file", "tri.obj"}, {"material", "grey"}, {"scale", 2}, {"translate_m", {10, 0, 1}}}});
  const Scene scene = sceneFromJson(document, (dir.path() / "scene.json").string(), dir.path().string());
  REQUIRE(scene.facets.size() == 1);
  CHECK(scene.facets.area_m2[0] == Approx(2));
  CHECK(scene.facets.centroid_m[0].x == Approx(10 + 2.0 / 3));
  CHECK(scene.facets.centroid_m[0].y == Approx(2.0 / 3));
  CHECK(scene.facets.centroid_m[0].z == Approx(1));
  CHECK(scene.facets.normal[0].z == Approx(1));
}

TEST_CASE("Scene file: georeference origin_m recentres the local frame", "[scene_file]") {
  // Reference: local = world − origin (facet_table.h).
  json document = baseScene();
  document["geometry"] = json::array({rectangle(2, 2, 2, {100, 200, 5})});
  document["georeference"] = {{"origin_m", {100, 200, 0}}, {"crs", "EPSG:32633"}};
  const Scene scene = makeScene(document);
  CHECK(scene.mesh.origin_m == Vec3d(100, 200, 0));
  CHECK(scene.crs == "EPSG:32633");
  const float cx = (scene.facets.centroid_m[0].x + scene.facets.centroid_m[1].x) / 2;
  CHECK(cx == Approx(0).margin(1e-6));
  CHECK(scene.facets.centroid_m[0].z == Approx(5));
}

TEST_CASE("Scene file: each bad input is rejected with a message naming file and key", "[scene_file]") {
  const json good = withGround(baseScene());
  CHECK_NOTHROW(makeScene(good));

  SECTION("unknown key") {
    json d = good;
    d["colour"] = "blue";
    REQUIRE_THROWS_WITH(makeScene(d), Contains("test.json: /colour") && Contains("unknown key"));
    d = good;
    d["sun"]["elevation_deg"] = 60;
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/sun/elevation_deg") && Contains("unknown key"));
    d = good;
    d["geometry"][0]["colour"] = 1;
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/geometry/0/colour") && Contains("unknown key"));
  }
  SECTION("wrong type") {
    json d = good;
    d["sun"]["zenith_deg"] = "high";
    REQUIRE_THROWS_WITH(makeScene(d),
                        Contains("/sun/zenith_deg") && Contains("expected a number") && Contains("\"high\""));
    d = good;
    d["geometry"][0]["facets"] = 20.5;
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/geometry/0/facets") && Contains("integer"));
    d = good;
    d["materials"] = json::array({1, 2});
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/materials") && Contains("expected an object"));
    d = good;
    d["atmosphere"]["tau_d"] = {0.5, "x"};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/atmosphere/tau_d/1"));
  }
  SECTION("out of range") {
    json d = good;
    d["sun"]["zenith_deg"] = 200;
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/sun/zenith_deg") && Contains("[0, 180]") && Contains("200"));
  }
  SECTION("missing required key") {
    json d = good;
    d.erase("atmosphere");
    REQUIRE_THROWS_WITH(makeScene(d), Contains("test.json: /atmosphere") && Contains("missing required key"));
    d = good;
    d["sun"].erase("zenith_deg");
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/sun/zenith_deg") && Contains("missing required key"));
    d = good;
    d["geometry"][0].erase("size_m");
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/geometry/0/size_m") && Contains("missing required key"));
  }
  SECTION("unknown material name") {
    json d = good;
    d["geometry"][0]["material"] = "gold";
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/geometry/0/material") && Contains("\"gold\""));
  }
  SECTION("missing OBJ file") {
    json d = good;
    d["geometry"] = json::array({{{"type", "obj"}, {"file", "nope.obj"}, {"material", "grey"}}});
    REQUIRE_THROWS_WITH(makeScene(d),
                        Contains("test.json: /geometry/0") && Contains("nope.obj") && Contains("no such OBJ file"));
  }
  SECTION("negative E0") {
    json d = good;
    d["atmosphere"]["E0"] = {1.0, -1.0};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/atmosphere/E0/1") && Contains("non-negative") && Contains("-1"));
  }
  SECTION("reflectance above 1") {
    json d = good;
    d["materials"]["grey"]["reflectance"] = 1.5;
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/materials/grey/reflectance") && Contains("[0, 1]") && Contains("1.5"));
    d["materials"]["grey"]["reflectance"] = {{"wavelengths_nm", {400, 700}}, {"values", {0.5, 1.2}}};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/materials/grey/reflectance/values") && Contains("[0, 1]"));
  }
  SECTION("wavelength outside the atmosphere table") {
    json d = good;
    d["wavelengths"] = {{"list_nm", {350, 450}}};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/atmosphere/E0") && Contains("350 nm") &&
                                          Contains("outside the table's range 400..700"));
  }
  SECTION("band whose +-3 sigma leaves the table") {
    // FWHM 20 nm: σ = 8.49 nm, so the band at 410 nm reaches down to 384.5 nm.
    json d = good;
    d["wavelengths"] = {{"bands", {{{"centre_nm", 410}, {"fwhm_nm", 20}}}}};
    REQUIRE_THROWS_WITH(makeScene(d),
                        Contains("/atmosphere/E0") && Contains("band 410 nm") && Contains("outside the table's range"));
  }
  SECTION("odd rectangle facet count") {
    json d = good;
    d["geometry"][0]["facets"] = 201;
    REQUIRE_THROWS_WITH(makeScene(d),
                        Contains("test.json: /geometry/0") && Contains("even facet count") && Contains("201"));
  }
  SECTION("wavelength forms") {
    json d = good;
    d["wavelengths"] = {{"list_nm", json::array({450})}, {"range_nm", {400, 500, 50}}};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/wavelengths") && Contains("exactly one"));
    d["wavelengths"] = {{"list_nm", {450, 440}}};
    REQUIRE_THROWS_WITH(makeScene(d), Contains("increase"));
  }
  SECTION("no geometry") {
    json d = good;
    d["geometry"] = json::array();
    REQUIRE_THROWS_WITH(makeScene(d), Contains("/geometry") && Contains("no geometry"));
  }
}

TEST_CASE("Scene file: invalid JSON syntax names the line", "[scene_file]") {
  // Reference: the file below lacks a comma at the end of line 3, so the parser fails on
  // line 4, at the string "sun" that it did not expect.
  TempDirectory dir;
  const auto file = dir.write("bad.json", "{\n  \"name\": \"x\",\n  \"description\": \"y\"\n  \"sun\": {}\n}\n");
  REQUIRE_THROWS_WITH(loadScene(file.string()), Contains("bad.json:4:") && Contains("invalid JSON"));
  REQUIRE_THROWS_WITH(loadScene((dir.path() / "absent.json").string()),
                      Contains("absent.json") && Contains("cannot open"));
}

TEST_CASE("Scene file: a number beyond a double and a folder given as the scene are errors naming them",
          "[scene_file]") {
  TempDirectory dir;
  const auto file = dir.write("huge.json", "{\"name\": \"x\",\n \"sun\": {\"zenith_deg\": 1e400}}\n");
  REQUIRE_THROWS_WITH(loadScene(file.string()), Contains("huge.json: /sun/zenith_deg") && Contains("1e400") &&
                                                    Contains("expected a number within"));
  REQUIRE_THROWS_WITH(loadScene(dir.path().string()), Contains(dir.path().string()) && Contains("is a directory"));
}

TEST_CASE("Scene file: a vertex far from the local origin or a geometry of no area is an error", "[scene_file]") {
  // Local coordinates are floats: a sphere at 1e300 m (which moves the automatic origin to
  // 5e299 m) or a vertex 1.5e6 m from an origin the scene fixes would give infinite or
  // collapsed facets. Within 1e6 m they keep 6 cm.
  json d = withGround(baseScene());
  d["geometry"].push_back(sphere(1, 400, {1e300, 0, 5}));
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /geometry/") && Contains("from the local origin") &&
                                      Contains("within 1e+06 m"));
  d = withGround(baseScene());
  d["geometry"].push_back(sphere(1, 400, {1.5e6, 0, 5}));
  d["georeference"] = {{"origin_m", {0, 0, 0}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /geometry/1") && Contains("1.5e+06"));
  d["georeference"] = {{"origin_m", {7.5e5, 0, 0}}};  // within 1e6 m of both: accepted
  CHECK(makeScene(d).facets.size() > 400);
  // Three collinear vertices: the only triangle has no area.
  TempDirectory dir;
  dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  d = baseScene();
  d["geometry"] = {{{"type", "obj"}, {"file", "line.obj"}, {"material", "grey"}}};
  CHECK_THROWS_WITH(sceneFromJson(d, "test.json", dir.path().string()),
                    Contains("test.json: /geometry") && Contains("none of the 1 triangles"));
}

TEST_CASE("Scene file: a key given twice in one object is an error naming its path", "[scene_file]") {
  // JSON parsers keep the last of two equal keys; a material defined twice would win silently.
  TempDirectory dir;
  const auto file = dir.write("twice.json",
                              "{\"materials\": {\"grey\": {\"reflectance\": 0.5},\n"
                              "  \"grey\": {\"reflectance\": 0.1}}, \"geometry\": []}\n");
  REQUIRE_THROWS_WITH(loadScene(file.string()),
                      Contains("twice.json: /materials/grey: the key appears twice in its object"));
  // The same key in two objects of an array is not a duplicate.
  const auto array =
      dir.write("array.json", "{\"geometry\": [{\"type\": \"a\"}, {\"type\": \"b\"}], \"x\": {\"type\": 1}}");
  CHECK(JsonReader::parseFile(array.string())["geometry"].size() == 2);
}

TEST_CASE("Scene file: errors raised below the reader still name file and key", "[scene_file]") {
  // Reference: STYLE.md "User errors point at the input": the scene file and the JSON
  // pointer of the key, even when the check lives in a lower layer (quadrature rule,
  // τd table, sky grid constructor).
  const json good = withGround(baseScene());
  json d = good;
  d["accuracy"] = {{"sky", {{"rule", "simpson"}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/sky/rule") && Contains("simpson"));

  d = good;
  d["sun"]["zenith_deg"] = 70;
  d["atmosphere"]["tau_d"] = {{"sun_zenith_deg", {0, 60}}, {"values", {{0.5, 0.8}, {0.4, 0.7}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /atmosphere/tau_d") && Contains("70"));

  d = good;
  d["atmosphere"]["sky_radiance"] = {{"zenith_deg", {10, 90}},
                                     {"azimuth_deg", {0}},
                                     {"values", {{{0.1, 0.1}}, {{0.1, 0.1}}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /atmosphere/sky_radiance") && Contains("zenith_deg") &&
                                      Contains("start at 0"));
}

TEST_CASE("Scene file: a bad primitive count names its own key", "[scene_file]") {
  // Reference: STYLE.md "User errors point at the input".
  json d = withGround(baseScene());
  d["geometry"][0]["facets"] = 201;
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /geometry/0/facets") && Contains("201"));
  d["geometry"] = json::array({sphere(1, 2 * 601, {0, 0, 5})});  // 601 is prime: no UV split
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /geometry/0/triangles") && Contains("1202"));
}

TEST_CASE("Scene file: the effects key sets the planner's tolerance and modes", "[scene_file]") {
  json document = withGround(baseScene());
  // Reference: the defaults of docs/scene-format.md §8c.
  Scene scene = makeScene(document);
  CHECK(scene.effects.tolerance == 1e-3);
  CHECK(scene.effects.shadows == EffectMode::Auto);
  CHECK(scene.background.tolerance == 1e-3);
  document["effects"] = {{"tolerance", 1e-2}, {"shadows", "off"}, {"sky_view", "on"}, {"further_bounces", "off"}};
  scene = makeScene(document);
  CHECK(scene.effects.tolerance == 1e-2);
  CHECK(scene.background.tolerance == 1e-2);  // the bounce decision's default
  CHECK(scene.effects.shadows == EffectMode::Off);
  CHECK(scene.effects.skyView == EffectMode::On);
  CHECK(scene.effects.background == EffectMode::Auto);
  CHECK(scene.effects.furtherBounces == EffectMode::Off);

  document["effects"] = {{"sky_view", "sometimes"}};
  CHECK_THROWS_WITH(makeScene(document),
                    Contains("test.json: /effects/sky_view: expected \"auto\", \"on\" or \"off\""));
  document["effects"] = {{"shadow", "off"}};
  CHECK_THROWS_WITH(makeScene(document), Contains("/effects/shadow: unknown key"));
  document["effects"] = {{"background", "on"}};
  document["accuracy"]["background"] = {{"estimator", "none"}};
  CHECK_THROWS_WITH(makeScene(document), Contains("/effects/background: contradicts /accuracy/background/estimator"));
  document["effects"] = {{"further_bounces", "on"}};
  document["accuracy"]["background"] = {{"bounces", 2}};
  CHECK_THROWS_WITH(makeScene(document),
                    Contains("/effects/further_bounces: contradicts /accuracy/background/bounces"));
}

TEST_CASE("Scene file: an unknown geometry type, sky rule or background estimator lists the registered ones",
          "[scene_file]") {
  // Reference: the registries (scene/geometry_types.h, core/quadrature.h,
  // scene/background_estimators.h) and docs/scene-format.md §8, §8b, §9.
  const json good = withGround(baseScene());
  json d = good;
  d["geometry"][0]["type"] = "cube";
  CHECK_THROWS_WITH(makeScene(d),
                    Contains("test.json: /geometry/0/type: expected \"rectangle\", \"sphere\" or \"obj\", "
                             "got \"cube\"") &&
                        Contains("geometry types:") && Contains("\n    obj ") &&
                        Contains(geometryTypes().entries().front().doc));
  d = good;
  d["accuracy"] = {{"sky", {{"rule", "simpson"}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/sky/rule: expected \"rectangle\", \"trapezoid\", "
                                           "\"gauss\", \"fibonacci\" or \"adaptive\", got \"simpson\"") &&
                                      Contains("sky rules:") && Contains("\n    adaptive "));
  // accuracy.tolerance outside (0, 0.5], and a key of another rule, name the key.
  d = good;
  d["accuracy"] = {{"tolerance", 0.7}};
  CHECK_THROWS_WITH(makeScene(d),
                    Contains("test.json: /accuracy/tolerance: expected a tolerance in (0, 0.5], got 0.7"));
  d["accuracy"] = {{"tolerance", 0}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/tolerance: expected a tolerance in (0, 0.5], got 0"));
  d["accuracy"] = {{"sky", {{"rule", "adaptive"}, {"zenith_samples", 6}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/sky/zenith_samples: a key of the product rules only"));
  d["accuracy"] = {{"sky", {{"rule", "gauss"}, {"max_depth", 3}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/sky/max_depth: a key of the rule \"adaptive\" only"));
  d["accuracy"] = {{"sky", {{"max_depth", 13}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/sky/max_depth"));
  d["accuracy"] = {{"shadow_edges", "corner"}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/shadow_edges: expected \"area\" or \"centroid\""));
  d = good;
  d["accuracy"] = {{"background", {{"estimator", "radiosity"}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /accuracy/background/estimator: expected \"gathering\", "
                                           "\"exact\" or \"none\", got \"radiosity\"") &&
                                      Contains("background estimators:") && Contains("\n    exact "));
  for (const auto& e : backgroundEstimators().entries()) {
    d["accuracy"] = {{"background", {{"estimator", e.name}}}};
    CHECK(makeScene(d).background.estimator == e.value);
  }
}

TEST_CASE("Scene file: the store's basis is any registered lobe basis", "[scene_file]") {
  // Reference: lightfield/lobe_bases.h; the scene reader checks the names and orders itself
  // (the scene layer does not depend on the store format's layer).
  json d = withGround(baseScene());
  for (const std::string& name : lobeBases().names()) {
    d["output"] = {{"store", {{"basis", name}, {"order", 2}}}};
    CHECK(makeScene(d).store.basis == name);
  }
  d["output"] = {{"store", {{"basis", "wavelets"}}}};
  CHECK_THROWS_WITH(makeScene(d), Contains("test.json: /output/store/basis: expected \"sh\" or \"healpix\""));
}
