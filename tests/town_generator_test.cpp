// The scene generator (generate/): determinism for a seed, the facet count against the
// target, every material present, the OBJ files read back through the scene reader with
// the areas of the primitives the layout describes (closed-form areas computed here), a
// flat sports ground, the embedded albedo tables against their CSV sources, and a small
// generated scene through every stage of simulate with finite results.
#include "core/error.h"
#include "core/units.h"
#include "generate/surface_spectra.h"
#include "generate/town_scene.h"
#include "input_error_message.h"
#include "io/csv_table.h"
#include "irradiance/background_irradiance.h"
#include "lightfield/spherical_harmonics_basis.h"
#include "radiance/outgoing_radiance.h"
#include "scene_fixtures.h"
#include "store/voxel_lobe_builder.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

std::string bytesOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TownSceneOptions optionsFor(long facets, std::uint64_t seed, double relief_m = 3) {
  TownSceneOptions o;
  o.town.facets = facets;
  o.town.seed = seed;
  o.town.relief.amplitude_m = relief_m;
  return o;
}

// Facet area per material of a loaded scene, and the area projected on the horizontal.
struct Areas {
  std::map<std::string, double> total, projected;
};

Areas areasOf(const Scene& scene) {
  Areas a;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    const std::string& name = scene.materials[scene.facets.material[f]].name;
    a.total[name] += scene.facets.area_m2[f];
    a.projected[name] += scene.facets.area_m2[f] * std::abs(scene.facets.normal[f].z);
  }
  return a;
}

// Closed forms: walls are rectangles (perimeter × height) plus two gable triangles
// (width × rise / 2 each); a gable roof is two rectangles of length × slope, a flat one
// length × width.
double wallArea(const TownLayout& town) {
  double area = 0;
  for (const Building& b : town.buildings) {
    area += 2 * (b.length_m + b.width_m) * (b.eave_z - b.base_z) + b.width_m * (b.ridge_z - b.eave_z);
  }
  return area;
}

double roofArea(const TownLayout& town) {
  double area = 0;
  for (const Building& b : town.buildings) {
    const double rise = b.ridge_z - b.eave_z;
    area += b.roof == RoofShape::Flat ? b.length_m * b.width_m : 2 * b.length_m * std::hypot(b.width_m / 2, rise);
  }
  return area;
}

// A prolate spheroid's area, 2πa²(1 + (c/(a e)) asin e) with e² = 1 − a²/c² (Beyer, CRC
// Standard Mathematical Tables); every crown has c > a.
double crownArea(const TownLayout& town) {
  double area = 0;
  for (const TreeCrown& t : town.trees) {
    const double a = t.radius_m, c = t.halfHeight_m, e = std::sqrt(1 - a * a / (c * c));
    area += 2 * kPi * a * a * (1 + c / (a * e) * std::asin(e));
  }
  return area;
}

}  // namespace

TEST_CASE("generate: the same seed gives the same bytes, another seed another town", "[generate]") {
  TempDirectory dir;
  const auto first = writeTownScene((dir.path() / "a").string(), optionsFor(20'000, 7));
  const auto again = writeTownScene((dir.path() / "b").string(), optionsFor(20'000, 7));
  const auto other = writeTownScene((dir.path() / "c").string(), optionsFor(20'000, 8));
  CHECK(first.facets == again.facets);
  for (const std::string file : {"scene.json", "soil.obj", "grass.obj", "wall.obj", "roof.obj", "canopy.obj"}) {
    INFO(file);
    CHECK(bytesOf(dir.path() / "a" / file) == bytesOf(dir.path() / "b" / file));
  }
  CHECK(bytesOf(dir.path() / "a" / "soil.obj") != bytesOf(dir.path() / "c" / "soil.obj"));
  CHECK(bytesOf(dir.path() / "a" / "wall.obj") != bytesOf(dir.path() / "c" / "wall.obj"));
}

TEST_CASE("generate: assets/scenes/town is what the generator writes for its README's command", "[generate]") {
  // Reference: the committed asset (seed 1, 50 000 facets asked for, default options); a
  // generator change that moves it must regenerate the asset too.
  TempDirectory dir;
  writeTownScene((dir.path() / "town").string(), optionsFor(50'000, 1));
  const std::filesystem::path asset = std::filesystem::path(PLENOSCENE_ASSETS) / "scenes" / "town";
  for (const std::string file : {"scene.json", "soil.obj", "grass.obj", "wall.obj", "roof.obj", "canopy.obj"}) {
    INFO(file);
    CHECK(bytesOf(dir.path() / "town" / file) == bytesOf(asset / file));
  }
}

TEST_CASE("generate: the facet count is within 3 % of the target", "[generate]") {
  // Reference: the requested count.
  for (long target : {10'000L, 50'000L, 300'000L}) {
    for (std::uint64_t seed : {1u, 2u}) {
      const GeneratedTown town = generateTown(optionsFor(target, seed).town);
      INFO("target " << target << ", seed " << seed << ", got " << town.mesh.facetCount());
      CHECK(std::abs(double(town.mesh.facetCount()) - double(target)) < 0.03 * double(target));
    }
  }
}

TEST_CASE("generate: read back, every material present, areas of the primitives", "[generate]") {
  TempDirectory dir;
  const TownSceneOptions options = optionsFor(200'000, 3);
  const TownSceneSummary summary = writeTownScene(dir.path().string(), options);
  const GeneratedTown town = generateTown(options.town);
  const Scene scene = loadScene(summary.scenePath);
  REQUIRE(scene.facets.size() == summary.facets);
  REQUIRE(scene.facets.degenerateCount == 0);
  REQUIRE(scene.materials.size() == kTownMaterialCount);
  std::vector<std::size_t> perMaterial(scene.materials.size(), 0);
  for (std::uint32_t m : scene.facets.material) ++perMaterial[m];
  for (std::size_t m = 0; m < perMaterial.size(); ++m) {
    INFO(scene.materials[m].name);
    CHECK(perMaterial[m] > 0);
  }
  CHECK(town.layout.buildings.size() > 10);
  CHECK(town.layout.trees.size() > 30);
  const Areas areas = areasOf(scene);
  // Planar pieces are exact up to the OBJ's 0.1 mm rounding and float areas.
  CHECK(areas.total.at("wall") == Approx(wallArea(town.layout)).epsilon(2e-4));
  CHECK(areas.total.at("roof") == Approx(roofArea(town.layout)).epsilon(2e-4));
  CHECK(areas.total.at("grass") == Approx(town.mesh.sportsGround.area()).epsilon(2e-4));
  // The terrain is a height field: its cells project onto the site less the sports ground
  // and the cells left out under buildings, whatever the relief.
  const double cell = town.mesh.cell_m;
  const double soilProjected =
      town.layout.site.area() - town.mesh.sportsGround.area() - double(town.mesh.cellsUnderBuildings) * cell * cell;
  CHECK(areas.projected.at("soil") == Approx(soilProjected).epsilon(2e-4));
  CHECK(areas.total.at("soil") > soilProjected);  // the relief adds area
  // Crowns are UV spheres scaled into spheroids: inscribed polyhedra of the spheroids,
  // a little smaller (the deficit falls as 1/bands²; at this size within 2 %).
  const double crowns = crownArea(town.layout);
  CHECK(areas.total.at("canopy") < crowns);
  CHECK(areas.total.at("canopy") > 0.98 * crowns);
}

TEST_CASE("generate: the sports ground is flat and walls are vertical", "[generate]") {
  const GeneratedTown town = generateTown(optionsFor(30'000, 5).town);
  const TriangleMesh& grass = town.mesh.byMaterial[std::size_t(TownMaterial::Grass)];
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3d& v : grass.vertices) lo = std::min(lo, v.z), hi = std::max(hi, v.z);
  CHECK(hi - lo < 1e-9);
  const TriangleMesh& wall = town.mesh.byMaterial[std::size_t(TownMaterial::Wall)];
  const FacetTable facets = FacetTable::build(wall, Vec3d(0, 0, 0));
  for (std::size_t f = 0; f < facets.size(); ++f) REQUIRE(std::abs(facets.normal[f].z) < 1e-5);
}

TEST_CASE("generate: too few facets and wavelengths outside the tables are input errors", "[generate]") {
  TempDirectory dir;
  // The error names the count the site needs, and that count is enough.
  const std::string message = inputErrorOf([&] { writeTownScene(dir.path().string(), optionsFor(1'000, 1)); });
  std::smatch needed;
  REQUIRE(std::regex_search(message, needed, std::regex("needs --facets ([0-9]+) or more")));
  CHECK_NOTHROW(writeTownScene((dir.path() / "least").string(), optionsFor(std::stol(needed[1].str()), 1)));
  TownSceneOptions outside = optionsFor(20'000, 1);
  outside.wavelengths_nm = {400, 550};
  CHECK_THROWS_WITH(writeTownScene(dir.path().string(), outside), Catch::Contains("420"));
}

TEST_CASE("generate: the embedded albedo tables equal their CSV files", "[generate]") {
  // Reference: the CSV copies in assets/data/surface (sources named in their headers).
  const std::vector<std::pair<AlbedoTable, std::string>> tables{{loamAlbedo(), "feister1995_loam_albedo.csv"},
                                                                {grassAlbedo(), "feister1995_grass_albedo.csv"},
                                                                {bluegrassAlbedo(),
                                                                 "bowker1985_kentucky_bluegrass_albedo.csv"}};
  for (const auto& [table, file] : tables) {
    INFO(file);
    const CsvTable csv = readCsvTable(std::string(PLENOSCENE_ASSETS) + "/data/surface/" + file);
    REQUIRE(csv.rows.size() == table.wavelengths_nm.size());
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      CHECK(csv.rows[i][0] == table.wavelengths_nm[i]);
      CHECK(csv.rows[i][1] == table.albedo[i]);
    }
  }
}

TEST_CASE("generate: a small town through every stage gives finite results", "[generate]") {
  TempDirectory dir;
  const TownSceneSummary summary = writeTownScene(dir.path().string(), optionsFor(10'000, 11));
  const Scene scene = loadScene(summary.scenePath);
  const RayTracer tracer(scene.mesh, scene.facets);
  StageStats stats;
  const SkyQuadrature quadrature = SkyQuadrature::make(scene.sky);
  SkyVisibility visibility;
  const SpectralField E_dir = computeDirectIrradiance(scene, tracer, stats);
  const SpectralField E_sky = computeSkyIrradiance(scene, tracer, quadrature, stats, false, &visibility);
  const BackgroundResult background = computeBackgroundIrradiance(scene, tracer, E_dir, E_sky, false);
  const OutgoingRadiance radiance(scene, quadrature, visibility, E_dir, E_sky, background);
  const std::vector<SpectralField> L_o = outgoingRadianceFields(scene, radiance, scene.viewDirections_rad);
  std::vector<const SpectralField*> fields{&E_dir, &E_sky, &background.E_bkg, &background.E_bkg_stderr};
  for (const SpectralField& f : L_o) fields.push_back(&f);
  for (const SpectralField* f : fields) {
    INFO(f->name << f->qualifier);
    CHECK(std::all_of(f->values.begin(), f->values.end(), [](float v) { return std::isfinite(v) && v >= 0; }));
  }
  // E_dir is formula (2) or 0 (shadow) on every facet: τd·E0·cos θ'.
  const std::vector<double>& E0 = scene.atmosphere->extraterrestrialIrradiance();
  const std::vector<double> tau = scene.atmosphere->directTransmittance(scene.sun.zenith_rad);
  const Vec3d sun = scene.sun.towardSun();
  std::size_t lit = 0;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    const Vec3f& n = scene.facets.normal[f];
    const double cosine = n.x * sun.x + n.y * sun.y + n.z * sun.z;
    if (E_dir.at(f, 1) == 0) continue;
    ++lit;
    REQUIRE(E_dir.at(f, 1) == Approx(tau[1] * E0[1] * cosine).epsilon(1e-5));
  }
  CHECK(lit > scene.facets.size() / 2);
  const SphericalHarmonicsBasis basis(4);
  const VoxelLobes lobes = buildVoxelLobes(scene, radiance, basis, defaultVoxelSize(scene.facets));
  CHECK(std::all_of(lobes.radiance.begin(), lobes.radiance.end(), [](float v) { return std::isfinite(v); }));
  CHECK(std::all_of(lobes.area.begin(), lobes.area.end(), [](float v) { return std::isfinite(v); }));
}
