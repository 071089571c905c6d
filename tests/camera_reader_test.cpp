// Camera files (query/camera_reader.h): the three models from JSON, the orthographic
// pixel grid's geo-reference, the pushbroom's pointing keys, and errors that name the file
// and key. References: the footprint and sample distance written in the file, the store's
// origin and bounds, and flat-ground trigonometry for the pointed pushbroom.
#include "core/units.h"
#include "input_error_message.h"
#include "query/camera_models.h"
#include "query/camera_reader.h"
#include "query_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

namespace {

std::string errorOf(const json& camera) {
  return inputErrorOf([&] { cameraFromJson(camera, "camera.json", *sharedQueryFixture().store); });
}

}  // namespace

TEST_CASE("camera file: an orthographic view is a north-up grid of its footprint, geo-referenced", "[sensor]") {
  const QueryFixture& f = sharedQueryFixture();
  const CameraFile c = cameraFromJson({{"model", "orthographic"},
                                       {"view_zenith_deg", 20},
                                       {"view_azimuth_deg", 90},
                                       {"footprint_m", {-2, -1, 2, 1}},
                                       {"ground_sample_distance_m", 0.5},
                                       {"sensor_altitude_m", 800}},
                                      "camera.json", *f.store);
  REQUIRE(c.camera);
  CHECK(c.camera->width() == 8);
  CHECK(c.camera->height() == 4);
  REQUIRE(c.geo);
  CHECK(c.geo->left_m == -2);
  CHECK(c.geo->top_m == 1);
  CHECK(c.geo->pixelWidth_m == 0.5);
  CHECK(c.geo->pixelHeight_m == 0.5);
  // Pixel (0, 0)'s ray crosses z = 0 at its centre (−1.75, 0.75), going away from the sensor.
  const SensorRay ray = c.camera->ray(0);
  const Vec3d ground = ray.origin_m + ray.direction * (ray.origin_m.z / -ray.direction.z);
  CHECK(ground.x == Approx(-1.75));
  CHECK(ground.y == Approx(0.75));
  CHECK(ray.direction.y == Approx(-std::sin(0.349066)).margin(1e-6));  // toward the sensor: North (azimuth 90°)
  // The sensor is at 800 m up the view direction from a surface point.
  const Vec3d surface(0.3, 0.1, 0);
  CHECK(c.camera->sensorFor(ray, surface).z == Approx(800));
  // Footprint sampling: auto by default (0.5 m pixels over the fixture's triangles of 0.25 m
  // legs, longest edge 0.354 m: ⌈0.5 / 0.354⌉ = 2), or as given.
  CHECK(c.footprintSamples == 2);
  json given = {{"model", "orthographic"},
                {"footprint_m", {-2, -1, 2, 1}},
                {"ground_sample_distance_m", 0.5},
                {"sensor_distance_m", 0},
                {"footprint_samples", 5}};
  CHECK(cameraFromJson(given, "camera.json", *f.store).footprintSamples == 5);
  // Sub-ray (du, dv) = (½, ½) of pixel (0, 0) meets z = 0 at its south-east corner (−1.5, 0.5).
  const SensorRay corner = c.camera->rayThrough(0, 0.5, 0.5);
  const Vec3d cornerGround = corner.origin_m + corner.direction * (corner.origin_m.z / -corner.direction.z);
  CHECK(cornerGround.x == Approx(-1.5));
  CHECK(cornerGround.y == Approx(0.5));
}

TEST_CASE("camera file: pinhole and pushbroom rays", "[sensor]") {
  const QueryFixture& f = sharedQueryFixture();
  const CameraFile pinhole = cameraFromJson({{"model", "pinhole"},
                                             {"position_m", {0, -20, 10}},
                                             {"look_at_m", {0, 0, 0}},
                                             {"vertical_fov_deg", 30},
                                             {"width_px", 3},
                                             {"height_px", 3}},
                                            "camera.json", *f.store);
  CHECK(!pinhole.geo);
  const SensorRay centre = pinhole.camera->ray(4);  // the middle pixel looks at the look-at point
  CHECK((centre.direction - Vec3d(0, 20, -10).normalized()).length() < 1e-12);
  CHECK(centre.origin_m == Vec3d(0, -20, 10));
  const CameraFile broom = cameraFromJson({{"model", "pushbroom"},
                                           {"track_start_m", {0, -3}},
                                           {"track_end_m", {0, 3}},
                                           {"altitude_m", 100},
                                           {"swath_m", 4},
                                           {"pixels", 4},
                                           {"lines", 6}},
                                          "camera.json", *f.store);
  CHECK(broom.camera->width() == 4);
  CHECK(broom.camera->height() == 6);
  const SensorRay first = broom.camera->ray(0);  // line 0, leftmost pixel: West of a track flown North
  CHECK(first.origin_m.y == Approx(-2.5));
  CHECK(first.origin_m.z == 100);
  const Vec3d ground = first.origin_m + first.direction * (100 / -first.direction.z);
  CHECK(ground.x == Approx(-1.5));
  CHECK(ground.y == Approx(-2.5));
}

TEST_CASE("camera file: a pushbroom's roll_deg and pitch_deg point its line of sight", "[sensor]") {
  // Flying North at 100 m over z = 0: right is East. Reference: the centre ray meets the
  // ground H·tan r East of the platform and H·tan p / cos r North of it (pitch, then roll).
  const QueryFixture& f = sharedQueryFixture();
  json broom = {{"model", "pushbroom"},
                {"track_start_m", {0, -3}},
                {"track_end_m", {0, 3}},
                {"altitude_m", 100},
                {"swath_m", 4},
                {"pixels", 3},
                {"lines", 6}};
  const CameraFile nadir = cameraFromJson(broom, "camera.json", *f.store);
  broom["roll_deg"] = 20;
  broom["pitch_deg"] = -10;
  const CameraFile pointed = cameraFromJson(broom, "camera.json", *f.store);
  CHECK(!pointed.geo);  // not a north-up grid: no geo-transform for the raster writers
  const SensorRay centre = pointed.camera->ray(1);
  CHECK(centre.origin_m == nadir.camera->ray(1).origin_m);
  const Vec3d ground = centre.origin_m + centre.direction * (100 / -centre.direction.z);
  const double r = radiansFromDegrees(20), p = radiansFromDegrees(-10);
  CHECK(ground.x - centre.origin_m.x == Approx(100 * std::tan(r)).epsilon(1e-12));
  CHECK(ground.y - centre.origin_m.y == Approx(100 * std::tan(p) / std::cos(r)).epsilon(1e-12));
  const json described = pointed.camera->describe();
  CHECK(described["roll_deg"].get<double>() == Approx(20).epsilon(1e-12));
  CHECK(described["pitch_deg"].get<double>() == Approx(-10).epsilon(1e-12));
}

TEST_CASE("camera file: errors name the file and key", "[sensor]") {
  CHECK_THAT(errorOf({{"model", "fisheye"}}), Contains("camera.json: /model"));
  // The registry's message (query/camera_models.h): every camera model with what it is.
  CHECK_THAT(errorOf({{"model", "fisheye"}}),
             Contains(
                 "camera.json: /model: expected \"pinhole\", \"orthographic\" or \"pushbroom\", got \"fisheye\"") &&
                 Contains("camera models:") && Contains("\n    pushbroom "));
  CHECK_THAT(errorOf({{"model", "pinhole"},
                      {"position_m", {0, 0, -5}},
                      {"look_at_m", {0, 0, 0}},
                      {"vertical_fov_deg", 30},
                      {"width_px", 3},
                      {"height_px", 3}}),
             Contains("/position_m") && Contains("lowest surface"));
  CHECK_THAT(errorOf({{"model", "pinhole"},
                      {"position_m", {0, 0, 5}},
                      {"look_at_m", {0, 0, 5}},
                      {"vertical_fov_deg", 30},
                      {"width_px", 3},
                      {"height_px", 3}}),
             Contains("camera.json") && Contains("look_at_m"));
  CHECK_THAT(errorOf({{"model", "orthographic"}, {"footprint_m", {0, 0, 1, 1}}, {"ground_sample_distance_m", 0.1}}),
             Contains("sensor_distance_m"));
  for (const json& samples : {json(0), json(17), json("many")}) {
    CHECK_THAT(errorOf({{"model", "orthographic"},
                        {"footprint_m", {0, 0, 1, 1}},
                        {"ground_sample_distance_m", 0.1},
                        {"sensor_distance_m", 0},
                        {"footprint_samples", samples}}),
               Contains("camera.json: /footprint_samples"));
  }
  CHECK_THAT(errorOf({{"model", "orthographic"},
                      {"footprint_m", {0, 0, 1, 1}},
                      {"ground_sample_distance_m", 0.1},
                      {"sensor_altitude_m", 1}}),
             Contains("/sensor_altitude_m") && Contains("highest surface"));
  CHECK_THAT(errorOf({{"model", "pushbroom"},
                      {"track_start_m", {0, 0}},
                      {"track_end_m", {0, 0}},
                      {"altitude_m", 100},
                      {"swath_m", 4},
                      {"pixels", 4},
                      {"lines", 6}}),
             Contains("camera.json") && Contains("coincide"));
  const json broom = {{"model", "pushbroom"},
                      {"track_start_m", {0, -3}},
                      {"track_end_m", {0, 3}},
                      {"altitude_m", 100},
                      {"swath_m", 4},
                      {"pixels", 3},
                      {"lines", 6}};
  json rolled = broom;
  rolled["roll_deg"] = 90;
  CHECK_THAT(errorOf(rolled), Contains("camera.json: /roll_deg") && Contains("between -90 and 90"));
  rolled["roll_deg"] = -120.5;
  CHECK_THAT(errorOf(rolled), Contains("camera.json: /roll_deg"));
  json pitched = broom;
  pitched["pitch_deg"] = "ten";
  CHECK_THAT(errorOf(pitched), Contains("camera.json: /pitch_deg") && Contains("ten"));
  json wide = broom;  // a 400 m swath at 100 m spans ±63.4°: a roll of 30° lifts its right edge above the horizon
  wide["swath_m"] = 400;
  wide["roll_deg"] = 30;
  CHECK_THAT(errorOf(wide),
             Contains("camera.json") && Contains("roll_deg = 30") && Contains("right edge") && Contains("horizon"));
  json yawed = broom;
  yawed["yaw_deg"] = 5;
  CHECK_THAT(errorOf(yawed), Contains("yaw_deg"));
  CHECK_THAT(errorOf({{"model", "pinhole"},
                      {"position_m", {0, -20, 10}},
                      {"look_at_m", {0, 0, 0}},
                      {"fov", 3},
                      {"vertical_fov_deg", 30},
                      {"width_px", 3},
                      {"height_px", 3}}),
             Contains("fov"));
}
