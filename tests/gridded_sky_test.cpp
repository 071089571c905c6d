// GriddedSky (atmosphere/gridded_sky.h): bilinear interpolation over (zenith, azimuth)
// with periodic azimuth, and the sky integral (5) of gridded skies with known integrals.
#include "atmosphere/gridded_sky.h"
#include "core/direction.h"
#include "core/error.h"
#include "core/local_frame.h"
#include "core/units.h"
#include "scene_fixtures.h"
#include "simulate/simulation.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {


// A "sky_radiance" grid object with one azimuth node per listed azimuth and the same
// radiance at both table wavelengths, L(θ, φ) given in degrees.
json skyGrid(const std::vector<double>& zenith_deg, const std::vector<double>& azimuth_deg,
             const std::function<double(double, double)>& L) {
  json values = json::array();
  for (double z : zenith_deg) {
    json row = json::array();
    for (double a : azimuth_deg) row.push_back({L(z, a), L(z, a)});
    values.push_back(row);
  }
  return json{{"zenith_deg", zenith_deg}, {"azimuth_deg", azimuth_deg}, {"values", values}};
}

std::vector<double> evenlySpaced(double from, double to, int count) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(from + (to - from) * i / (count - 1));
  return v;
}

// Sky irradiance of the two facets of an unoccluded horizontal 1 m square, and of a second
// square tilted by 60°.
SpectralField skyIrradiance(const json& skyRadiance, int zenithSamples, int azimuthSamples) {
  json document = baseScene();
  document["atmosphere"]["sky_radiance"] = skyRadiance;
  document["accuracy"] = skySampling("gauss", zenithSamples, azimuthSamples);
  document["geometry"] = json::array({rectangle(1, 1, 2), rectangle(1, 1, 2, {5, 0, 0}, {60, 0, 0})});
  return computeIrradiance(makeScene(document)).E_sky;
}

}  // namespace

TEST_CASE("GriddedSky: bilinear inside a cell, node values at nodes", "[gridded_sky]") {
  // Reference: bilinear interpolation in (θ, φ) by hand. The sky finds θ and φ with the
  // polynomial acos and atan2 (2.5e-8 rad, core/polynomial_angles.h): values between nodes
  // agree to 1e-7 relative, not to the last bit.
  GriddedSky sky({0, radiansFromDegrees(30), radiansFromDegrees(90)}, {0, radiansFromDegrees(120), radiansFromDegrees(240)}, {{1}, {1}, {1}, {2}, {3}, {4}, {5}, {6}, {7}});
  CHECK(sky.radiance(directionFromAngles(radiansFromDegrees(30), radiansFromDegrees(120)))[0] == Approx(3));
  CHECK(sky.radiance(directionFromAngles(radiansFromDegrees(90), radiansFromDegrees(240)))[0] == Approx(7));
  // θ = 60° is halfway between rows 30° (2, 3, 4) and 90° (5, 6, 7); φ = 60° halfway
  // between columns 0° and 120°: ((2 + 3)/2 + (5 + 6)/2)/2 = 4.
  CHECK(sky.radiance(directionFromAngles(radiansFromDegrees(60), radiansFromDegrees(60)))[0] == Approx(4).epsilon(1e-7));
  // θ = 15°, φ = 180°: rows 0° (1, 1, 1) and 30° (2, 3, 4), azimuth halfway 120°..240°:
  // row 0° → 1, row 30° → 3.5, half-way in θ → 2.25.
  CHECK(sky.radiance(directionFromAngles(radiansFromDegrees(15), radiansFromDegrees(180)))[0] == Approx(2.25).epsilon(1e-7));
  // The weights of one direction sum to 1 (partition of unity).
  const auto w = sky.interpolationWeights(directionFromAngles(radiansFromDegrees(47), radiansFromDegrees(311)));
  CHECK(w.weight[0] + w.weight[1] + w.weight[2] + w.weight[3] == Approx(1).epsilon(1e-14));
  // Below the last zenith node the grid defines no radiance.
  GriddedSky upper({0, radiansFromDegrees(80)}, {0}, {{1}, {1}});
  CHECK(upper.covers(directionFromAngles(radiansFromDegrees(79), 0)));
  CHECK_FALSE(upper.covers(directionFromAngles(radiansFromDegrees(81), 0)));
  CHECK(upper.radiance(directionFromAngles(radiansFromDegrees(81), 0))[0] == 0);
}

TEST_CASE("GriddedSky: azimuth wraps continuously through 360 degrees", "[gridded_sky]") {
  // Reference: periodic linear interpolation; with azimuth nodes 10°, 100°, 190°, 280° the
  // wrap cell runs from 280° to 370° (= 10°), 90° wide. Row θ = 0° holds 1, 2, 3, 4 and
  // row θ = 90° holds 5, 6, 7, 8; at θ = 45° both rows count half. Angles from the
  // polynomial acos and atan2: 1e-7 relative.
  GriddedSky sky({0, radiansFromDegrees(90)}, {radiansFromDegrees(10), radiansFromDegrees(100), radiansFromDegrees(190), radiansFromDegrees(280)}, {{1}, {2}, {3}, {4}, {5}, {6}, {7}, {8}});
  const auto L = [&](double azimuth_deg) { return sky.radiance(directionFromAngles(radiansFromDegrees(45), radiansFromDegrees(azimuth_deg)))[0]; };
  const auto expected = [](double t) {  // t: fraction of the way from 280° to 370°
    return 0.5 * ((4 + (1 - 4) * t) + (8 + (5 - 8) * t));
  };
  CHECK(L(325) == Approx(expected(0.5)).epsilon(1e-7));
  CHECK(L(0) == Approx(expected(80.0 / 90)).epsilon(1e-7));
  CHECK(L(5) == Approx(expected(85.0 / 90)).epsilon(1e-7));
  CHECK(L(359.999) == Approx(expected(79.999 / 90)).epsilon(1e-7));
  CHECK(L(0.001) == Approx(expected(80.001 / 90)).epsilon(1e-7));
  // Continuity across 0°/360° and across the first and last nodes: the jump over 0.002°
  // is the slope (3 per 90°) times 0.002°, nothing more.
  CHECK(std::abs(L(0.001) - L(359.999)) == Approx(3 * 0.002 / 90).epsilon(1e-6));
  CHECK(std::abs(L(10.001) - L(9.999)) < 1e-4);
  CHECK(std::abs(L(280.001) - L(279.999)) < 1e-4);
  CHECK(L(10) == Approx(0.5 * (1 + 5)).epsilon(1e-7));
}

TEST_CASE("GriddedSky: a constant grid gives the isotropic result", "[gridded_sky]") {
  // Reference: an unoccluded horizontal facet under uniform radiance L gets πL (formula 5
  // with V = 1); the same constant as an isotropic sky gives the same E_sky on any facet,
  // here also on a facet tilted by 60° whose hemisphere the horizon cuts.
  const double L0 = 0.07;
  const json grid = skyGrid({0, 45, 90}, {0, 90, 180, 270}, [&](double, double) { return L0; });
  const SpectralField gridded = skyIrradiance(grid, 12, 48);
  const SpectralField isotropic = skyIrradiance(json{{"isotropic", {L0, L0}}}, 12, 48);
  REQUIRE(gridded.facetCount == 4);
  for (std::size_t f = 0; f < 4; ++f) {
    for (std::size_t c = 0; c < 2; ++c) {
      CAPTURE(f, c);
      CHECK(gridded.at(f, c) == Approx(isotropic.at(f, c)).epsilon(1e-6));
    }
  }
  CHECK(gridded.at(0, 0) == Approx(kPi * L0).epsilon(1e-6));
}

TEST_CASE("GriddedSky: L = a + b theta is interpolated exactly; E = pi a + 2 pi b (pi/8)", "[gridded_sky]") {
  // Reference: bilinear interpolation is exact for a radiance linear in θ, and
  //   E = 2π ∫₀^{π/2} (a + bθ) cos θ sin θ dθ = π a + 2π b ∫₀^{π/2} θ sin θ cos θ dθ = π a + π² b/4.
  // The integrand is smooth, so 24 Gauss nodes leave only float rounding (1e-7).
  const double a = 0.05, b = 0.02;
  const json grid = skyGrid({0, 20, 50, 90}, {0, 180}, [&](double z, double) { return a + b * radiansFromDegrees(z); });
  const SpectralField E = skyIrradiance(grid, 24, 8);
  CHECK(E.at(0, 0) == Approx(kPi * a + kPi * kPi * b / 4).epsilon(1e-6));
  CHECK(E.at(1, 1) == Approx(kPi * a + kPi * kPi * b / 4).epsilon(1e-6));
}

TEST_CASE("GriddedSky: L = a + b cos(theta) on a 2-degree grid gives pi a + 2 pi b / 3", "[gridded_sky]") {
  // Reference: E = 2π ∫₀^{π/2} (a + b cos θ) cos θ sin θ dθ = π a + 2π b/3.
  // Linear interpolation of cos θ between nodes Δ apart undershoots it (cos is concave on
  // [0, π/2]) by at most Δ² max|cos''|/8 = Δ²/8; integrated against cos θ dω (total π), the
  // interpolated sky's E lies in [π a + 2π b/3 − π b Δ²/8, π a + 2π b/3].
  // The interpolant has a kink at each node, where Gauss–Legendre loses its exponential
  // convergence; with 96 zenith nodes the pipeline must still match the exact integral of
  // the piecewise-linear interpolant (computed below) to 1e-5 (it does to ~1e-6), small
  // against the interpolation band π b Δ²/8 = 1.3e-4 of E.
  const double a = 0.03, b = 0.06, step = 2.0;
  const std::vector<double> zenith = evenlySpaced(0, 90, 46);
  const json grid = skyGrid(zenith, {0}, [&](double z, double) { return a + b * std::cos(radiansFromDegrees(z)); });
  const SpectralField E = skyIrradiance(grid, 96, 4);
  const double exact = kPi * a + 2 * kPi * b / 3;
  const double band = kPi * b * radiansFromDegrees(step) * radiansFromDegrees(step) / 8;

  // The exact integral of the interpolant, piecewise: on [θ0, θ1] with L = α + βθ,
  // ∫ (α + βθ) sin θ cos θ dθ = [α sin²θ/2 + β(sin 2θ/8 − θ cos 2θ/4)].
  double interpolated = 0;
  for (std::size_t k = 0; k + 1 < zenith.size(); ++k) {
    const double t0 = radiansFromDegrees(zenith[k]), t1 = radiansFromDegrees(zenith[k + 1]);
    const double beta = b * (std::cos(t1) - std::cos(t0)) / (t1 - t0), alpha = a + b * std::cos(t0) - beta * t0;
    const auto F = [&](double t) {
      return alpha * std::sin(t) * std::sin(t) / 2 + beta * (std::sin(2 * t) / 8 - t * std::cos(2 * t) / 4);
    };
    interpolated += 2 * kPi * (F(t1) - F(t0));
  }
  const double E00 = E.at(0, 0);
  CAPTURE(E00, interpolated, exact, band, (E00 - interpolated) / interpolated);
  CHECK(interpolated <= exact);
  CHECK(interpolated >= exact - band);
  CHECK(E00 == Approx(interpolated).epsilon(1e-5));
  CHECK(E00 <= exact * (1 + 1e-5));
  CHECK(E00 >= (exact - band) * (1 - 1e-5));
}

TEST_CASE("GriddedSky: grid errors", "[gridded_sky]") {
  // Reference: the constructor's contract.
  REQUIRE_THROWS_AS(GriddedSky({radiansFromDegrees(5), radiansFromDegrees(90)}, {0}, {{1}, {1}}), InputError);
  REQUIRE_THROWS_AS(GriddedSky({0, radiansFromDegrees(90), radiansFromDegrees(60)}, {0}, {{1}, {1}, {1}}), InputError);
  REQUIRE_THROWS_AS(GriddedSky({0, radiansFromDegrees(90)}, {0, radiansFromDegrees(360)}, {{1}, {1}, {1}, {1}}), InputError);
  REQUIRE_THROWS_AS(GriddedSky({0, radiansFromDegrees(90)}, {0, radiansFromDegrees(180)}, {{1}, {1}, {1}}), InputError);
}

TEST_CASE("GriddedSky: E_sky with occlusion equals the sum of radiance() over the visible nodes", "[gridded_sky]") {
  // Reference: Σ_k w_k · V_k · Ls(ω_k), summed here direction by direction with the scalar
  // GriddedSky::radiance() over the visibility bits the sky stage kept, against the
  // accumulator's batched path (angles in one loop, compaction of the visible directions,
  // repeated normals on the ground, new ones on the sphere). The default scene at a tenth of
  // its facets: the built-in CIE sky, the sphere hiding part of the ground's sky and the
  // ground part of the sphere's. Float output: 1e-6 relative.
  json d = json::parse(std::ifstream(PLENOSCENE_ASSETS "/scenes/sphere-over-ground/scene.json"));
  d["geometry"][0]["facets"] = 2000;
  d["geometry"][1]["triangles"] = 600;
  d["accuracy"]["background"] = {{"rays", 16}};
  d["effects"]["shadows"] = "on";
  d["effects"]["sky_view"] = "on";
  const Scene scene = makeScene(d);
  const RayTracer tracer(scene.mesh, scene.facets);
  const IrradianceResult r = plenoscene::computeIrradiance(scene, tracer, false);
  const SkyRadiance& sky = scene.atmosphere->sky();
  std::size_t partlyHidden = 0;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    const Vec3f& n = scene.facets.normal[f];
    const LocalFrame frame = LocalFrame::fromNormal(Vec3d(n.x, n.y, n.z));
    std::vector<double> sum(scene.grid.size(), 0.0);
    std::size_t hidden = 0;
    for (std::size_t k = 0; k < r.quadrature.size(); ++k) {
      const Vec3d towardSky = frame.worldFromLocal(r.quadrature.localDirections[k]);
      if (!sky.covers(towardSky)) continue;
      if (!r.skyVisibility.visible(f, k)) {
        ++hidden;
        continue;
      }
      const std::vector<double> L = sky.radiance(towardSky);
      for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += r.quadrature.weights[k] * L[c];
    }
    partlyHidden += hidden > 0;
    for (std::size_t c = 0; c < sum.size(); ++c) {
      INFO("facet " << f << ", channel " << c << ", hidden nodes " << hidden);
      REQUIRE(r.E_sky.at(f, c) == Approx(sum[c]).epsilon(1e-6).margin(1e-12));
    }
  }
  CHECK(partlyHidden > 100);  // the occluded case is exercised
}
