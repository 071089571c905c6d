// The sky seen from a sensor above the ground (atmosphere/sky_share.h): the clear sky's
// single-scattering share against its closed form for a Rayleigh column, its limits, the
// uniform-source share of table atmospheres against the radiative-transfer integral and
// against the clear sky.
#include "atmosphere/clear_sky_atmosphere.h"
#include "atmosphere/isotropic_sky.h"
#include "atmosphere/sky_share.h"
#include "atmosphere/table_atmosphere.h"
#include "core/error.h"
#include "core/units.h"
#include "io/csv_table.h"
#include "sun_fixture.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// Rayleigh scattering alone: no aerosol, water vapour or ozone.
ClearSkyParameters rayleighOnly() {
  ClearSkyParameters p;
  p.tau500 = 0;
  p.column.water_cm = 0;
  p.column.ozone_atm_cm = 0;
  return p;
}

}  // namespace

TEST_CASE("sky share: a Rayleigh column under a zenith sun follows the closed form of single scattering", "[sky]") {
  // Reference: with the sun at the zenith and u = exp(−z/H) the air above z, the radiance
  // scattered into a ray of zenith θ (cosine μ) from above a point at height h is, for a
  // flat atmosphere of optical depth τ,
  //   S(h) ∝ ∫_0^{u_h} e^{−τu} e^{−τ(u_h − u)/μ} du = e^{−τu_h/μ} (e^{τu_h(1/μ − 1)} − 1) / (τ(1/μ − 1)),
  // → u_h e^{−τu_h} for μ = 1; the share is S(h)/S(0). The model's spherical Earth adds
  // (H/R) tan²θ ≈ 4e-4 to the air mass at 30°.
  const SpectralGrid grid = SpectralGrid::fromList({550});
  const ClearSkyAtmosphere atmosphere(rayleighOnly(), grid, sunAt(0));
  const double tau = atmosphere.coefficientsAt(550).tau_rayleigh, H = rayleighOnly().profiles.airScaleHeight_m;
  const auto scattered = [&](double u, double mu) {
    if (std::abs(mu - 1) < 1e-12) return u * std::exp(-tau * u);
    const double a = 1 / mu - 1;
    return std::exp(-tau * u / mu) * std::expm1(tau * u * a) / (tau * a);
  };
  for (const double zenith_deg : {0.0, 30.0}) {
    const Vec3d up = directionFromAngles(radiansFromDegrees(zenith_deg), radiansFromDegrees(70));
    for (const double h : {0.0, 300.0, 2000.0, 8000.0, 30000.0}) {
      const double expected = scattered(std::exp(-h / H), up.z) / scattered(1.0, up.z);
      CAPTURE(zenith_deg, h, tau);
      CHECK(atmosphere.skyShareAbove(Vec3d(0, 0, h), up)[0] == Approx(expected).epsilon(zenith_deg > 0 ? 1e-3 : 1e-4));
    }
  }
}

TEST_CASE("sky share: all of the sky at the ground, none above the atmosphere, less the higher", "[sky]") {
  // Reference: the definition, L_sky(h)/L_sky(0): 1 at h = 0, 0 above the top of the
  // atmosphere (SlantPath::top_m), decreasing with height in between.
  const SpectralGrid grid = SpectralGrid::fromList({400, 550, 870});
  const ClearSkyAtmosphere atmosphere(ClearSkyParameters{}, grid, sunAt(40, 30));
  for (const double zenith_deg : {0.0, 45.0, 80.0, 89.5}) {
    for (const double azimuth_deg : {30.0, 210.0}) {
      const Vec3d up = directionFromAngles(radiansFromDegrees(zenith_deg), radiansFromDegrees(azimuth_deg));
      CAPTURE(zenith_deg, azimuth_deg);
      std::vector<double> previous = atmosphere.skyShareAbove(Vec3d(10, -20, 0), up);
      for (const double s : previous) CHECK(s == Approx(1).epsilon(1e-12));
      for (const double h : {100.0, 1000.0, 5000.0, 20000.0}) {
        const std::vector<double> share = atmosphere.skyShareAbove(Vec3d(10, -20, h), up);
        for (std::size_t c = 0; c < share.size(); ++c) {
          CHECK(std::isfinite(share[c]));
          CHECK(share[c] > 0);
          // Near the horizon the ray from the ground crosses so much air that it sees the
          // sky of its first kilometres (L(0) = τ_below L(h) + L_below with τ_below ≪ 1): the
          // share may exceed 1 there, and decreases with height only from higher up.
          if (zenith_deg <= 45) CHECK(share[c] < previous[c]);
        }
        previous = share;
      }
      for (const double s : atmosphere.skyShareAbove(Vec3d(0, 0, 700e3), up)) CHECK(s == 0);
    }
  }
}

TEST_CASE("sky share: a uniform source function against the radiative-transfer integral", "[sky]") {
  // Reference: dL/dt = J − L integrated with the trapezoidal rule down a slab from space
  // (t = 0) to the sensor (t = τ_above) and on to the ground (t = τ_total).
  const auto integrate = [](double opticalDepth) {
    const int steps = 200000;
    double L = 0;
    const double dt = opticalDepth / steps;
    for (int k = 0; k < steps; ++k) L += dt * (1 - L) / (1 + dt / 2);  // J = 1, trapezoid for dL/dt = 1 − L
    return L;
  };
  for (const auto& [tauBelow, tauTotal] : std::vector<std::pair<double, double>>{
           {0.0, 0.3}, {0.05, 0.3}, {0.29, 0.3}, {0.3, 0.3}, {1.0, 4.0}, {1e-9, 2e-9}}) {
    CAPTURE(tauBelow, tauTotal);
    const double expected = integrate(tauTotal - tauBelow) / integrate(tauTotal);
    CHECK(uniformSourceSkyShare(std::exp(-tauBelow), std::exp(-tauTotal)) == Approx(expected).epsilon(1e-6));
  }
  CHECK(uniformSourceSkyShare(1, 1) == 1);  // no extinction: no sky, nothing to share
}

namespace {

// A table atmosphere made of the clear sky's own τu (at view zeniths 0–80° and the heights
// given) and τd at the sun's zenith.
TableAtmosphere tableOf(const ClearSkyAtmosphere& clear, const SpectralGrid& grid, const Sun& sun,
                        const std::vector<double>& heights) {
  std::string csv = "view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,L_path_W_m2_sr_nm\n";
  for (const double zenith_deg : {0.0, 30.0, 60.0, 80.0}) {
    for (const double h : heights) {
      const Vec3d u = directionFromAngles(radiansFromDegrees(zenith_deg), 0);
      const PathTerms terms = clear.path(u * (-h / u.z) + Vec3d(0, 0, h), Vec3d(0, 0, h));
      for (std::size_t c = 0; c < grid.size(); ++c) {
        csv += fmt::format("{},{},{},{:.17g},{:.17g}\n", zenith_deg, h, grid[c].centre_nm, terms.transmittance[c],
                           terms.radiance[c]);
      }
    }
  }
  DirectTransmittanceTable tau_d{{sun.zenith_rad}, {clear.directTransmittance(sun.zenith_rad)}};
  return TableAtmosphere("clear sky as tables", clear.extraterrestrialIrradiance(), tau_d,
                         std::make_unique<IsotropicSky>(std::vector<double>(grid.size(), 1.0), false),
                         PathTable::fromCsvTable(parseCsvTable(csv, "path.csv"), grid), sun.zenith_rad);
}

// The largest |Δshare| between two atmospheres over sensors at `heights` and three azimuths.
double largestDifference(const Atmosphere& a, const Atmosphere& b, double zenith_deg,
                         const std::vector<double>& heights) {
  double largest = 0;
  for (const double azimuth_deg : {0.0, 90.0, 180.0}) {
    const Vec3d up = directionFromAngles(radiansFromDegrees(zenith_deg), radiansFromDegrees(azimuth_deg));
    for (const double h : heights) {
      const std::vector<double> x = a.skyShareAbove(Vec3d(0, 0, h), up), y = b.skyShareAbove(Vec3d(0, 0, h), up);
      for (std::size_t c = 0; c < x.size(); ++c) largest = std::max(largest, std::abs(x[c] - y[c]));
    }
  }
  return largest;
}

}  // namespace

TEST_CASE("sky share: a table atmosphere's uniform source against the clear sky's single scattering", "[sky]") {
  const std::vector<double> heights{100, 1000, 3000, 10000};
  SECTION("where the source is uniform: a thin Rayleigh column, the sun at the zenith") {
    // Reference: the clear sky's own skyShareAbove. With one scatterer, no absorption and
    // τ ≈ 0.007 (1 000 nm) the sun reaches every height alike and the single-scattering
    // source per unit optical depth is the same all along the ray: both give the share of
    // the column above the sensor, to O(τ).
    const SpectralGrid grid = SpectralGrid::fromList({1000});
    const Sun sun = sunAt(0);
    const ClearSkyAtmosphere clear(rayleighOnly(), grid, sun);
    const TableAtmosphere table = tableOf(clear, grid, sun, heights);
    for (const double zenith_deg : {0.0, 30.0, 60.0}) {
      CAPTURE(zenith_deg);
      CHECK(largestDifference(table, clear, zenith_deg, heights) < 0.02);
    }
  }
  SECTION("the default clear sky: the approximation's error (docs/query.md)") {
    // Reference: the clear sky's skyShareAbove. Aerosol scatters low and forward, Rayleigh
    // higher, ozone absorbs at 22 km: the uniform source misses these by up to 0.35 of the
    // ground's sky at view zeniths to 60°, and cannot exceed 1 where the ray near the horizon
    // sees more sky from above (0.9 at 85°).
    const SpectralGrid grid = SpectralGrid::fromList({400, 550, 870});
    const Sun sun = sunAt(35, 0);
    const ClearSkyAtmosphere clear(ClearSkyParameters{}, grid, sun);
    const TableAtmosphere table = tableOf(clear, grid, sun, heights);
    for (const double zenith_deg : {0.0, 30.0, 60.0, 85.0}) {
      const double largest = largestDifference(table, clear, zenith_deg, heights);
      CAPTURE(zenith_deg, largest);
      CHECK(largest < (zenith_deg <= 60 ? 0.35 : 0.9));
    }
    for (const double s : table.skyShareAbove(Vec3d(0, 0, 0), Vec3d(0, 0, 1))) CHECK(s == 1);
    CHECK_THROWS_AS(table.skyShareAbove(Vec3d(0, 0, 20000), Vec3d(0, 0, 1)), InputError);
  }
}
