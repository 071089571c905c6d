// The pushbroom camera's pointing (query/pushbroom_camera.h): roll and pitch against the
// analytic flat-ground geometry, the mirror symmetry of ±roll, the nadir rays against the
// formula of the model before pointing existed, the horizon check, and a rolled image of
// the query fixture against the fixture's known plate and sphere.
#include "core/units.h"
#include "input_error_message.h"
#include "query/image_query.h"
#include "query/pushbroom_camera.h"
#include "query_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

namespace {

// A track heading N 36.87° E (along = (0.6, 0.8)), so right = along × Up = (0.8, −0.6):
// no axis of the frame is a world axis. H = 120 − 20 = 100 m.
PushbroomSettings tiltedTrack(double roll_deg, double pitch_deg) {
  PushbroomSettings s;
  s.startX_m = 10, s.startY_m = -5, s.endX_m = 10 + 30, s.endY_m = -5 + 40;
  s.altitude_m = 120, s.groundZ_m = 20, s.swath_m = 60, s.pixels = 7, s.lines = 5;
  s.roll_rad = radiansFromDegrees(roll_deg), s.pitch_rad = radiansFromDegrees(pitch_deg);
  return s;
}
const Vec3d kAlong(0.6, 0.8, 0), kRight(0.8, -0.6, 0);
constexpr double kHeight_m = 100;

// The ray's meeting with z = 20 relative to the platform, as (across, along) offsets.
std::pair<double, double> groundOffset(const SensorRay& ray) {
  const Vec3d hit = ray.origin_m + ray.direction * (kHeight_m / -ray.direction.z);
  const Vec3d d = hit - ray.origin_m;
  return {d ^ kRight, d ^ kAlong};
}

std::size_t centreOfLine(const PushbroomCamera& c, std::size_t line) { return line * c.width() + c.width() / 2; }

}  // namespace

TEST_CASE("pushbroom: roll 0 and pitch 0 give the nadir model's rays bit for bit", "[sensor]") {
  // Reference: the ray formula of PushbroomCamera before pointing (commit 3fdb80f),
  // written out here: from the platform toward the nadir fan's point on the ground plane.
  const PushbroomSettings s = tiltedTrack(0, 0);
  const PushbroomCamera camera(s);
  const Vec3d track(s.endX_m - s.startX_m, s.endY_m - s.startY_m, 0);
  const Vec3d right = track.normalized() % Vec3d(0, 0, 1);
  for (std::size_t index = 0; index < camera.size(); ++index) {
    const double column = static_cast<double>(index % 7) + 0.5, line = static_cast<double>(index / 7) + 0.5;
    const double f = line / s.lines;
    const Vec3d platform(s.startX_m + f * (s.endX_m - s.startX_m), s.startY_m + f * (s.endY_m - s.startY_m),
                         s.altitude_m);
    const double across = (column - 0.5 * s.pixels) * s.swath_m / s.pixels;
    const Vec3d onGround = Vec3d(platform.x, platform.y, s.groundZ_m) + right * across;
    const SensorRay ray = camera.ray(index);
    CHECK(ray.origin_m == platform);
    CHECK(ray.direction == (onGround - platform).normalized());
  }
}

TEST_CASE("pushbroom: a roll r moves the centre ray H·tan r to the right of the track", "[sensor]") {
  for (const double roll : {25.0, -40.0, 60.0}) {
    const PushbroomCamera camera(tiltedTrack(roll, 0));
    for (std::size_t line = 0; line < camera.height(); ++line) {
      const auto [across, along] = groundOffset(camera.ray(centreOfLine(camera, line)));
      CHECK(across == Approx(kHeight_m * std::tan(radiansFromDegrees(roll))).epsilon(1e-12));
      CHECK(along == Approx(0).margin(1e-9));
    }
  }
}

TEST_CASE("pushbroom: a pitch p moves the centre ray H·tan p ahead along the track", "[sensor]") {
  for (const double pitch : {15.0, -30.0, 70.0}) {
    const PushbroomCamera camera(tiltedTrack(0, pitch));
    const auto [across, along] = groundOffset(camera.ray(centreOfLine(camera, 2)));
    CHECK(across == Approx(0).margin(1e-9));
    CHECK(along == Approx(kHeight_m * std::tan(radiansFromDegrees(pitch))).epsilon(1e-12));
  }
}

TEST_CASE("pushbroom: pitch then roll puts the centre ray at (H·tan r, H·tan p / cos r)", "[sensor]") {
  // Reference: the forward-tilted down vector (sin p, 0, −cos p) in (along, right, up),
  // turned by r about the track: (sin p, cos p·sin r, −cos p·cos r), scaled to height H.
  const double r = radiansFromDegrees(35), p = radiansFromDegrees(-20);
  const PushbroomCamera camera(tiltedTrack(35, -20));
  const auto [across, along] = groundOffset(camera.ray(centreOfLine(camera, 4)));
  CHECK(across == Approx(kHeight_m * std::tan(r)).epsilon(1e-12));
  CHECK(along == Approx(kHeight_m * std::tan(p) / std::cos(r)).epsilon(1e-12));
}

TEST_CASE("pushbroom: every pixel of a rolled line meets the ground at H·tan(r + atan(u/H))", "[sensor]") {
  // Reference: the nadir fan's pixel at across-track offset u looks atan(u/H) from nadir in
  // the across-track plane; a roll adds r to that angle. Footprints grow as 1/cos² of it.
  const double r = radiansFromDegrees(50);
  const PushbroomSettings s = tiltedTrack(50, 0);
  const PushbroomCamera camera(s);
  for (int column = 0; column < s.pixels; ++column) {
    const double u = (column + 0.5 - 0.5 * s.pixels) * s.swath_m / s.pixels;
    const auto [across, along] = groundOffset(camera.ray(static_cast<std::size_t>(column)));
    CHECK(across == Approx(kHeight_m * std::tan(r + std::atan(u / kHeight_m))).epsilon(1e-12));
    CHECK(along == Approx(0).margin(1e-9));
  }
}

TEST_CASE("pushbroom: rolls +r and −r give rays mirrored about the track's vertical plane", "[sensor]") {
  // Reference: reflection across the vertical plane through the track maps column c to
  // column pixels − 1 − c and negates the across-track component only.
  const PushbroomCamera plus(tiltedTrack(33, 12)), minus(tiltedTrack(-33, 12));
  for (std::size_t line = 0; line < 5; ++line) {
    for (std::size_t column = 0; column < 7; ++column) {
      const Vec3d a = plus.ray(line * 7 + column).direction, b = minus.ray(line * 7 + 6 - column).direction;
      CHECK((a ^ kRight) == Approx(-(b ^ kRight)).margin(1e-14));
      CHECK((a ^ kAlong) == Approx(b ^ kAlong).margin(1e-14));
      CHECK(a.z == Approx(b.z).margin(1e-14));
    }
  }
}

TEST_CASE("pushbroom: a pointing that lifts an edge of the swath to the horizon is an error", "[sensor]") {
  // The swath 60 m at H = 100 m spans ±16.70° (atan 0.3): a roll of 73.2° keeps the right
  // edge at 89.9°, a roll of 73.4° puts it at 90.1°.
  CHECK(inputErrorOf([] { PushbroomCamera camera(tiltedTrack(73.2, 0)); }).empty());
  CHECK_THAT(inputErrorOf([] { PushbroomCamera camera(tiltedTrack(73.4, 0)); }),
             Contains("right edge") && Contains("horizon") && Contains("roll_deg = 73.4"));
  CHECK_THAT(inputErrorOf([] { PushbroomCamera camera(tiltedTrack(-73.4, 0)); }), Contains("left edge"));
  CHECK_THAT(inputErrorOf([] { PushbroomCamera camera(tiltedTrack(0, 90)); }), Contains("pitch_deg"));
}

TEST_CASE("pushbroom: a rolled image of the fixture sees the plate where its rays meet it", "[sensor]") {
  // Reference: the fixture's geometry (a 6 m × 6 m plate on z = 0 centred on the origin,
  // a sphere of radius 1 at (0.3, −0.2, 2.5)); a voxel widens surfaces by at most
  // √3·h/2 = 0.22 m, so pixels 0.5 m clear of every edge are classified with certainty.
  const QueryFixture& f = sharedQueryFixture();
  PushbroomSettings s;
  const double roll = radiansFromDegrees(30), height = 40;
  s.startX_m = s.endX_m = -height * std::tan(roll);  // the centre ray meets the plate's middle line
  s.startY_m = -2, s.endY_m = 2, s.altitude_m = height, s.swath_m = 8, s.pixels = 16, s.lines = 8;
  s.roll_rad = roll;
  const PushbroomCamera camera(s);
  const SpectralImage image = renderSensorImage(f.query(), camera, std::nullopt);
  int seen = 0, clear = 0;
  for (std::size_t index = 0; index < camera.size(); ++index) {
    const SensorRay ray = camera.ray(index);
    const Vec3d g = camera.onGround(ray);
    const Vec3d toCentre = Vec3d(0.3, -0.2, 2.5) - ray.origin_m;
    const double missesSphereBy = (toCentre - ray.direction * (toCentre ^ ray.direction)).length() - 1;
    const int column = static_cast<int>(index % camera.width()), row = static_cast<int>(index / camera.width());
    for (std::size_t c = 0; c < image.channels(); ++c) REQUIRE(std::isfinite(image.at(column, row, c)));
    if (missesSphereBy < 0.5) continue;
    const double inside = 3 - std::max(std::abs(g.x), std::abs(g.y));
    if (inside > 0.5) {
      ++seen;
      CHECK(image.surfaceSeen[index] == 1);
      CHECK(image.at(column, row, 0) > 0);
    } else if (inside < -0.5) {
      ++clear;
      CHECK(image.surfaceSeen[index] == 0);
      CHECK(image.at(column, row, 0) == 0);
    }
  }
  CHECK(seen > 20);
  CHECK(clear > 20);
  CHECK(image.metadata["rays"]["roll_deg"].get<double>() == Approx(30).epsilon(1e-12));
}
