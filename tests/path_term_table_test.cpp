// The path-term table (query/path_term_table.h) against direct Atmosphere::path calls
// on paths it was not checked on. Reference: the built-in clear sky's own path integral.
#include "atmosphere/atmosphere_reader.h"
#include "core/units.h"
#include "query/path_term_table.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <random>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

std::shared_ptr<const Atmosphere> clearSky(const SpectralGrid& grid, const Sun& sun) {
  const json a = {{"model", "clear_sky"}};
  return readAtmosphere(JsonReader(a, "test.json", "/atmosphere"), grid, sun);
}

struct Worst {
  double tau = 0, L = 0;
};

Worst compare(const PathTermTable& table, const Atmosphere& atmosphere, const std::vector<PathGeometry>& paths,
              std::size_t channels) {
  Worst w;
  std::vector<double> tau(channels), L(channels);
  for (const PathGeometry& p : paths) {
    table.at(p, tau.data(), L.data());
    const PathTerms direct = atmosphere.path(p.surface_m, p.sensor_m);
    for (std::size_t c = 0; c < channels; ++c) {
      w.tau = std::max(w.tau, std::abs(tau[c] / direct.transmittance[c] - 1));
      w.L = std::max(w.L, std::abs(L[c] / direct.radiance[c] - 1));
    }
  }
  return w;
}

}  // namespace

TEST_CASE("path-term table: a pinhole's paths, checked on 150 paths it did not check itself on", "[sensor]") {
  // A sensor 40 m from a 10 m scene (the default scene's geometry), 40° field of view:
  // paths from ground points and from a sphere 10–14 m up.
  const SpectralGrid grid = SpectralGrid::fromList({450, 550, 650});
  Sun sun;
  sun.zenith_rad = radiansFromDegrees(35);
  sun.azimuth_rad = radiansFromDegrees(200);
  const auto atmosphere = clearSky(grid, sun);
  const Vec3d sensor(25, -25, 20);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<PathGeometry> paths;
  for (int i = 0; i < 20000; ++i) {
    const bool onSphere = i % 5 == 0;
    const Vec3d surface = onSphere
                              ? Vec3d(0, 0, 12) + directionFromAngles(kPi * unit(random), 2 * kPi * unit(random)) * 2.0
                              : Vec3d(10 * unit(random) - 5, 10 * unit(random) - 5, 0);
    paths.push_back({surface, sensor});
  }
  const PathTermTable table(*atmosphere, Vec3d(0, 0, 0), paths.size(), [&](std::size_t i) { return paths[i]; },
                            {0, 1, 2});
  const PathTableQuality& q = table.quality();
  CAPTURE(q.atmosphereCalls, q.nodes[0], q.nodes[1], q.nodes[2], q.nodes[3], q.largestTauError,
          q.largestPathRadianceError);
  CHECK(q.nodes[3] == 1);  // one sensor height: no height axis
  CHECK(q.largestTauError <= 1e-4);
  CHECK(q.largestPathRadianceError <= 1e-4);
  const std::vector<PathGeometry> unseen(paths.begin() + 7, paths.begin() + 7 + 150);
  const Worst w = compare(table, *atmosphere, unseen, grid.size());
  CAPTURE(w.tau, w.L);
  CHECK(w.tau <= 2e-4);
  CHECK(w.L <= 2e-4);
}

TEST_CASE("path-term table: zero-length paths are exact and an empty query needs no call", "[sensor]") {
  // Reference: Atmosphere::path's contract, τu = 1 and L_path = 0 when the points coincide.
  const SpectralGrid grid = SpectralGrid::fromList({500});
  const auto atmosphere = clearSky(grid, Sun{});
  const std::vector<PathGeometry> paths{{Vec3d(1, 2, 3), Vec3d(1, 2, 3)}};
  const PathTermTable table(*atmosphere, Vec3d(0, 0, 0), paths.size(), [&](std::size_t i) { return paths[i]; }, {0});
  double tau = 0, L = 1;
  table.at(paths[0], &tau, &L);
  CHECK(tau == 1.0);
  CHECK(L == 0.0);
  CHECK(table.quality().atmosphereCalls == 0);
}

TEST_CASE("path-term table: slant views from orbit keep the far end's altitude", "[sensor]") {
  // Reference: direct Atmosphere::path calls. A sensor 700 km up sees the scene 45° and 30°
  // off nadir, 700 and 404 km away horizontally: placed at the wrong end, the surface point
  // would sit x²/2R ≈ 38 km up on the clear sky's spherical Earth.
  const SpectralGrid grid = SpectralGrid::fromList({450, 550, 650});
  const auto atmosphere = clearSky(grid, Sun{});
  for (const double zenith_deg : {10.0, 30.0, 45.0}) {
    CAPTURE(zenith_deg);
    const double offset = 7e5 * std::tan(radiansFromDegrees(zenith_deg));
    std::vector<PathGeometry> single{{Vec3d(-3, 0, 0), Vec3d(offset - 3, 0, 7e5)}};
    const PathTermTable one(*atmosphere, Vec3d(0, 0, 0), 1, [&](std::size_t i) { return single[i]; }, {0, 1, 2});
    const Worst w1 = compare(one, *atmosphere, single, grid.size());
    CAPTURE(w1.tau, w1.L);
    CHECK(w1.tau <= 1e-6);
    CHECK(w1.L <= 1e-6);
    // An orthographic view: parallel paths from a 10 m x 10 m footprint, one sensor each.
    std::vector<PathGeometry> parallel;
    for (int i = 0; i < 400; ++i) {
      const Vec3d surface(-5 + 0.5 * (i % 20), -5 + 0.5 * (i / 20), 0.1 * (i % 7));
      parallel.push_back({surface, surface + Vec3d(offset, 0, 7e5)});
    }
    const PathTermTable table(*atmosphere, Vec3d(0, 0, 0), parallel.size(), [&](std::size_t i) { return parallel[i]; },
                              {0, 1, 2});
    CAPTURE(table.quality().largestTauError, table.quality().largestPathRadianceError);
    CHECK(std::max(table.quality().largestTauError, table.quality().largestPathRadianceError) <= 1e-4);
    const std::vector<PathGeometry> unseen(parallel.begin() + 3, parallel.begin() + 3 + 60);
    const Worst w = compare(table, *atmosphere, unseen, grid.size());
    CAPTURE(w.tau, w.L);
    CHECK(w.tau <= 2e-4);
    CHECK(w.L <= 2e-4);
  }
}
