// The built-in clear-sky atmosphere (atmosphere/clear_sky_atmosphere.h): solar table,
// Rayleigh depth, direct and diffuse irradiance against ASTM G173, the sky's normalisation,
// hard cases, and the scene keys.
#include "atmosphere/builtin_tables.h"
#include "atmosphere/cie_sky.h"
#include "atmosphere/clear_sky_atmosphere.h"
#include "atmosphere/clear_sky_physics.h"
#include "core/error.h"
#include "core/units.h"
#include "io/csv_table.h"
#include "scene_fixtures.h"
#include "sun_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

double trapezoid(const std::vector<double>& x, const std::vector<double>& y, double from, double to) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    if (x[i] >= from && x[i + 1] <= to) sum += 0.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]);
  }
  return sum;
}

// The G173 reference columns (assets/data/atmosphere/astm_g173_am15_reference.csv).
struct G173 {
  std::vector<double> wavelength_nm, etr, direct;
};
G173 readG173() {
  const CsvTable csv = readCsvTable(std::string(PLENOSCENE_ASSETS) + "/data/atmosphere/astm_g173_am15_reference.csv");
  csv.requireHeader({"wavelength_nm", "etr_W_m2_nm", "global_tilt37_W_m2_nm", "direct_circumsolar_W_m2_nm"});
  G173 g;
  for (const std::vector<double>& row : csv.rows) {
    g.wavelength_nm.push_back(row[0]), g.etr.push_back(row[1]), g.direct.push_back(row[3]);
  }
  return g;
}

// ASTM G173 conditions: AM1.5 (48.19°), US standard atmosphere at sea level, W = 1.42 cm,
// O3 = 0.34 atm-cm, rural aerosol τ500 = 0.084, mean Earth–Sun distance.
ClearSkyParameters g173Conditions() {
  ClearSkyParameters p;
  p.solarSpectrum = "astm_g173";
  p.column.water_cm = 1.42;
  p.column.ozone_atm_cm = 0.34;
  p.tau500 = 0.084;
  p.alpha = 1.14;
  p.skyZenithStep_deg = 30;
  p.skyAzimuthStep_deg = 90;
  return p;
}

}  // namespace

TEST_CASE("Clear sky: the solar tables integrate to the solar constant within 1 %", "[clear_sky]") {
  // Reference: Gueymard (2004) states 1366.1 W m-2 for his spectrum; the TSI of Kopp & Lean
  // (2011) is 1361 W m-2. The G173 Etr column covers 280–4000 nm only: 1347.9 W m-2 there
  // (NOTES.md §1), 98.7 % of the total.
  const double gueymard = trapezoid(builtin::kGueymard2004_wavelength_nm, builtin::kGueymard2004_E0, 0, 1e7);
  CHECK(gueymard == Approx(1366.1).epsilon(0.01));
  CHECK(gueymard == Approx(1361.0).epsilon(0.01));
  CHECK(trapezoid(builtin::kAstmG173_wavelength_nm, builtin::kAstmG173_E0, 0, 1e7) == Approx(1347.9).epsilon(1e-3));
}

TEST_CASE("Clear sky: Bodhaine Rayleigh optical depth at 550 nm is 0.097 within 2 %", "[clear_sky]") {
  // Reference: Bodhaine et al. (1999) Table 3 / NOTES.md §2.1: τR(550 nm) ≈ 0.0969 at sea level,
  // 1013.25 hPa, 45°, 360 ppm; their closed-form fit gives 0.09707 (+0.17 %).
  CHECK(clearsky::rayleighOpticalDepth(550, 1013.25, 45, 360) == Approx(0.097).epsilon(0.02));
  CHECK(clearsky::rayleighOpticalDepth(550, 1013.25, 45, 360) == Approx(0.0969).epsilon(0.002));
  // λ⁻⁴ roughly (λ^−4.08 in the visible), and linear in pressure.
  const double ratio =
      clearsky::rayleighOpticalDepth(400, 1013.25, 45, 360) / clearsky::rayleighOpticalDepth(800, 1013.25, 45, 360);
  CHECK(ratio == Approx(std::pow(2.0, 4.08)).epsilon(0.02));
  CHECK(clearsky::rayleighOpticalDepth(550, 506.625, 45, 360) ==
        Approx(0.5 * clearsky::rayleighOpticalDepth(550, 1013.25, 45, 360)));
}

TEST_CASE("Clear sky: direct normal irradiance under G173 conditions against the G173 direct table", "[clear_sky]") {
  // Reference: ASTM G173-03 direct + circumsolar spectrum (SMARTS 2.9.2), on its own grid.
  const G173 g = readG173();
  std::vector<double> wavelengths;
  for (double w : g.wavelength_nm) {
    if (w >= 300 && w <= 4000) wavelengths.push_back(w);
  }
  const SpectralGrid grid = SpectralGrid::fromList(wavelengths);
  const ClearSkyAtmosphere atmosphere(g173Conditions(), grid, sunAt(48.19));
  const std::vector<double> tau = atmosphere.directTransmittance(radiansFromDegrees(48.19));
  const std::vector<double>& E0 = atmosphere.extraterrestrialIrradiance();
  std::vector<double> dni(tau.size()), reference;
  for (std::size_t c = 0; c < tau.size(); ++c) dni[c] = tau[c] * E0[c];
  for (std::size_t i = 0; i < g.wavelength_nm.size(); ++i) {
    if (g.wavelength_nm[i] >= 300 && g.wavelength_nm[i] <= 4000) reference.push_back(g.direct[i]);
  }
  const double total = trapezoid(wavelengths, dni, 300, 4000), totalRef = trapezoid(wavelengths, reference, 300, 4000);
  WARN("G173 DNI 300-4000 nm: model " << total << " W m-2, G173 " << totalRef);
  CHECK(total == Approx(totalRef).epsilon(0.015));
  // Band integrals outside the strong absorption bands.
  const std::vector<std::pair<double, double>> bands{{400, 500},   {500, 600},   {600, 700},   {700, 800},  {800, 900},
                                                     {1000, 1100}, {1200, 1300}, {1500, 1700}, {2000, 2200}};
  for (const auto& [from, to] : bands) {
    const double model = trapezoid(wavelengths, dni, from, to), ref = trapezoid(wavelengths, reference, from, to);
    WARN("G173 DNI " << from << "-" << to << " nm: model " << model << ", G173 " << ref << ", ratio " << model / ref);
    CHECK(model == Approx(ref).epsilon(from < 500 ? 0.05 : 0.04));
  }
  // Diffuse horizontal (300–4000 nm): an independent Python SPCTRAL2 (SPCTRAL2 Rayleigh,
  // G173 E0, the G173 grid; assets/scenes/sphere-over-ground/ATMOSPHERE.md, variant b) gives
  // 91.4 W m-2 for the same conditions (91.7 on SPCTRAL2's native grid, NOTES.md §2).
  const double dhi = trapezoid(wavelengths, atmosphere.diffuseHorizontal(), 300, 4000);
  WARN("G173 DHI 300-4000 nm: model " << dhi << " W m-2 (SPCTRAL2 reference 91.4)");
  CHECK(dhi == Approx(91.4).epsilon(0.02));
}

TEST_CASE("Clear sky: the CIE sky integrates (cosine-weighted) to the diffuse irradiance to 1e-6", "[clear_sky]") {
  // Reference: independent product Gauss rule (8 × 8 nodes per grid cell) over the sky's
  // bilinear interpolant, queried through radiance(); exact for the bilinear form up to rounding.
  for (double zenith : {0.0, 30.0, 75.0, 89.9}) {
    const SpectralGrid grid = SpectralGrid::fromList({450, 650});
    ClearSkyParameters p;
    const ClearSkyAtmosphere atmosphere(p, grid, sunAt(zenith, 123));
    const SkyRadiance& sky = atmosphere.sky();
    const Quadrature1D qz = makeQuadrature(QuadratureRule::GaussLegendre, 8, 0, 1);
    // Zenith cells of 0.5° and azimuth cells of 5° from the sun's azimuth nest in the grid's cells
    // (2.5° × 5°, azimuths from the sun's), so the interpolant is smooth inside each.
    std::vector<double> sum(2, 0.0);
    const int nz = 180, na = 72;
    for (int i = 0; i < nz; ++i) {
      for (int j = 0; j < na; ++j) {
        for (std::size_t a = 0; a < qz.nodes.size(); ++a) {
          const double theta = radiansFromDegrees(90.0 * (i + qz.nodes[a]) / nz);
          for (std::size_t b = 0; b < qz.nodes.size(); ++b) {
            const double phi = radiansFromDegrees(123 + 360.0 * (j + qz.nodes[b]) / na);
            const double w = qz.weights[a] * qz.weights[b] * radiansFromDegrees(90.0 / nz) *
                             radiansFromDegrees(360.0 / na) * std::cos(theta) * std::sin(theta);
            const std::vector<double> L = sky.radiance(directionFromAngles(theta, phi));
            for (int c = 0; c < 2; ++c) sum[c] += w * L[c];
          }
        }
      }
    }
    for (int c = 0; c < 2; ++c) {
      INFO("sun zenith " << zenith << ", channel " << c);
      CHECK(sum[c] == Approx(atmosphere.diffuseHorizontal()[c]).epsilon(1e-6));
    }
  }
}

TEST_CASE("Clear sky: hard cases stay finite and non-negative", "[clear_sky]") {
  // Reference: physical limits. Kasten & Young (1989) tabulate an air mass of 38.0868 at 90°;
  // their fit gives 37.92 there (0.4 % low);
  // below the horizon there is no direct beam (E_dir = 0) and no diffuse sky in this model.
  CHECK(clearsky::kastenYoungAirMass(radiansFromDegrees(90)) == Approx(38.0868).epsilon(0.005));
  CHECK(clearsky::kastenYoungAirMass(0) == Approx(1.0).epsilon(1e-3));
  const SpectralGrid grid = SpectralGrid::fromList({300, 550, 4000});  // both ends of the model's range
  for (double zenith : {0.0, 60.0, 89.9, 90.0, 95.0, 120.0, 180.0}) {
    INFO("sun zenith " << zenith);
    const ClearSkyAtmosphere atmosphere(ClearSkyParameters{}, grid, sunAt(zenith));
    const std::vector<double> tau = atmosphere.directTransmittance(radiansFromDegrees(zenith));
    for (std::size_t c = 0; c < grid.size(); ++c) {
      CHECK(std::isfinite(tau[c]));
      CHECK(tau[c] >= 0);
      CHECK(tau[c] <= 1);
      CHECK(std::isfinite(atmosphere.diffuseHorizontal()[c]));
      CHECK(atmosphere.diffuseHorizontal()[c] >= 0);
      if (zenith >= 90) CHECK(tau[c] == 0);
      if (zenith >= 90) CHECK(atmosphere.diffuseHorizontal()[c] == 0);
    }
    for (const Vec3d& d : {Vec3d(0, 0, 1), directionFromAngles(radiansFromDegrees(89.99), 1.0)}) {
      for (double L : atmosphere.sky().radiance(d)) CHECK((std::isfinite(L) && L >= 0));
    }
  }
  // 89.9° still gives a (small) direct beam at 550 nm.
  const ClearSkyAtmosphere low(ClearSkyParameters{}, grid, sunAt(89.9));
  CHECK(low.directTransmittance(radiansFromDegrees(89.9))[1] > 0);
  // Outside 300–4000 nm the model refuses, naming the channel.
  CHECK_THROWS_WITH(ClearSkyAtmosphere(ClearSkyParameters{}, SpectralGrid::fromList({299}), sunAt(0)),
                    Catch::Contains("299 nm") && Catch::Contains("300..4000"));
  CHECK_THROWS_WITH(ClearSkyAtmosphere(ClearSkyParameters{}, SpectralGrid({{3990, 20}}), sunAt(0)),
                    Catch::Contains("3990 nm"));
}

TEST_CASE("Clear sky: scene keys, defaults and errors", "[clear_sky]") {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  document["atmosphere"] = {{"model", "clear_sky"}};
  const Scene defaults = makeScene(document);
  CHECK_THAT(defaults.atmosphere->description(),
             Catch::Contains("Gueymard 2004") && Catch::Contains("us_standard_1976"));
  // Reference: E0 with D = 1 equals the Gueymard table at 450 nm (monochromatic channel).
  const auto* clear = dynamic_cast<const ClearSkyAtmosphere*>(defaults.atmosphere.get());
  REQUIRE(clear != nullptr);
  CHECK(clear->parameters().tau500 == Approx(0.084));
  CHECK(clear->parameters().column.water_cm == Approx(1.42));

  // Ångström β: τ500 = β 0.5^−α (λ in µm).
  document["atmosphere"] = {{"model", "clear_sky"}, {"aerosol", {{"beta", 0.05}, {"alpha", 1.3}}}, {"day_of_year", 3}};
  const Scene beta = makeScene(document);
  const auto* b = dynamic_cast<const ClearSkyAtmosphere*>(beta.atmosphere.get());
  CHECK(b->parameters().tau500 == Approx(0.05 * std::pow(0.5, -1.3)));
  // Perihelion: E0 is 3.4 % above the mean-distance value.
  CHECK(beta.atmosphere->extraterrestrialIrradiance()[0] ==
        Approx(defaults.atmosphere->extraterrestrialIrradiance()[0] * 1.0343).epsilon(1e-3));
  // Visibility 23 km (Koschmieder): aerosol extinction 3.912/23 − 0.0121 km⁻¹ over a 1.5 km
  // scale height ≈ 0.237 at 550 nm.
  document["atmosphere"] = {{"model", "clear_sky"}, {"aerosol", {{"visibility_km", 23}}}};
  const Scene visibility = makeScene(document);
  const auto* v = dynamic_cast<const ClearSkyAtmosphere*>(visibility.atmosphere.get());
  CHECK(v->parameters().tau500 * std::pow(0.55 / 0.5, -1.14) ==
        Approx((3.912 / 23 - 0.0969 / 8.0) * 1.5).epsilon(0.01));

  document["atmosphere"] = {{"model", "clear_sky"}, {"profile", "mars"}};
  CHECK_THROWS_WITH(makeScene(document),
                    Catch::Contains("/atmosphere/profile") && Catch::Contains("mid_latitude_summer"));
  document["atmosphere"] = {{"model", "clear_sky"}, {"aerosol", {{"tau500", 0.1}, {"beta", 0.1}}}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/atmosphere/aerosol/tau500"));
  document["atmosphere"] = {{"model", "clear_sky"}, {"sky", {{"type", 16}}}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/atmosphere/sky/type"));
  document["atmosphere"] = {{"model", "clear_sky"}, {"ozone", 300}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/atmosphere/ozone") && Catch::Contains("unknown key"));
  document["atmosphere"] = {{"model", "modtran"}};
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("\"clear_sky\" or \"table\""));
  // The registry's message (atmosphere/atmosphere_models.h): each model with what it is.
  CHECK_THROWS_WITH(makeScene(document), Catch::Contains("/atmosphere/model: expected") &&
                                             Catch::Contains("got \"modtran\"") &&
                                             Catch::Contains("atmosphere models:") &&
                                             Catch::Contains("\n    clear_sky ") && Catch::Contains("\n    table "));
}

TEST_CASE("Clear sky: the sky stage on the built-in sky equals pi L for a horizontal facet of a uniform sky",
          "[clear_sky]") {
  // Reference: with CIE type 5 (uniform luminance) the sky is isotropic, so an unoccluded
  // horizontal facet receives exactly the diffuse horizontal irradiance (formula 5, Gauss rule
  // exact for the constant radiance on every grid cell).
  json document = baseScene();
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  document["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 45}};
  document["atmosphere"] = {{"model", "clear_sky"}, {"sky", {{"type", 5}}}};
  const Scene scene = makeScene(document);
  const auto* clear = dynamic_cast<const ClearSkyAtmosphere*>(scene.atmosphere.get());
  const Irradiance E = computeIrradiance(scene);
  for (std::size_t c = 0; c < 2; ++c) CHECK(E.E_sky.at(0, c) == Approx(clear->diffuseHorizontal()[c]).epsilon(1e-5));
}

TEST_CASE("Clear sky: the gridded accumulator reuses directions correctly", "[clear_sky]") {
  // Reference: Σ w·Ls(ω) from radiance(), direction by direction. The accumulator caches the
  // spectra of the last call's directions; occlusion and weights change between calls.
  const SpectralGrid grid = SpectralGrid::fromList({450, 650});
  const ClearSkyAtmosphere a(ClearSkyParameters{}, grid, sunAt(35, 200));
  auto acc = a.sky().makeAccumulator();
  std::vector<Vec3d> d;
  for (int k = 0; k < 40; ++k)
    d.push_back(directionFromAngles(radiansFromDegrees(2.0 * k + 1), radiansFromDegrees(37.0 * k)));
  std::vector<double> w(d.size());
  std::vector<std::uint8_t> occluded(d.size());
  for (int call = 0; call < 4; ++call) {
    if (call == 2) d[5] = directionFromAngles(0.3, 0.4);  // new directions: the cache must refill
    std::vector<double> expected(2, 0.0);
    for (std::size_t k = 0; k < d.size(); ++k) {
      w[k] = 0.01 * (k + 1 + call);
      occluded[k] = (k + call) % 3 == 0;
      if (occluded[k]) continue;
      const auto L = a.sky().radiance(d[k]);
      for (int c = 0; c < 2; ++c) expected[c] += w[k] * L[c];
    }
    float out[2];
    acc->addVisible(d.data(), w.data(), occluded.data(), d.size());
    acc->finish(out);
    for (int c = 0; c < 2; ++c) CHECK(out[c] == Approx(expected[c]).epsilon(1e-6));
  }
}
