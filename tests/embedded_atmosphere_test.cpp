// The atmosphere carried by a store (atmosphere/embedded_atmosphere.h): a table atmosphere
// that names CSV files is embedded, the files are deleted, and the rebuilt model gives
// what the scene's own atmosphere gives. Reference: the atmosphere read from the scene
// file with its files present (readAtmosphere).
#include "atmosphere/atmosphere_reader.h"
#include "atmosphere/embedded_atmosphere.h"
#include "core/error.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

TEST_CASE("embedded atmosphere: files are carried along and the model rebuilds without them", "[atmosphere]") {
  const TempDirectory dir;
  dir.write("e0.csv", "# E0 at 1 AU\nwavelength_nm,E0_W_m2_nm\n400,1.2\n700,1.8\n");
  dir.write("path.csv",
            "view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,L_path_W_m2_sr_nm\n"
            "0,100,400,0.9,0.01\n0,100,700,0.95,0.005\n60,100,400,0.8,0.02\n60,100,700,0.9,0.01\n"
            "0,1000,400,0.7,0.03\n0,1000,700,0.85,0.015\n60,1000,400,0.5,0.05\n60,1000,700,0.7,0.03\n");
  json atmosphere = tableAtmosphere();
  atmosphere["E0"] = {{"file", "e0.csv"}};
  atmosphere["path"] = {{"file", "path.csv"}};
  const json sun = {{"zenith_deg", 20}, {"azimuth_deg", 10}};
  const std::string sceneFile = (dir.path() / "scene.json").string();
  const SpectralGrid grid = SpectralGrid::fromList({450, 650});
  const Sun original = readSun(JsonReader(sun, sceneFile, "/sun"));
  const auto reference = readAtmosphere(JsonReader(atmosphere, sceneFile, "/atmosphere"), grid, original);

  const json embedded = embedAtmosphere(sun, atmosphere, sceneFile);
  CHECK(embedded["files"].size() == 2);
  std::filesystem::remove(dir.path() / "e0.csv");
  std::filesystem::remove(dir.path() / "path.csv");
  const RebuiltAtmosphere rebuilt = rebuildAtmosphere(json::parse(embedded.dump()), grid, "store.vdb");
  CHECK(rebuilt.sun.zenith_rad == original.zenith_rad);
  CHECK(rebuilt.sun.azimuth_rad == original.azimuth_rad);
  CHECK(rebuilt.atmosphere->extraterrestrialIrradiance() == reference->extraterrestrialIrradiance());
  CHECK(rebuilt.atmosphere->directTransmittance(0.3) == reference->directTransmittance(0.3));
  CHECK(rebuilt.atmosphere->sky().radiance(Vec3d(0, 0, 1)) == reference->sky().radiance(Vec3d(0, 0, 1)));
  const Vec3d surface(1, 2, 0), sensor(100, -50, 400);
  CHECK(rebuilt.atmosphere->path(surface, sensor).transmittance == reference->path(surface, sensor).transmittance);
  CHECK(rebuilt.atmosphere->path(surface, sensor).radiance == reference->path(surface, sensor).radiance);
  CHECK(rebuilt.atmosphere->description() != "");

  SECTION("a damaged model names its source") {
    json broken = embedded;
    broken["atmosphere"]["model"] = "fog";
    REQUIRE_THROWS_WITH(rebuildAtmosphere(broken, grid, "store.vdb"),
                        Contains("store.vdb") && Contains("does not read back") && Contains("model"));
  }
  SECTION("a missing file is named where the scene names it") {
    REQUIRE_THROWS_WITH(embedAtmosphere(sun, atmosphere, sceneFile), Contains("/atmosphere/E0/file"));
  }
}
