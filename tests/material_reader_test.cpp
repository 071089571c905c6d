// Scene keys of the reflectance models (reflectance/material_reader.h, docs/scene-format.md §5).
#include "core/error.h"
#include "core/json_reader.h"
#include "core/units.h"
#include "reflectance/brf_models.h"
#include "reflectance/material_reader.h"
#include "reflectance/ross_li.h"
#include "reflectance/rpv.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace plenoscene;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

std::vector<Material> read(const json& materials, const std::vector<double>& wavelengths = {450, 650},
                           const std::string& base = ".") {
  return readMaterials(JsonReader(materials, "scene.json", "/materials"), SpectralGrid::fromList(wavelengths),
                       DiskFiles::inFolder(base));
}

}  // namespace

TEST_CASE("Materials: rpv and ross_li models with spectral parameters", "[material_reader]") {
  const auto m =
      read({{"grass",
             {{"model", "rpv"},
              {"rho0", {{"wavelengths_nm", {400, 700}}, {"values", {0.1, 0.4}}}},
              {"k", 0.78},
              {"theta", -0.1}}},
            {"modis", {{"model", "ross_li"}, {"f_iso", 0.3}, {"f_vol", 0.1}, {"f_geo", 0.03}, {"hotspot", true}}},
            {"grey", {{"reflectance", 0.5}}}});
  REQUIRE(m.size() == 3);
  const auto& rpv = dynamic_cast<const Rpv&>(*m[0].reflectance);
  // Linear interpolation by hand: ρ0(450) = 0.1 + 0.3·50/300 = 0.15, ρ0(650) = 0.35; ρc defaults to ρ0.
  CHECK(rpv.parameters(0).rho0 == Approx(0.15));
  CHECK(rpv.parameters(1).rho0 == Approx(0.35));
  CHECK(rpv.parameters(1).rho_c == Approx(0.35));
  CHECK(rpv.parameters(0).theta == Approx(-0.1));
  // Sorted by name (docs/scene-format.md §5): grass, grey, modis.
  CHECK(m[1].reflectance->name() == "lambertian");
  CHECK(m[2].reflectance->name() == "ross_li");
  CHECK(dynamic_cast<const RossLi&>(*m[2].reflectance).parameters(1).f_geo == Approx(0.03));
}

TEST_CASE("Materials: the tabulated model reads its CSV relative to the scene's folder", "[material_reader]") {
  const auto folder = std::filesystem::temp_directory_path() / "plenoscene_material_reader";
  std::filesystem::create_directories(folder);
  {
    std::ofstream out(folder / "grass.csv");
    out << "incidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf\n";
    for (int i : {0, 90})
      for (int v : {0, 90})
        for (int a : {0, 180}) out << i << "," << v << "," << a << ",550,0.25\n";
  }
  const auto m = read({{"measured", {{"model", "tabulated"}, {"file", "grass.csv"}}}}, {550}, folder.string());
  CHECK(m[0].reflectance->brf({0, 0, 1}, {0, 0.6, 0.8}, 0) == Approx(0.25));  // constant table
}

TEST_CASE("Materials: errors point at the key and list the valid choices", "[material_reader]") {
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "phong"}}}}),
                      Contains("/materials/x/model") && Contains("\"rpv\"") && Contains("\"tabulated\""));
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "rpv"}, {"rho0", 1.5}, {"k", 0.8}, {"theta", 0}}}}),
                      Contains("/materials/x/rho0") && Contains("[0, 1]"));
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "rpv"}, {"rho0", 0.1}, {"k", 0.8}}}}), Contains("/materials/x/theta"));
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "ross_li"}, {"f_iso", 0.1}, {"f_volume", 0.1}}}}), Contains("f_volume"));
  REQUIRE_THROWS_WITH(read({{"x",
                             {{"model", "rpv"},
                              {"rho0", {{"wavelengths_nm", {500, 600}}, {"values", {0.1, 0.2}}}},
                              {"k", 0.8},
                              {"theta", 0}}}}),
                      Contains("/materials/x/rho0") && Contains("outside"));
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "tabulated"}, {"file", "missing.csv"}}}}),
                      Contains("/materials/x/file") && Contains("cannot open"));
}

TEST_CASE("Materials: an unknown model lists every BRF model with what it is", "[material_reader]") {
  // Reference: the registry of BRF models (reflectance/brf_models.h), docs/scene-format.md §5.
  REQUIRE_THROWS_WITH(read({{"x", {{"model", "phong"}}}}),
                      Contains("scene.json: /materials/x/model: expected \"lambertian\", \"rpv\", \"ross_li\" or "
                               "\"tabulated\", got \"phong\"") &&
                          Contains("BRF models:") && Contains(brfModels().entries().front().doc));
  for (const auto& model : brfModels().entries()) {
    REQUIRE_THROWS_WITH(read({{"x", {{"model", "phong"}}}}), Contains("\n    " + model.name + " "));
  }
}
