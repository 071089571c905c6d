// Sky irradiance, formula (5) (irradiance/sky_irradiance.h), against closed forms:
// π·Ls for an open horizontal facet, π·Ls·(1 + cos β)/2 for a tilted one under a sky that
// ends at the horizon, and the view factor of a sphere from a facet below it.
#include "core/units.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

const double kWavelengths[2] = {450, 650};

double Ls(std::size_t channel) { return linear(kAtmosphere.Ls_400, kAtmosphere.Ls_700, kWavelengths[channel]); }

// E_sky of the facets of one unoccluded rectangle.
SpectralField skyOnRectangle(const std::string& rule, int zenith, int azimuth, const json& rotate = {0, 0, 0},
                             bool belowHorizon = false) {
  json document = baseScene();
  document["accuracy"] = skySampling(rule, zenith, azimuth);
  document["geometry"] = json::array({rectangle(1, 1, 2, {0, 0, 0}, rotate)});
  if (belowHorizon) document["atmosphere"]["sky_radiance"]["below_horizon"] = true;
  return computeIrradiance(makeScene(document)).E_sky;
}

}  // namespace

TEST_CASE("Sky: an open horizontal facet under an isotropic sky gets pi Ls (Gauss)", "[sky_irradiance]") {
  // Reference: formula (5) with V = 1 and constant Ls: Ls ∫ cos θ dω = π Ls. With 12 Gauss
  // zenith nodes the quadrature is exact to 1e-12 (sky_quadrature_test.cpp); E_sky is stored
  // as float, so the pipeline result is checked to float rounding (2^-23 relative).
  const SpectralField E = skyOnRectangle("gauss", 12, 8);
  REQUIRE(E.facetCount == 2);
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t c = 0; c < 2; ++c) {
      CAPTURE(f, c);
      CHECK(std::abs(E.at(f, c) - kPi * Ls(c)) <= 1.2e-7 * kPi * Ls(c));
    }
  }
}

TEST_CASE("Sky: rectangle and trapezoid rules converge to pi Ls with order 2", "[sky_irradiance]") {
  // Reference: π Ls as above; both rules have an O(h²) error for this smooth integrand
  // (Euler–Maclaurin), so halving the zenith step h cuts the error four-fold. The observed
  // order log(e(h)/e(h/2))/log 2 must lie in 1.8..2.2. For the trapezoid rule the sample
  // count n has n − 1 intervals, so n = 5, 9, 17, 33, 65 halves h exactly.
  for (const std::string rule : {"rectangle", "trapezoid"}) {
    const int offset = rule == "trapezoid" ? 1 : 0;
    double previousError = 0;
    for (int intervals : {4, 8, 16, 32, 64}) {
      const SpectralField E = skyOnRectangle(rule, intervals + offset, 2);
      const double error = std::abs(E.at(0, 0) - kPi * Ls(0)) / (kPi * Ls(0));
      CAPTURE(rule, intervals, error, previousError);
      if (previousError > 0) {
        const double order = std::log2(previousError / error);
        CAPTURE(order);
        CHECK(order > 1.8);
        CHECK(order < 2.2);
      }
      previousError = error;
    }
  }
}

TEST_CASE("Sky: a facet tilted by beta sees pi Ls (1 + cos beta)/2 of a sky that ends at the horizon",
          "[sky_irradiance]") {
  // Reference: the view factor from a facet tilted by β to the sky hemisphere above the
  // horizon is (1 + cos β)/2 (the isotropic-sky tilt factor of Liu & Jordan; Duffie &
  // Beckman, Solar Engineering of Thermal Processes).
  // Tolerance: in the facet's frame the horizon cuts each zenith ring θ_i in at most two
  // points, and the periodic azimuth rule (midpoints of Nφ cells of width Δφ = 2π/Nφ) then
  // misjudges the covered arc by at most Δφ in total; weighted by Σ w_i cos θ_i sin θ_i = 1/2
  // this bounds the azimuth error by Ls Δφ/2 = π Ls/Nφ. The remaining zenith integral
  // has a square-root kink where the horizon is tangent to a ring; Gauss converges like
  // n^-3 there, well below 1e-4 of E with 64 nodes; plus float rounding.
  const int zenith = 64, azimuth = 2048;
  for (double beta_deg : {0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0}) {
    const SpectralField E = skyOnRectangle("gauss", zenith, azimuth, {beta_deg, 0, 0});
    const double beta = radiansFromDegrees(beta_deg);
    for (std::size_t c = 0; c < 2; ++c) {
      const double expected = kPi * Ls(c) * (1 + std::cos(beta)) / 2;
      const double tolerance = kPi * Ls(c) / azimuth + 1e-4 * expected + 1e-7 * kPi * Ls(c);
      for (std::size_t f = 0; f < 2; ++f) {
        CAPTURE(beta_deg, c, f, E.at(f, c), expected, tolerance);
        CHECK(std::abs(E.at(f, c) - expected) <= tolerance);
      }
    }
  }
}

TEST_CASE("Sky: with radiance below the horizon too, every open facet gets pi Ls (furnace)", "[sky_irradiance]") {
  // Reference: with the same Ls over the full sphere the horizon no longer cuts the
  // hemisphere, so any orientation gets π Ls, as accurately as the horizontal facet.
  for (double beta_deg : {37.0, 90.0, 150.0}) {
    const SpectralField E = skyOnRectangle("gauss", 12, 16, {beta_deg, 0, 0}, true);
    CAPTURE(beta_deg);
    CHECK(std::abs(E.at(0, 1) - kPi * Ls(1)) <= 1.2e-7 * kPi * Ls(1));
  }
}

TEST_CASE("Sky: the ground facet below a sphere loses the sphere's view factor (Gauss converges)", "[sky_irradiance]") {
  // Reference: a sphere of radius R whose centre is at distance d from a differential
  // facet, at angle α from its normal, and wholly above the facet's plane has view factor
  // F = (R/d)² cos α (Howell's catalogue of configuration factors, differential planar
  // element to sphere; on the axis, d = h: (R/h)²).
  // So E_sky = π Ls (1 − F). Scene of METHOD.md §4: R = 2 m, centre 12 m above the ground,
  // 2400 triangles. The ground is coplanar with the facet and cannot hide any of its sky,
  // so a coarse ground (21 × 21 cells, the origin in a cell centre) stands in for the
  // 20000-facet one and keeps the test fast. The polyhedral sphere is inscribed in the
  // true one; its smaller silhouette (< 1 % of F, F = 2.8 %) changes E by < 3e-4.
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 2 * 21 * 21), sphere(2, 2400, {0, 0, 12})});
  const double R = 2, h = 12;

  // The ground facet nearest the centre below the sphere.
  Scene scene = makeScene(document);
  std::size_t nearest = 0;
  for (std::size_t f = 0; f < 2 * 21 * 21; ++f) {
    const Vec3f& c = scene.facets.centroid_m[f];
    const Vec3f& n = scene.facets.centroid_m[nearest];
    if (c.x * c.x + c.y * c.y < n.x * n.x + n.y * n.y) nearest = f;
  }
  const Vec3f c = scene.facets.centroid_m[nearest];
  const double d = std::sqrt(c.x * c.x + c.y * c.y + (h - c.z) * (h - c.z));
  const double F = (R / d) * (R / d) * ((h - c.z) / d);
  const double expected = kPi * Ls(0) * (1 - F);
  CAPTURE(c.x, c.y, F, (R / h) * (R / h));
  CHECK(F == Approx((R / h) * (R / h)).epsilon(1e-3));  // the facet is near the axis

  std::cout << "\nSky irradiance of the ground facet below the sphere, Gauss rule, reference pi Ls (1 - F) = "
            << expected << " W m-2 nm-1 at 450 nm\n  zenith x azimuth   E_sky          relative error\n";
  double firstError = 0, lastError = 0;
  for (const auto& [zenith, azimuth] : {std::pair{6, 24}, std::pair{12, 48}, std::pair{24, 96}, std::pair{48, 96},
                                        std::pair{96, 96}, std::pair{192, 96}}) {
    document["accuracy"] = skySampling("gauss", zenith, azimuth);
    scene = makeScene(document);
    const SpectralField E = computeIrradiance(scene).E_sky;
    const double error = (E.at(nearest, 0) - expected) / expected;
    std::cout << "  " << zenith << " x " << azimuth << "\t     " << E.at(nearest, 0) << "\t" << error << "\n";
    if (firstError == 0) firstError = std::abs(error);
    lastError = std::abs(error);
  }
  CHECK(lastError < 2e-3);
  CHECK(lastError < firstError);
}
