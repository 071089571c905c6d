// Hard cases stay numerically stable: a grazing sun over centimetre facets far from the world
// origin, a sun lying in a wall's plane, and nearly white materials bouncing light between
// facing walls. Each result is finite, and each is checked against a closed form or a bound
// that holds whatever the numerics do.
#include "core/units.h"
#include "scene_fixtures.h"
#include "simulate/simulation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

IrradianceResult irradianceOf(const Scene& scene) {
  const RayTracer tracer(scene.mesh, scene.facets);
  return computeIrradiance(scene, tracer, false);
}

bool allFinite(const SpectralField& field) {
  return std::all_of(field.values.begin(), field.values.end(), [](float v) { return std::isfinite(v); });
}

double beamAt(double wavelength_nm) {
  return linear(kAtmosphere.tau_400, kAtmosphere.tau_700, wavelength_nm) *
         linear(kAtmosphere.E0_400, kAtmosphere.E0_700, wavelength_nm);
}

}  // namespace

TEST_CASE("Hard cases: a grazing sun over centimetre facets far from the origin shadows none of them", "[hard_cases]") {
  // 2 × 2 m of 2 cm cells (20 000 facets) 3 km East, 2 km North and 100 m up, the sun 89.5°
  // from the zenith: every shadow ray leaves at 0.5° over its own plane among neighbours
  // that share its edges. Reference: a plane cannot shadow itself, so E_dir = τd E0 cos θs
  // on every facet, and an open horizontal facet under an isotropic sky gets π Ls.
  // Every ray is traced (the effects planner would prove them all unblocked and skip them).
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 89.5}, {"azimuth_deg", 37}};
  d["effects"] = {{"shadows", "on"}, {"sky_view", "on"}};
  d["geometry"] = json::array({rectangle(2, 2, 20000, {3000, 2000, 100})});
  const Scene scene = makeScene(d);
  const IrradianceResult r = irradianceOf(scene);
  REQUIRE(allFinite(r.E_in));
  for (const StageStats& stage : r.stages) {
    // The lit fraction's start, 8 × 8 strata of two points per facet, none of which finds a
    // shadow edge.
    if (stage.name == "direct") CHECK(stage.rays == 20000u * 128u);
    if (stage.name == "sky") CHECK(stage.rays == 20000u * 180u);
  }
  for (std::size_t c = 0; c < 2; ++c) {
    const double wavelength = c == 0 ? 450 : 650;
    const double expectedDirect = beamAt(wavelength) * std::cos(radiansFromDegrees(89.5));
    const double expectedSky = kPi * linear(kAtmosphere.Ls_400, kAtmosphere.Ls_700, wavelength);
    double worstDirect = 0, worstSky = 0;
    for (std::size_t f = 0; f < scene.facets.size(); ++f) {
      worstDirect = std::max(worstDirect, std::abs(r.E_dir.at(f, c) / expectedDirect - 1));
      worstSky = std::max(worstSky, std::abs(r.E_sky.at(f, c) / expectedSky - 1));
    }
    CAPTURE(wavelength, worstDirect, worstSky);
    CHECK(worstDirect < 1e-4);  // float normals of the facets: cos θs to about 1e-7 / 0.0087
    CHECK(worstSky < 1e-5);     // the Gauss weights of the open hemisphere sum to π
  }
}

TEST_CASE("Hard cases: a sun lying in a wall's plane gives the wall no beam and no NaN", "[hard_cases]") {
  // A vertical wall in the x–z plane (normal ±y) and the sun 60° from the zenith in the
  // azimuth of the x axis: the beam runs along the wall. Reference: cos θs' = 0 up to the
  // float rounding of the normal, so E_dir is at most 1e-6 of the beam; a vertical facet
  // sees half the sky of a sky that ends at the horizon: π Ls (1 + cos 90°)/2 = π Ls / 2.
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 60}, {"azimuth_deg", 0}};
  d["effects"] = {{"shadows", "on"}, {"sky_view", "on"}};  // traced, not proved
  d["geometry"] = json::array({rectangle(4, 2, 200, {0, 0, 2}, {90, 0, 0})});
  const Scene scene = makeScene(d);
  const IrradianceResult r = irradianceOf(scene);
  REQUIRE(allFinite(r.E_in));
  for (std::size_t c = 0; c < 2; ++c) {
    const double wavelength = c == 0 ? 450 : 650;
    const double halfSky = kPi / 2 * linear(kAtmosphere.Ls_400, kAtmosphere.Ls_700, wavelength);
    for (std::size_t f = 0; f < scene.facets.size(); ++f) {
      CAPTURE(f, wavelength);
      REQUIRE(r.E_dir.at(f, c) >= 0);
      REQUIRE(r.E_dir.at(f, c) <= 1e-6 * beamAt(wavelength));
      REQUIRE(r.E_sky.at(f, c) == Approx(halfSky).epsilon(0.02));  // Gauss 6 × 30 cut at the horizon
    }
  }
}

TEST_CASE("Hard cases: nearly white facing walls keep every bounce finite and within the series bound",
          "[hard_cases]") {
  // A street canyon of albedo 0.99: a ground and two facing walls 2 m apart, auto bounces.
  // Reference: each bounce multiplies the light by at most ρ times the largest form-factor
  // sum (≤ 1), so E_bkg ≤ ρ/(1 − ρ) · max(E_dir + E_sky) = 99 · max(E_dir + E_sky) whatever
  // the number of bounces; and the first bounce alone is a lower bound of the total.
  json d = baseScene();
  d["materials"] = {{"grey", {{"reflectance", 0.99}}}};
  d["sun"] = {{"zenith_deg", 20}, {"azimuth_deg", 90}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 64}, {"bounces", "auto"}};
  d["geometry"] = {rectangle(2, 10, 400), rectangle(10, 4, 400, {0, 1, 2}, {90, 0, 0}),
                   rectangle(10, 4, 400, {0, -1, 2}, {-90, 0, 0})};
  const Scene scene = makeScene(d);
  const IrradianceResult r = irradianceOf(scene);
  REQUIRE(allFinite(r.E_in));
  REQUIRE(allFinite(r.background.E_bkg));
  REQUIRE(allFinite(r.background.E_bkg_stderr));
  for (std::size_t c = 0; c < 2; ++c) {
    double largestDirect = 0, largestBkg = 0;
    for (std::size_t f = 0; f < scene.facets.size(); ++f) {
      largestDirect = std::max(largestDirect, double(r.E_dir.at(f, c)) + r.E_sky.at(f, c));
      largestBkg = std::max(largestBkg, double(r.background.E_bkg.at(f, c)));
      REQUIRE(r.background.E_bkg.at(f, c) >= 0);
    }
    CAPTURE(c, largestDirect, largestBkg);
    CHECK(largestBkg > 0);
    CHECK(largestBkg <= 99 * largestDirect);
  }
  // Second estimator: the exact transport (every facing pair, form factors) through the same
  // auto bounces. With ρ = 0.99 the series converges slowly, so the two estimators' bounce
  // sums must agree where it matters: each surface's mean E_bkg within 1 % (K = 64 lattice
  // rays per facet, 400 equal facets a surface; measured agreement 0.3 %).
  d["accuracy"]["background"] = {{"estimator", "exact"}, {"bounces", "auto"}};
  const Scene exactScene = makeScene(d);
  const IrradianceResult exact = irradianceOf(exactScene);
  REQUIRE(allFinite(exact.background.E_bkg));
  const auto meanOver = [&](const IrradianceResult& result, std::size_t first, std::size_t count, std::size_t c) {
    double sum = 0;
    for (std::size_t f = first; f < first + count; ++f) sum += result.background.E_bkg.at(f, c);
    return sum / static_cast<double>(count);
  };
  REQUIRE(scene.facets.size() == 1200);
  const std::size_t perSurface = 400;  // the ground, then the two walls
  for (std::size_t surface = 0; surface < 3; ++surface) {
    for (std::size_t c = 0; c < 2; ++c) {
      const double gathered = meanOver(r, surface * perSurface, perSurface, c);
      const double reference = meanOver(exact, surface * perSurface, perSurface, c);
      CAPTURE(surface, c, gathered, reference);
      CHECK(gathered == Approx(reference).epsilon(0.01));
    }
  }
}
