// The query's table of the sky's share above its sensors (query/sky_share_table.h) against
// direct calls of Atmosphere::skyShareAbove.
#include "atmosphere/clear_sky_atmosphere.h"
#include "core/units.h"
#include "query/at_sensor_radiance.h"
#include "query/sky_share_table.h"
#include "sun_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("sky share: the query's table against direct calls", "[sky][sensor]") {
  // Reference: Atmosphere::skyShareAbove at 500 rays that are not among the table's check
  // rays, for one sensor (a pinhole) and for sensors at many altitudes (every share called
  // for), with more rays than the call budget.
  const SpectralGrid grid = SpectralGrid::fromList({450, 650});
  const ClearSkyAtmosphere atmosphere(ClearSkyParameters{}, grid, sunAt(50, 120));
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (const bool oneSensor : {true, false}) {
    std::vector<SkyRayGeometry> rays;
    for (int i = 0; i < 5000; ++i) {
      const double mu = 0.02 + 0.98 * uniform(random), phi = 2 * kPi * uniform(random);
      const double z = oneSensor ? 1500 : 50 + 3000 * uniform(random);
      rays.push_back({Vec3d(3, 4, z), directionFromAngles(std::acos(mu), phi)});  // x, y do not matter
    }
    const Vec3d origin(0, 0, 120);
    const SensorQuery defaults;
    const SkyShareTable table(
        atmosphere, origin, rays.size(), [&](std::size_t i) { return rays[i]; }, {0, 1}, defaults.skyShareTolerance,
        defaults.skyShareCallBudget);
    REQUIRE(rays.size() > defaults.skyShareCallBudget);
    CAPTURE(oneSensor, table.quality().altitudeNodes, table.quality().zenithNodes, table.quality().azimuthNodes,
            table.quality().atmosphereCalls, table.quality().largestError);
    CHECK(table.quality().direct == !oneSensor);
    CHECK(table.quality().largestError <= defaults.skyShareTolerance);
    std::set<std::size_t> checked;  // the table's check rays (sky_share_table.cpp)
    for (std::size_t k = 0; k < 24; ++k) checked.insert((k * rays.size()) / 24);
    double largest = 0;  // at rays the table did not check
    for (std::size_t i = 5; i < rays.size(); i += 10) {
      if (checked.count(i)) continue;
      double share[2];
      table.at(rays[i], share);
      const std::vector<double> direct =
          atmosphere.skyShareAbove(Vec3d(3, 4, rays[i].sensor_m.z + origin.z), rays[i].direction);
      for (int c = 0; c < 2; ++c) largest = std::max(largest, std::abs(share[c] - direct[c]));
    }
    CAPTURE(largest);
    CHECK(largest <= (oneSensor ? table.quality().largestError : 0.0));
  }
}
