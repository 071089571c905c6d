// Footprint sampling (query/footprint_sampling.h): a pixel larger than the surface detail is
// the mean of what it covers. Reference: a checkerboard of 1 m Lambertian squares under an
// open sky, where every facet of one material has the same formula (13), so a 4 m pixel
// covering 8 squares of each is exactly their mean (analytic area fraction ½).
#include "core/units.h"
#include "query/footprint_sampling.h"
#include "query/image_query.h"
#include "query/orthographic_camera.h"
#include "query_fixture.h"

#include <catch2/catch.hpp>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

json checkerboard() {
  json d = baseScene();
  d["materials"] = {{"bright", {{"reflectance", 0.6}}}, {"dark", {{"reflectance", 0.1}}}};
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 0}};
  d["accuracy"]["background"] = {{"estimator", "none"}};
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      json square = rectangle(1, 1, 2, {-3.5 + i, -3.5 + j, 0});
      square["material"] = (i + j) % 2 ? "dark" : "bright";
      d["geometry"].push_back(square);
    }
  }
  return d;
}

OrthographicCamera nadir(double gsd_m) {
  OrthographicSettings s;
  s.west_m = s.south_m = -4;
  s.east_m = s.north_m = 4;
  s.groundSampleDistance_m = gsd_m;
  s.sensor = OrthographicSettings::Sensor::AtDistance;
  s.sensorDistance_m = 0;
  return OrthographicCamera(s, 10);
}

}  // namespace

TEST_CASE("footprint sampling: a 4 m pixel over 1 m squares is the mean of both materials", "[footprint]") {
  const QueryFixture f(checkerboard(), "sh", 4, 0.5);
  const Scene& scene = f.simulated->scene;
  const std::size_t C = scene.grid.size();
  // L_o (13) of one facet of each material toward the nadir view.
  std::vector<float> bright(C), dark(C);
  for (std::size_t facet = 0; facet < scene.facets.size(); ++facet) {
    const bool isBright = scene.materials[scene.facets.material[facet]].name == "bright";
    f.simulated->radiance->toward(facet, {Vec3d(0, 0, 1)}, (isBright ? bright : dark).data());
  }
  REQUIRE(bright[0] > 3 * dark[0]);
  const OrthographicCamera camera = nadir(4);
  const SpectralImage sampled = renderSensorImage(f.surfaceQuery(), camera, std::nullopt, nullptr, 8);
  const SpectralImage centre = renderSensorImage(f.surfaceQuery(), camera, std::nullopt, nullptr, 1);
  REQUIRE(sampled.radiance.size() == 4 * C);
  CHECK(sampled.metadata.at("footprint_samples") == 64);
  for (std::size_t p = 0; p < 4; ++p) {
    CHECK(sampled.surfaceSeen[p] == 1);
    for (std::size_t c = 0; c < C; ++c) {
      CAPTURE(p, c);
      const double mean = 0.5 * (bright[c] + dark[c]);
      CHECK(sampled.radiance[p * C + c] == Approx(mean).epsilon(1e-5));
      // The centre ray alone sees one square: off by half the contrast.
      CHECK(std::abs(centre.radiance[p * C + c] - mean) > 0.4 * (bright[c] - dark[c]));
    }
  }
}

TEST_CASE("footprint sampling: auto takes the pixel size over the store's median triangle edge", "[footprint]") {
  const QueryFixture f(checkerboard(), "sh", 4, 0.5);
  // The squares' triangles: legs of 1 m, longest edge √2 m.
  CHECK(surfaceDetail_m(*f.store) == Approx(std::sqrt(2.0)).epsilon(1e-6));
  CHECK(autoFootprintSamples(nadir(4), *f.store) == 3);  // ⌈4 / √2⌉
  CHECK(autoFootprintSamples(nadir(0.5), *f.store) == 1);
  CHECK(autoFootprintSamples(nadir(100), *f.store) == kAutoFootprintSamplesMax);
  const RayList points({SensorRay{Vec3d(0, 0, 5), Vec3d(0, 0, -1)}});
  CHECK(autoFootprintSamples(points, *f.store) == 1);
}
