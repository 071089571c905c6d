// Sun position from date, time and place (atmosphere/solar_geometry.h), the Earth–Sun
// distance factor, and the "sun" keys of the scene file.
#include "atmosphere/solar_geometry.h"
#include "core/error.h"
#include "core/units.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("Sun position: the SPA paper's example within 0.01 degrees", "[sun_position]") {
  // Reference: Reda & Andreas (2004), NREL/TP-560-34302, Table A5.1: 17 October 2003,
  // 12:30:30 local time (UTC−7), latitude 39.742476°, longitude −105.1786°: topocentric
  // elevation without refraction e0 = 39.872046° (zenith 50.127954°), azimuth 194.34024°
  // (compass, from North eastward). World azimuth = 90° − compass.
  const UtcTime t = parseUtcTime("2003-10-17T19:30:30Z", "test");
  const Sun sun = sunPosition(t, 39.742476, -105.1786);
  CHECK(degreesFromRadians(sun.zenith_rad) == Approx(50.127954).margin(0.01));
  CHECK(degreesFromRadians(sun.azimuth_rad) == Approx(360 + 90 - 194.34024).margin(0.01));
  CHECK(dayOfYear(t) == 290);
}

TEST_CASE("Sun position: noon at the equinox and the solstice", "[sun_position]") {
  // Reference: at solar noon the zenith is |latitude − declination|; declination ≈ 0 at the
  // March equinox (2024-03-20 03:06 UTC) and +23.44° at the June solstice (2024-06-20 20:51 UTC),
  // Astronomical Almanac; noon on the Greenwich meridian within the equation of time (±16 min):
  // the sun is then due South (world azimuth 270°) for a northern latitude.
  Sun s = sunPosition(parseUtcTime("2024-03-20T12:07:30", "test"), 45, 0);
  CHECK(degreesFromRadians(s.zenith_rad) == Approx(45).margin(0.2));
  CHECK(degreesFromRadians(s.azimuth_rad) == Approx(270).margin(0.5));
  s = sunPosition(parseUtcTime("2024-06-20T12:01:40Z", "test"), 23.44, 0);
  CHECK(degreesFromRadians(s.zenith_rad) == Approx(0).margin(0.1));
  // Sunrise side: at 06:00 UTC in June at 45° N on the Greenwich meridian the sun is in the
  // north-east (compass 60–70°, world 20–30°) and low.
  s = sunPosition(parseUtcTime("2024-06-21T06:00", "test"), 45, 0);
  CHECK(degreesFromRadians(s.azimuth_rad) > 15);
  CHECK(degreesFromRadians(s.azimuth_rad) < 35);
  CHECK(degreesFromRadians(s.zenith_rad) > 70);
}

TEST_CASE("Earth-Sun distance factor: perihelion and aphelion", "[sun_position]") {
  // Reference: Earth–Sun distance 0.98329 AU at perihelion (about 3 January) and 1.01671 AU
  // at aphelion (about 4 July), Astronomical Almanac: (1/r)² = 1.03429 and 0.96740.
  CHECK(earthSunDistanceFactor(3) == Approx(1.03429).epsilon(1e-3));
  CHECK(earthSunDistanceFactor(185) == Approx(0.96740).epsilon(1e-3));
}

TEST_CASE("Sun keys: date and place instead of angles; errors name the key", "[sun_position]") {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  document["sun"] = {{"date_time_utc", "2003-10-17T19:30:30Z"},
                     {"latitude_deg", 39.742476},
                     {"longitude_deg", -105.1786}};
  const Scene scene = makeScene(document);
  CHECK(degreesFromRadians(scene.sun.zenith_rad) == Approx(50.128).margin(0.01));
  CHECK(scene.sun.dayOfYear == 290);

  document["sun"]["zenith_deg"] = 10;
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/sun/zenith_deg") && Catch::Contains("not both"));
  document["sun"] = {{"date_time_utc", "2003-13-17T19:30"}, {"latitude_deg", 0}, {"longitude_deg", 0}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/sun/date_time_utc") && Catch::Contains("YYYY-MM-DD"));
  document["sun"] = {{"zenith_deg", 10}, {"latitude_deg", 0}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/sun/latitude_deg"));
}
