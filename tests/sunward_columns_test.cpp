// The fast path terms of the built-in atmosphere (ClearSkyAtmosphere::path: sun-ward
// columns from atmosphere/sunward_columns.h, coarse path rule) against two independent
// references: the nested integrals they replace (pathByNestedIntegrals: a sun-ward
// integral at every node of a 5 m-graded rule), and the closed form of single scattering
// along a short horizontal path.
#include "atmosphere/clear_sky_atmosphere.h"
#include "atmosphere/sunward_columns.h"
#include "core/units.h"
#include "sun_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

double relative(double value, double reference) {
  return std::abs(value - reference) / std::max(std::abs(reference), 1e-300);
}

}  // namespace

TEST_CASE("Sun-ward columns: the table against the direct integral", "[sunward_columns]") {
  // Reference: SlantPath::columns from each point toward the sun (6-point Gauss-Legendre on
  // 5 m-graded pieces). What matters is the optical depth τ_column·Δcolumn with τ_column up to
  // ~3 (ozone at 300 nm): an error below 2e-7 of a column is below 1e-6 in the transmittance.
  // The air, aerosol and water columns agree to ~1e-13; the ozone column's logarithm bends
  // across the layer (20–30 km: ~1e-7).
  const SlantPath slant(VerticalProfiles{});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (double zenith : {0.0, 0.05, 30.0, 60.0, 80.0, 84.0}) {
    const Sun sun = sunAt(zenith, 130);
    const SunwardColumns table(slant, sun.towardSun());
    REQUIRE(!table.empty());
    double largest = 0;
    for (int i = 0; i < 200; ++i) {
      // Altitudes from 900 m below the surface to 150 km, horizontal offsets up to 7 km.
      const double h = i < 150 ? -900 + 20000 * unit(random) : 150e3 * unit(random);
      const Vec3d point(1.4e4 * unit(random) - 7e3, 1.4e4 * unit(random) - 7e3, h);
      Columns fast;
      REQUIRE(table.at(point, fast));
      const Columns direct = slant.columns(point, sun.towardSun(), std::numeric_limits<double>::infinity(), nullptr);
      for (const auto& [f, d] : {std::pair{fast.air, direct.air}, std::pair{fast.aerosol, direct.aerosol},
                                 std::pair{fast.water, direct.water}, std::pair{fast.ozone, direct.ozone}}) {
        largest = std::max(largest, std::abs(f - d) / std::max(d, 1.0));
        if (d > 1e-30) largest = std::max(largest, 1e-3 * relative(f, d));  // and within 2e-4 relative
      }
    }
    INFO("sun zenith " << zenith << " deg");
    CHECK(largest < 2e-7);
  }
  // Outside the table: far from the origin (the sun's angle moves by more than 2e-3 rad),
  // above 30 scale heights, more than 1 km below the surface; a sun lower than 85°.
  const SunwardColumns table(slant, sunAt(30, 0).towardSun());
  Columns unused;
  CHECK(!table.at(Vec3d(2e4, 0, 0), unused));
  CHECK(!table.at(Vec3d(0, 0, 2.5e5), unused));
  CHECK(!table.at(Vec3d(0, 0, -1.5e3), unused));
  CHECK(SunwardColumns(slant, sunAt(86, 0).towardSun()).empty());
}

TEST_CASE("Path terms: the fast path against the nested integrals", "[sunward_columns]") {
  // Reference: pathByNestedIntegrals (the implementation path() had before the table, one
  // 5 m-graded rule with a sun-ward integral at every node). Two grids: Beer's law only (the
  // coarse path rule: 8 nm at the ozone edge, the visible), and 10 nm bands in the oxygen and
  // water absorption (760, 940 nm: the fine rule). Bounds: L_path 1e-8 up to a 70° sun, 2e-6
  // at 84° (docs/atmosphere.md: 5e-9 and 9e-7 measured).
  const std::vector<SpectralGrid> grids = {SpectralGrid({{312, 8}, {450, 0}, {550, 0}, {650, 0}}),
                                           SpectralGrid({{760, 10}, {940, 10}})};
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::pair<Vec3d, Vec3d>> paths = {
      {Vec3d(0, 0, 0), Vec3d(25, -25, 20)},              // the bench's 40 m path
      {Vec3d(3, -2, 0), Vec3d(-60, 30, 300)},            // a flight line 300 m up
      {Vec3d(0, 0, 50), Vec3d(1e4, 0, 50)},              // 10 km horizontal
      {Vec3d(0, 0, 12), Vec3d(0, 0, 0.5)},               // downward
      {Vec3d(400, 300, 0), Vec3d(4e3, 2e3, 3e3)},        // slant to 3 km
      {Vec3d(0, 0, 0), Vec3d(2e5, 1e5, 8e5)},            // a satellite
      {Vec3d(5e3, -8e3, 10), Vec3d(5e3, -8e3, 10.001)},  // 1 mm, 9.4 km from the origin
  };
  for (int i = 0; i < 12; ++i) {  // the bench's hemisphere: 30–60 m, view zenith 0–60°
    const Vec3d target(10 * unit(random) - 5, 10 * unit(random) - 5, 0);
    const Vec3d view = directionFromAngles(radiansFromDegrees(60 * unit(random)), 2 * kPi * unit(random));
    paths.push_back({target, target + view * (30 + 30 * unit(random))});
  }
  for (const SpectralGrid& grid : grids) {
    for (double zenith : {0.0, 35.0, 70.0, 84.0}) {
      const ClearSkyAtmosphere a(ClearSkyParameters{}, grid, sunAt(zenith, 60));
      REQUIRE(a.usesCoarsePathRule() == (&grid == &grids.front()));
      double tauError = 0, radianceError = 0;
      for (const auto& [surface, sensor] : paths) {
        const PathTerms fast = a.path(surface, sensor);
        const PathTerms nested = a.pathByNestedIntegrals(surface, sensor);
        for (std::size_t c = 0; c < grid.size(); ++c) {
          tauError = std::max(tauError, relative(fast.transmittance[c], nested.transmittance[c]));
          radianceError = std::max(radianceError, relative(fast.radiance[c], nested.radiance[c]));
        }
      }
      INFO("sun zenith " << zenith << ", channels from " << grid[0].centre_nm << " nm");
      CHECK(tauError < 1e-9);
      CHECK(radianceError < (zenith <= 70 ? 1e-8 : 2e-6));
    }
  }
}

TEST_CASE("Path terms: single scattering along a short horizontal path in closed form", "[sunward_columns]") {
  // Reference: Rayleigh scattering only (550 nm: no ozone, water or mixed-gas absorption; no
  // aerosol), sun at the zenith, a horizontal path of length ℓ at height z. Along it the
  // extinction β = τR e^{−z/H}/H is constant (the Earth's curvature lifts its far end by
  // ℓ²/2R = 3 mm) and the sun's transmittance is exp(−τR (e^{−z/H} − e^{−top/H})), so
  // L_path = E0 T_sun β P_R(90°)/(4π) (1 − e^{−βℓ})/β, P_R(90°) = 3/4, and τu = e^{−βℓ}.
  ClearSkyParameters p;
  p.column.water_cm = 0;
  p.column.ozone_atm_cm = 0;
  p.tau500 = 0;
  const ClearSkyAtmosphere a(p, SpectralGrid::fromList({550}), sunAt(0, 0));
  const double tauR = a.coefficientsAt(550).tau_rayleigh;
  const double H = p.profiles.airScaleHeight_m;
  const double top = SlantPath(p.profiles).top_m();
  for (double z : {2.0, 300.0, 2000.0}) {
    const double length = 200;
    const double beta = tauR * std::exp(-z / H) / H;
    const double sun = std::exp(-tauR * (std::exp(-z / H) - std::exp(-top / H)));
    const double expected =
        a.extraterrestrialIrradiance()[0] * sun * beta * 0.75 / (4 * kPi) * (1 - std::exp(-beta * length)) / beta;
    const PathTerms t = a.path(Vec3d(-length / 2, 0, z), Vec3d(length / 2, 0, z));
    INFO("height " << z << " m");
    CHECK(t.radiance[0] == Approx(expected).epsilon(1e-6));
    CHECK(t.transmittance[0] == Approx(std::exp(-beta * length)).epsilon(1e-9));
  }
}
