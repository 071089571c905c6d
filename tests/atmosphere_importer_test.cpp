// Importers of the table atmosphere (atmosphere/table_atmosphere_reader.h): CSV tables for
// E0, τd, sky radiance and the path terms, and libRadtran uvspec output read directly.
#include "atmosphere/libradtran_output.h"
#include "core/error.h"
#include "core/units.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

std::string sample(const std::string& name) { return std::string(PLENOSCENE_ASSETS) + "/data/samples/" + name; }

json sceneAt(const json& atmosphere, const std::vector<double>& wavelengths, double sunZenith, double sunAzimuth = 0) {
  json document = baseScene();
  document["wavelengths"] = {{"list_nm", wavelengths}};
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  document["sun"] = {{"zenith_deg", sunZenith}, {"azimuth_deg", sunAzimuth}};
  document["atmosphere"] = atmosphere;
  return document;
}

}  // namespace

TEST_CASE("Importers: CSV tables for E0, tau_d, sky radiance and path terms", "[atmosphere_importer]") {
  TempDirectory dir;
  const auto e0 = dir.write("e0.csv", "# E0\nwavelength_nm,E0_W_m2_nm\n400,1.0\n700,2.0\n");
  const auto tau =
      dir.write("tau.csv", "sun_zenith_deg,wavelength_nm,tau_d\n0,400,0.6\n0,700,0.8\n60,400,0.3\n60,700,0.5\n");
  const auto sky = dir.write("sky.csv",
                             "zenith_deg,azimuth_deg,wavelength_nm,L_W_m2_sr_nm\n"
                             "0,0,400,0.1\n0,0,700,0.1\n0,180,400,0.1\n0,180,700,0.1\n"
                             "90,0,400,0.3\n90,0,700,0.3\n90,180,400,0.1\n90,180,700,0.1\n");
  const auto path = dir.write("path.csv",
                              "view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,L_path_W_m2_sr_nm\n"
                              "0,1000,400,0.8,0.02\n0,1000,700,0.9,0.01\n60,1000,400,0.6,0.04\n60,1000,700,0.8,0.02\n");
  const json atmosphere{{"model", "table"},
                        {"source", "csv test"},
                        {"E0", {{"file", e0.string()}}},
                        {"tau_d", {{"file", tau.string()}}},
                        {"sky_radiance", {{"file", sky.string()}}},
                        {"path", {{"file", path.string()}}}};
  const Scene scene = makeScene(sceneAt(atmosphere, {550}, 30));
  // Reference: linear interpolation by hand. E0(550) = 1.5; τd at 30° = mean of rows 0° and 60°
  // at 550 nm: (0.7 + 0.4)/2 = 0.55.
  CHECK(scene.atmosphere->extraterrestrialIrradiance()[0] == Approx(1.5));
  CHECK(scene.atmosphere->directTransmittance(radiansFromDegrees(30))[0] == Approx(0.55));
  // Sky at θ = 45°, φ = 0: halfway between 0.1 and 0.3.
  CHECK(scene.atmosphere->sky().radiance(directionFromAngles(radiansFromDegrees(45), 0))[0] == Approx(0.2));
  // Path: view zenith 30°, height 500 m: zenith halfway, height halfway to the
  // implied ground row (τu = 1, L = 0): at 550 nm τu(0°) = 0.85, τu(60°) = 0.7, so τu = (1 + 0.775)/2;
  // L(0°) = 0.015, L(60°) = 0.03, so L = (0 + 0.0225)/2.
  const Vec3d ground(0, 0, 0);
  const Vec3d sensor = directionFromAngles(radiansFromDegrees(30), 0) * (500 / std::cos(radiansFromDegrees(30)));
  const PathTerms t = scene.atmosphere->path(ground, sensor);
  CHECK(t.transmittance[0] == Approx(0.8875));
  CHECK(t.radiance[0] == Approx(0.01125));
  CHECK(scene.atmosphere->path(ground, ground).transmittance[0] == 1.0);
  CHECK_THAT(scene.atmosphere->description(), Catch::Contains("path.csv"));
  // Outside the tables: clear errors.
  CHECK_THROWS_WITH(scene.atmosphere->path(ground, Vec3d(0, 0, 2000)),
                    Catch::Contains("sensor height") && Catch::Contains("0..1000"));
  CHECK_THROWS_WITH(scene.atmosphere->path(ground, Vec3d(1000, 0, 100)), Catch::Contains("view zenith"));
  CHECK_THROWS_WITH(makeScene(sceneAt(atmosphere, {800}, 30)), Catch::Contains("e0.csv") && Catch::Contains("800"));
  CHECK_THROWS_WITH(makeScene(sceneAt(atmosphere, {550}, 70)), Catch::Contains("0..60 deg"));
  // A path table whose τu is not a transmittance, or whose L_path is negative, names the line.
  for (const auto& [row, message] : {std::pair{"60,1000,700,3,0.02", "path_bad.csv:5: tau_u 3 is outside [0, 1]"},
                                     {"60,1000,700,0.8,-1", "path_bad.csv:5: L_path_W_m2_sr_nm -1 is negative"}}) {
    const auto badPath = dir.write("path_bad.csv", std::string("view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,"
                                                               "L_path_W_m2_sr_nm\n0,1000,400,0.8,0.02\n"
                                                               "0,1000,700,0.9,0.01\n60,1000,400,0.6,0.04\n") +
                                                       row + "\n");
    json withBadPath = atmosphere;
    withBadPath["path"] = {{"file", badPath.string()}};
    CHECK_THROWS_WITH(makeScene(sceneAt(withBadPath, {550}, 30)), Catch::Contains(message));
  }
  const auto broken = dir.write("broken.csv", "wavelength_nm,E0\n400,1\n");
  json wrong = atmosphere;
  wrong["E0"] = {{"file", broken.string()}};
  CHECK_THROWS_WITH(makeScene(sceneAt(wrong, {550}, 30)), Catch::Contains("wavelength_nm,E0_W_m2_nm"));
  const auto bad = dir.write("bad.csv", "wavelength_nm,E0_W_m2_nm\n400,x\n");
  wrong["E0"] = {{"file", bad.string()}};
  CHECK_THROWS_WITH(makeScene(sceneAt(wrong, {550}, 30)), Catch::Contains("bad.csv:2"));
}

TEST_CASE("Importers: libRadtran uvspec samples, values as in the files", "[atmosphere_importer]") {
  // Reference: the numbers printed in assets/data/samples/libradtran_UVSPEC_*.out.
  const auto clear = readLibradtranOutput(sample("libradtran_UVSPEC_CLEAR.out"));
  REQUIRE(clear.size() == 41);
  CHECK(clear.front().wavelength_nm == 300);
  CHECK(clear.front().edir == Approx(2.763049));
  CHECK(clear.back().edn == Approx(2.855006e+02));
  const auto lowtran = readLibradtranOutput(sample("libradtran_UVSPEC_LOWTRAN_SOLAR.out"));
  REQUIRE(lowtran.size() == 2251);
  CHECK(lowtran[250].wavelength_nm == 500);
  CHECK(lowtran[250].edir == Approx(8.448268e+02));
  CHECK(lowtran[250].edn == Approx(6.187939e+02));
  const auto radiances = readLibradtranOutput(sample("libradtran_UVSPEC_RADIANCES.out"));
  REQUIRE(radiances.size() == 41);
  REQUIRE(radiances[20].phi_deg.size() == 7);
  REQUIRE(radiances[20].umu.size() == 4);
  CHECK(radiances[20].wavelength_nm == 320);
  CHECK(radiances[20].uu[1][1] == Approx(7.857379913e+01));  // umu −0.5, phi 45°

  // τd = edir / (E0 cos θs) with E0 = 1 W m-2 nm-1 (a constant table), sza 32 of the CLEAR run;
  // the isotropic sky from edn / π.
  const json atmosphere{{"model", "table"},
                        {"wavelengths_nm", {1}},
                        {"E0", {1.0}},
                        {"tau_d", {{"libradtran", sample("libradtran_UVSPEC_CLEAR.out")}, {"sun_zenith_deg", 32}}},
                        {"sky_radiance", {{"libradtran", sample("libradtran_UVSPEC_CLEAR.out")}}}};
  const Scene scene = makeScene(sceneAt(atmosphere, {300, 340}, 32));
  const std::vector<double> tau = scene.atmosphere->directTransmittance(radiansFromDegrees(32));
  CHECK(tau[0] == Approx(2.763049e-3 / std::cos(radiansFromDegrees(32))));
  CHECK(tau[1] == Approx(3.823216e-1 / std::cos(radiansFromDegrees(32))));
  CHECK(scene.atmosphere->sky().radiance(Vec3d(0, 0, 1))[1] == Approx(2.855006e-1 / kPi));
  CHECK_THROWS_WITH(makeScene(sceneAt(atmosphere, {300}, 40)), Catch::Contains("sun zenith 32"));

  // The radiance blocks (phi0 = 40°): zenith radiance at 320 nm, and the element at umu = −0.5
  // (60°), phi = 45° in libRadtran's azimuths, which lies at φ_sun − (45° − 40°) in the world.
  json sky = atmosphere;
  sky["sky_radiance"] = {{"libradtran", sample("libradtran_UVSPEC_RADIANCES.out")}, {"phi0_deg", 40}};
  const Scene withSky = makeScene(sceneAt(sky, {320}, 32, 100));
  CHECK(withSky.atmosphere->sky().radiance(Vec3d(0, 0, 1))[0] == Approx(6.144154358e-2));
  CHECK(withSky.atmosphere->sky().radiance(
            directionFromAngles(radiansFromDegrees(60), radiansFromDegrees(100 - 5)))[0] == Approx(7.857379913e-2));
  // extend_to_horizon repeats the last umu row (84.26°) at 90°.
  CHECK(withSky.atmosphere->sky().radiance(directionFromAngles(radiansFromDegrees(89.9), radiansFromDegrees(95)))[0] ==
        Approx(4.370707321e-2));
}
