// Files an input names, read from disk or from memory (io/file_source.h): the same table
// atmosphere read through either source is the same model, bit for bit, and a name the
// source does not hold is an InputError naming it. References: the atmosphere read from
// its files on disk (readAtmosphere with the scene file's folder).
#include "atmosphere/atmosphere_reader.h"
#include "core/error.h"
#include "io/csv_table.h"
#include "io/file_source.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

TEST_CASE("file source: disk names resolve against the input's folder, memory names are themselves", "[file_source]") {
  const TempDirectory dir;
  dir.write("e0.csv", "wavelength_nm,E0_W_m2_nm\n400,1.2\n700,1.8\n");
  const DiskFiles disk((dir.path() / "scene.json").string());
  CHECK(disk.resolve("e0.csv") == (dir.path() / "e0.csv").string());
  CHECK(disk.resolve("/abs/e0.csv") == "/abs/e0.csv");
  CHECK(disk.text(disk.resolve("e0.csv"), "CSV") == "wavelength_nm,E0_W_m2_nm\n400,1.2\n700,1.8\n");
  CHECK_THROWS_WITH(disk.text(disk.resolve("none.csv"), "CSV"), Contains("none.csv: cannot open the CSV file"));

  const MemoryFiles memory(std::map<std::string, std::string>{{"0_e0.csv", "a,b\n1,2\n"}});
  CHECK(memory.resolve("0_e0.csv") == "0_e0.csv");
  CHECK(memory.text("0_e0.csv", "CSV") == "a,b\n1,2\n");
  CHECK_THROWS_WITH(memory.text("1_e0.csv", "CSV"), Contains("1_e0.csv: cannot open the CSV file"));
  const CsvTable t = parseCsvTable(memory.text("0_e0.csv", "CSV"), "0_e0.csv");
  CHECK(t.header == std::vector<std::string>{"a", "b"});
  CHECK(t.rows == std::vector<std::vector<double>>{{1, 2}});
}

TEST_CASE("file source: a table atmosphere reads the same from memory as from disk", "[file_source]") {
  const TempDirectory dir;
  const std::string e0 = "# E0 at 1 AU\nwavelength_nm,E0_W_m2_nm\n400,1.2\n700,1.8\n";
  const std::string path =
      "view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,L_path_W_m2_sr_nm\n"
      "0,100,400,0.9,0.01\n0,100,700,0.95,0.005\n60,100,400,0.8,0.02\n60,100,700,0.9,0.01\n";
  dir.write("e0.csv", e0);
  dir.write("path.csv", path);
  json atmosphere = tableAtmosphere();
  atmosphere["E0"] = {{"file", "e0.csv"}};
  atmosphere["path"] = {{"file", "path.csv"}};
  const SpectralGrid grid = SpectralGrid::fromList({450, 650});
  Sun sun;
  sun.zenith_rad = 0.3;
  const auto fromDisk =
      readAtmosphere(JsonReader(atmosphere, (dir.path() / "scene.json").string(), "/atmosphere"), grid, sun);
  const MemoryFiles memory(std::map<std::string, std::string>{{"e0.csv", e0}, {"path.csv", path}});
  const auto fromMemory = readAtmosphere(JsonReader(atmosphere, "embedded", "/atmosphere"), grid, sun, memory);
  CHECK(fromMemory->extraterrestrialIrradiance() == fromDisk->extraterrestrialIrradiance());
  CHECK(fromMemory->directTransmittance(0.3) == fromDisk->directTransmittance(0.3));
  const Vec3d surface(0, 0, 0), sensor(10, 0, 50);
  CHECK(fromMemory->path(surface, sensor).transmittance == fromDisk->path(surface, sensor).transmittance);
  CHECK(fromMemory->path(surface, sensor).radiance == fromDisk->path(surface, sensor).radiance);

  const MemoryFiles partial(std::map<std::string, std::string>{{"e0.csv", e0}});
  CHECK_THROWS_WITH(readAtmosphere(JsonReader(atmosphere, "embedded", "/atmosphere"), grid, sun, partial),
                    Contains("path.csv: cannot open the CSV file"));
}
