#include "generate/town_scene.h"

#include "core/error.h"
#include "generate/obj_writer.h"
#include "generate/surface_spectra.h"
#include "io/atomic_file.h"

#include <fmt/format.h>

#include <filesystem>

namespace plenoscene {
namespace {

// The range every albedo table of the town covers: Bowker's starts at 420 nm, Feister's ends at 800 nm.
constexpr double kShortest_nm = 420, kLongest_nm = 800;

// Normal-incidence albedo / ρ0 of the RPV grass set (k = 0.780, Θ = −0.1, Rahman, Pinty &
// Verstraete 1993, Table 1), as in assets/scenes/sphere-over-ground (its README).
constexpr double kRpvGrassAlbedoOverRho0 = 1.694;

void checkOptions(const TownSceneOptions& o) {
  const TownOptions& t = o.town;
  if (t.facets < 1000 || t.facets > 200'000'000) {
    throw InputError(fmt::format("--facets: expected a count in [1000, 2e8], got {}", t.facets));
  }
  if (!(t.siteSize_m >= 50 && t.siteSize_m <= 10'000)) {
    throw InputError(fmt::format("--site-size: expected metres in [50, 10000], got {}", t.siteSize_m));
  }
  if (!(t.relief.amplitude_m >= 0 && t.relief.amplitude_m <= 100)) {
    throw InputError(fmt::format("--relief: expected metres in [0, 100], got {}", t.relief.amplitude_m));
  }
  if (o.wavelengths_nm.empty()) throw InputError("--wavelengths: give at least one wavelength");
  for (std::size_t i = 0; i < o.wavelengths_nm.size(); ++i) {
    const double w = o.wavelengths_nm[i];
    if (!(w >= kShortest_nm && w <= kLongest_nm) || (i > 0 && w <= o.wavelengths_nm[i - 1])) {
      throw InputError(
          fmt::format("--wavelengths: expected increasing wavelengths in [{}, {}] nm (the range of the "
                      "town's albedo tables), got {} nm",
                      kShortest_nm, kLongest_nm, w));
    }
  }
  if (o.backgroundRays < 1 || o.backgroundRays > 1'000'000) {
    throw InputError(fmt::format("--rays: expected a count in [1, 1e6], got {}", o.backgroundRays));
  }
  if (o.bounces < 0 || o.bounces > 1000)
    throw InputError(fmt::format("--bounces: expected [0, 1000], got {}", o.bounces));
}

nlohmann::json spectrum(const AlbedoTable& table, double scale = 1) {
  std::vector<double> values;
  for (double a : table.albedo) values.push_back(a * scale);
  return {{"wavelengths_nm", table.wavelengths_nm}, {"values", values}};
}

nlohmann::json materials() {
  return {
      {"soil", {{"model", "lambertian"}, {"reflectance", spectrum(loamAlbedo())}}},
      {"grass",
       {{"model", "rpv"},
        {"rho0", spectrum(bluegrassAlbedo(), 1 / kRpvGrassAlbedoOverRho0)},
        {"k", 0.78},
        {"theta", -0.1}}},
      {"canopy", {{"model", "lambertian"}, {"reflectance", spectrum(grassAlbedo())}}},
      // Broadband solar reflectances, constant over the spectrum: dark red clay tile 0.18–0.33
      // and new grey concrete 0.35 (LBNL Cool Roofing Materials Database, ORNL, FSEC).
      {"roof", {{"model", "lambertian"}, {"reflectance", 0.25}}},
      {"wall", {{"model", "lambertian"}, {"reflectance", 0.35}}},
  };
}

std::string describe(const TownSceneOptions& o, const GeneratedTown& town) {
  return fmt::format(
      "Procedural town (plenoscene generate, seed {}): {} facets on a {} m square site; terrain of fBm value "
      "noise (amplitude {} m, base wavelength {} m, {} octaves) in loam, a flat {:.1f} m x {:.1f} m sports ground of "
      "RPV grass, {} buildings (walls of grey concrete, roofs of red tile, flat or gable), {} tree crowns "
      "(spheroids). Atmosphere as the default scene (built-in clear sky, CIE clear sky type 12). Materials and "
      "sources: docs/scene-generator.md.",
      o.town.seed, town.mesh.facetCount(), o.town.siteSize_m, o.town.relief.amplitude_m, o.town.relief.wavelength_m,
      o.town.relief.octaves, town.mesh.sportsGround.width(), town.mesh.sportsGround.depth(),
      town.layout.buildings.size(), town.layout.trees.size());
}

}  // namespace

GeneratedTown generateTown(const TownOptions& options) {
  TerrainRelief relief(options.relief, options.seed);
  GeneratedTown town;
  town.layout = placeTown(options, relief);
  town.mesh = tessellateTown(town.layout, relief, options.facets);
  return town;
}

nlohmann::json townSceneJson(const TownSceneOptions& o, const GeneratedTown& town) {
  nlohmann::json geometry = nlohmann::json::array();
  for (std::size_t m = 0; m < kTownMaterialCount; ++m) {
    if (town.mesh.byMaterial[m].triangleCount() == 0) continue;
    const std::string name = nameOf(static_cast<TownMaterial>(m));
    geometry.push_back({{"type", "obj"}, {"material", name}, {"file", name + ".obj"}});
  }
  nlohmann::json background = {{"estimator", "gathering"}, {"rays", o.backgroundRays}};
  background["bounces"] = o.bounces > 0 ? nlohmann::json(o.bounces) : nlohmann::json("auto");
  return {
      {"name", "town"},
      {"description", describe(o, town)},
      {"wavelengths", {{"list_nm", o.wavelengths_nm}}},
      {"materials", materials()},
      {"sun", {{"zenith_deg", 35}, {"azimuth_deg", 240}}},
      {"atmosphere",
       {{"model", "clear_sky"},
        {"profile", "mid_latitude_summer"},
        {"day_of_year", 172},
        {"latitude_deg", 45},
        {"surface_altitude_m", 0},
        {"aerosol", {{"type", "rural"}, {"tau500", 0.084}, {"alpha", 1.14}}},
        {"ground_albedo", 0.2},
        {"sky", {{"model", "cie"}, {"type", 12}}}}},
      {"accuracy", {{"sky", {{"rule", "gauss"}, {"samples", 180}}}, {"background", background}}},
      {"geometry", geometry},
  };
}

TownSceneSummary writeTownScene(const std::string& folder, const TownSceneOptions& options) {
  checkOptions(options);
  const GeneratedTown town = generateTown(options.town);
  std::filesystem::create_directories(folder);
  TownSceneSummary summary;
  for (std::size_t m = 0; m < kTownMaterialCount; ++m) {
    const TriangleMesh& mesh = town.mesh.byMaterial[m];
    summary.facetsByMaterial[m] = mesh.triangleCount();
    if (mesh.triangleCount() == 0) continue;
    const std::string name = nameOf(static_cast<TownMaterial>(m));
    writeObj(folder + "/" + name + ".obj", mesh,
             fmt::format("plenoscene generate: town, seed {}, material '{}'\nmetres; x East, y North, z Up",
                         options.town.seed, name));
  }
  summary.scenePath = folder + "/scene.json";
  writeTextFileAtomically(summary.scenePath, townSceneJson(options, town).dump(1) + "\n");
  summary.facets = town.mesh.facetCount();
  summary.buildings = town.layout.buildings.size();
  summary.trees = town.layout.trees.size();
  return summary;
}

}  // namespace plenoscene
