// Path terms of formula (14) in the built-in atmosphere (atmosphere/slant_path.h,
// ClearSkyAtmosphere::path): Beer–Lambert against an independent integration, the limits
// at zero distance and at the top of the atmosphere, monotonicity, and hard geometries.
#include "atmosphere/clear_sky_atmosphere.h"
#include "atmosphere/clear_sky_physics.h"
#include "core/units.h"
#include "sun_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// Rayleigh and aerosol only (no water vapour, no ozone; au = 0 at 550 nm), so τu is pure
// Beer–Lambert.
ClearSkyParameters scatterersOnly() {
  ClearSkyParameters p;
  p.column.water_cm = 0;
  p.column.ozone_atm_cm = 0;
  p.tau500 = 0.2;
  return p;
}

// exp(−∫ β ds) by the midpoint rule with a million steps, β(h) = τR/H_R e^{−h/H_R} + τa/H_a e^{−h/H_a},
// altitude from the spherical Earth written out here independently of slant_path.cpp.
double beerLambert(const ClearSkyAtmosphere& a, const Vec3d& from, const Vec3d& to, double wavelength_nm) {
  const clearsky::SpectralCoefficients k = a.coefficientsAt(wavelength_nm);
  const VerticalProfiles& v = a.parameters().profiles;
  const double R = 6371e3;
  const int n = 1000000;
  const Vec3d step = (to - from) / n;
  double tau = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3d p = from + step * (i + 0.5);
    const double h = std::sqrt(p.x * p.x + p.y * p.y + (p.z + R) * (p.z + R)) - R;
    tau += (k.tau_rayleigh / v.airScaleHeight_m * std::exp(-h / v.airScaleHeight_m) +
            k.tau_aerosol / v.aerosolScaleHeight_m * std::exp(-h / v.aerosolScaleHeight_m)) *
           step.length();
  }
  return std::exp(-tau);
}

}  // namespace

TEST_CASE("Path: Beer-Lambert along slant, horizontal and vertical paths", "[atmosphere_path]") {
  // Reference: beerLambert() above.
  const ClearSkyAtmosphere a(scatterersOnly(), SpectralGrid::fromList({550}), sunAt(30));
  const Vec3d ground(3, -2, 0);
  for (const Vec3d& sensor : {Vec3d(3, -2, 50), Vec3d(400, 300, 3000), Vec3d(10003, -2, 50), Vec3d(2e5, 1e5, 8e5)}) {
    INFO("sensor " << sensor.x << " " << sensor.y << " " << sensor.z);
    CHECK(a.path(ground, sensor).transmittance[0] == Approx(beerLambert(a, ground, sensor, 550)).epsilon(1e-6));
  }
  // A horizontal path 50 m up over 10 km.
  CHECK(a.path(Vec3d(0, 0, 50), Vec3d(1e4, 0, 50)).transmittance[0] ==
        Approx(beerLambert(a, Vec3d(0, 0, 50), Vec3d(1e4, 0, 50), 550)).epsilon(1e-6));
}

TEST_CASE("Path: zero distance, monotone in distance, top-of-atmosphere limit", "[atmosphere_path]") {
  const SpectralGrid grid = SpectralGrid::fromList({450, 550, 760, 940});
  const ClearSkyAtmosphere a(ClearSkyParameters{}, grid, sunAt(40, 90));
  const Vec3d ground(1, 2, 0);
  // Reference: formula (14) at d = 0 leaves the radiance unchanged.
  const PathTerms zero = a.path(ground, ground);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    CHECK(zero.transmittance[c] == 1.0);
    CHECK(zero.radiance[c] == 0.0);
  }
  // Reference: an integral of a non-negative extinction grows with distance (τu falls); from
  // the ground up the single-scattering source outweighs the attenuation (L_path grows).
  const Vec3d direction = directionFromAngles(radiansFromDegrees(35), radiansFromDegrees(200));
  std::vector<double> lastTau(grid.size(), 1.0), lastL(grid.size(), 0.0);
  for (double d : {1e-3, 1.0, 50.0, 500.0, 3e3, 2e4, 1e5, 9e5}) {
    const PathTerms t = a.path(ground, ground + direction * d);
    for (std::size_t c = 0; c < grid.size(); ++c) {
      INFO("distance " << d << " m, channel " << c);
      CHECK(t.transmittance[c] <= lastTau[c]);
      CHECK(t.radiance[c] >= lastL[c]);
      CHECK(std::isfinite(t.radiance[c]));
      lastTau[c] = t.transmittance[c];
      lastL[c] = t.radiance[c];
    }
  }
  // Reference: a vertical path to a satellite at 800 km holds the whole column: τu equals the
  // SPCTRAL2 transmittance of one air mass, Tr·Ta·Tw·To·Tu with M = 1 for every constituent.
  const PathTerms top = a.path(ground, ground + Vec3d(0, 0, 8e5));
  const clearsky::ColumnState& s = a.parameters().column;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const clearsky::SpectralCoefficients k = a.coefficientsAt(grid[c].centre_nm);
    const double column = std::exp(-(k.tau_rayleigh + k.tau_aerosol)) * clearsky::waterTransmittance(k, s, 1) *
                          clearsky::ozoneTransmittance(k, s, 1) * clearsky::mixedGasTransmittance(k, s, 1);
    CHECK(top.transmittance[c] == Approx(column).epsilon(1e-6));
  }
}

TEST_CASE("Path: single-scattering radiance against the plane-parallel solution", "[atmosphere_path]") {
  // Reference: single scattering in a plane-parallel layer of optical depth τ seen from the top
  // along the vertical (NOTES.md §2.3): L = E0 ω P(Θ) μs / [4π (μs + μv)] · [1 − exp(−τ (1/μs + 1/μv))],
  // μv = 1. Rayleigh only at 550 nm (no aerosol; no water, ozone or mixed-gas absorption there);
  // the spherical geometry of the model differs from the plane layer by < 1e-3 at θs = 30°.
  ClearSkyParameters p = scatterersOnly();
  p.tau500 = 0;
  const ClearSkyAtmosphere a(p, SpectralGrid::fromList({550}), sunAt(30));
  const PathTerms t = a.path(Vec3d(0, 0, 0), Vec3d(0, 0, 8e5));
  const double tau = a.coefficientsAt(550).tau_rayleigh;
  const double mus = std::cos(radiansFromDegrees(30)), muv = 1;
  const double cosTheta = -mus;  // the sun's beam goes down, the path's radiance up
  const double expected = a.extraterrestrialIrradiance()[0] * clearsky::rayleighPhase(cosTheta) * mus /
                          (4 * kPi * (mus + muv)) * (1 - std::exp(-tau * (1 / mus + 1 / muv)));
  CHECK(t.radiance[0] == Approx(expected).epsilon(1e-3));
  CHECK(t.transmittance[0] == Approx(std::exp(-tau)).epsilon(1e-6));
}

TEST_CASE("Path: hard geometries stay finite and non-negative", "[atmosphere_path]") {
  const SpectralGrid grid = SpectralGrid::fromList({300, 550, 4000});
  for (double zenith : {0.0, 89.9, 90.0, 100.0}) {
    const ClearSkyAtmosphere a(ClearSkyParameters{}, grid, sunAt(zenith, 30));
    for (const Vec3d& sensor :
         {Vec3d(0, 0, 1e-3), Vec3d(0, 0, 8e5), Vec3d(5e3, 0, 0), Vec3d(3e5, 0, 1e3), Vec3d(0, 1e6, 8e5)}) {
      const PathTerms t = a.path(Vec3d(0, 0, 0), sensor);
      for (std::size_t c = 0; c < grid.size(); ++c) {
        INFO("sun zenith " << zenith << ", sensor " << sensor.x << " " << sensor.y << " " << sensor.z << ", channel "
                           << c);
        CHECK((std::isfinite(t.transmittance[c]) && t.transmittance[c] >= 0 && t.transmittance[c] <= 1));
        CHECK((std::isfinite(t.radiance[c]) && t.radiance[c] >= 0));
        if (zenith >= 90) CHECK(t.radiance[c] == 0);
      }
    }
  }
  // A sensor 1 mm above the ground: τu within 1e-6 of 1, L_path tiny.
  const ClearSkyAtmosphere a(ClearSkyParameters{}, grid, sunAt(30));
  const PathTerms mm = a.path(Vec3d(0, 0, 0), Vec3d(0, 0, 1e-3));
  CHECK(mm.transmittance[1] == Approx(1).margin(1e-6));
  CHECK(mm.radiance[1] < 1e-6);
}
