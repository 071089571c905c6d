// The store's surface (query/stored_surface.h, lightfield/sheet_grids.h): a query that
// meets the store's own triangles and evaluates formula (13) of their sheets, checked
// pixel by pixel against the facet the Embree ray tracer finds on the scene's mesh along
// the same ray and that facet's L_o from OutgoingRadiance (what facets.ply holds), and
// the sheets' grids read back as they were written.
#include "core/error.h"
#include "input_error_message.h"
#include "core/units.h"
#include "lightfield/sheet_grids.h"
#include "query/orthographic_camera.h"
#include "query_fixture.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

namespace {

const json kRpvRoof = {{"model", "rpv"}, {"rho0", 0.1}, {"k", 0.7}, {"theta", -0.1}, {"rho_c", 0.15}};
const json kRossLiRoof = {{"model", "ross_li"}, {"f_iso", 0.1},    {"f_vol", 0.05},
                          {"f_geo", 0.02},      {"hotspot", true}, {"hotspot_width_deg", 3}};

// Lambertian ground, a tower with a directional roof, a grey sphere, an oblique sun.
json towerScene(const json& roofMaterial = kRpvRoof) {
  json d = baseScene();
  d["materials"] = {{"soil", {{"reflectance", 0.2}}}, {"roof", roofMaterial}, {"grey", {{"reflectance", 0.5}}}};
  d["sun"] = {{"zenith_deg", 40}, {"azimuth_deg", 30}};
  d["atmosphere"] = {{"model", "clear_sky"}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 32}, {"bounces", 1}};
  json ground = rectangle(6, 6, 2 * 24 * 24);
  ground["material"] = "soil";
  json roof = rectangle(1.5, 1.5, 2 * 6 * 6, {-1.5, -1.5, 2});
  roof["material"] = "roof";
  d["geometry"] = {ground, roof, sphere(1, 400, {1.2, 1.0, 1.5})};
  for (const auto& [centre, rotate] : std::vector<std::pair<json, json>>{{{-1.5, -0.75, 1}, {-90, 0, 0}},
                                                                         {{-1.5, -2.25, 1}, {90, 0, 0}},
                                                                         {{-0.75, -1.5, 1}, {0, 90, 0}},
                                                                         {{-2.25, -1.5, 1}, {0, -90, 0}}}) {
    d["geometry"].push_back(rectangle(1.5, 2, 2 * 6 * 8, centre, rotate));
  }
  return d;
}

OrthographicCamera view(double zenith_deg, double azimuth_deg, double gsd_m) {
  OrthographicSettings s;
  s.viewZenith_rad = radiansFromDegrees(zenith_deg);
  s.viewAzimuth_rad = radiansFromDegrees(azimuth_deg);
  // Pixel centres off the mesh's grid lines and diagonals: a ray through a shared edge or
  // corner may meet either triangle, on the mesh and in the store alike.
  s.west_m = -2.9 + 0.0137;
  s.east_m = 2.9 + 0.0137;
  s.south_m = -2.9 + 0.0291;
  s.north_m = 2.9 + 0.0291;
  s.groundSampleDistance_m = gsd_m;
  s.sensor = OrthographicSettings::Sensor::AtDistance;
  s.sensorDistance_m = 0;
  return OrthographicCamera(s, 20);
}

struct PixelCounts {
  std::size_t pixels = 0, within1 = 0, within5 = 0;
  double largest = 0;
};

// Each pixel against the mesh: the facet Embree finds and its L_o (13) toward the view.
// A pixel counts as within a bound when the store sees a front surface exactly where the
// mesh does and every channel is within it; a pixel where either sees none is left out
// only when both agree on it.
PixelCounts agreement(const QueryFixture& f, const OrthographicCamera& camera,
                      const std::map<std::uint32_t, bool>* onlyMaterial = nullptr) {
  RayRadiance out;
  computeAtSensorRadiance(f.surfaceQuery(), camera, true, out);
  const Scene& scene = f.simulated->scene;
  const std::size_t C = scene.grid.size();
  const Vec3d toViewer = camera.towardSensor();
  std::vector<float> L(C);
  PixelCounts a;
  for (std::size_t i = 0; i < camera.size(); ++i) {
    const SensorRay ray = camera.ray(i);
    const RayTracer::Hit hit = f.simulated->tracer->firstHit(toFloat(ray.origin_m), toFloat(ray.direction), 1e30f);
    const bool meshFront = hit.facet >= 0 && (toDouble(scene.facets.normal[hit.facet]) ^ toViewer) > 0;
    if (!meshFront && out.seen[i] != Seen::Surface) continue;
    if (onlyMaterial && (!meshFront || !onlyMaterial->count(scene.facets.material[hit.facet]))) continue;
    ++a.pixels;
    if (!meshFront || out.seen[i] != Seen::Surface) {
      a.largest = std::max(a.largest, 1.0);
      continue;
    }
    f.simulated->radiance->toward(static_cast<std::size_t>(hit.facet), {toViewer}, L.data());
    double worst = 0;
    for (std::size_t c = 0; c < C; ++c) worst = std::max(worst, std::abs(double(out.Lo[i * C + c]) / L[c] - 1));
    a.within1 += worst <= 0.01;
    a.within5 += worst <= 0.05;
    a.largest = std::max(a.largest, worst);
  }
  return a;
}

const QueryFixture& towerFixture() {
  static const QueryFixture fixture(towerScene());
  return fixture;
}

// The tower at 24 wavelengths, 420–2260 nm every 80 nm: its store keeps a spectral basis.
const QueryFixture& manyChannelFixture() {
  static const QueryFixture fixture = [] {
    json d = towerScene();
    d["wavelengths"] = {{"range_nm", {420, 2260, 80}}};
    return QueryFixture(d);
  }();
  return fixture;
}

}  // namespace

TEST_CASE("stored surface: 5 cm pixels agree with formula (13) on the mesh at shadow edges and silhouettes",
          "[stored_surface]") {
  const QueryFixture& f = towerFixture();
  // Nadir, 30° off nadir, and the sun's own direction (the RPV roof's hot spot).
  for (const auto& [zenith, azimuth] : std::vector<std::pair<double, double>>{{0, 0}, {30, 120}, {40, 30}}) {
    CAPTURE(zenith, azimuth);
    const PixelCounts a = agreement(f, view(zenith, azimuth, 0.05));
    CAPTURE(a.pixels, a.within1, a.within5, a.largest);
    REQUIRE(a.pixels > 10000);
    // The store's own bound: the sheet tolerance (2e-3 of E_in) and the diffuse lobe's fit.
    CHECK(a.within1 == a.pixels);
    CHECK(a.largest <= 0.01);
  }
}

TEST_CASE("stored surface: at many wavelengths the spectral basis keeps every pixel within 1 % of formula (13)",
          "[stored_surface][spectral_basis]") {
  // Reference: L_o (13) on the mesh at every channel, as in the 5 cm test above; the basis
  // adds its residual (at most output.store.spectral_tolerance, 1e-3, of each sheet's lobes).
  const QueryFixture& f = manyChannelFixture();
  const StoreDescription& description = f.store->description();
  REQUIRE(description.spectral.rank > 0);
  CHECK(description.spectral.rank <= 12);
  CHECK(description.spectralErrorSheets.largest <= 1e-3);
  CHECK(description.spectralErrorVoxels.largest <= 1e-3);
  for (const auto& [zenith, azimuth] : std::vector<std::pair<double, double>>{{0, 0}, {40, 30}}) {
    CAPTURE(zenith, azimuth);
    const PixelCounts a = agreement(f, view(zenith, azimuth, 0.05));
    CAPTURE(a.pixels, a.within1, a.largest);
    REQUIRE(a.pixels > 10000);
    CHECK(a.within1 == a.pixels);
  }

  // One wavelength without the voxel lobes: what query reads. Its sheets are the full
  // store's at that channel, value for value; no voxel-lobe grid is read.
  const double w = description.grid[7].centre_nm;
  const LightFieldStore one = LightFieldStore::open(f.path, {{w}, false});
  REQUIRE(one.description().grid.size() == 1);
  CHECK(one.description().grid[0].centre_nm == w);
  CHECK(one.fileChannels() == 24);
  CHECK_FALSE(one.hasVoxelLobes());
  CHECK(one.description().sunBeam.at(0) == description.sunBeam.at(7));
  for (const auto& g : one.grids()) CHECK((g.name == "surface_area" || g.points));
  const SurfaceSheets& all = *f.store->sheets();
  const SurfaceSheets& single = *one.sheets();
  REQUIRE(single.size() == all.size());
  for (std::size_t sheet = 0; sheet < all.size(); sheet += 37) {
    for (std::size_t k = 0; k < all.coefficients; ++k)
      CHECK(single.diffuseLobe(sheet, 0)[k] == all.diffuseLobe(sheet, 7)[k]);
  }
  CHECK_THAT(inputErrorOf([&] { LightFieldStore::open(f.path, {{w + 1}, false}); }),
             Contains("not in the store") && Contains(fmt::format("{:g}", w + 1)));
}

TEST_CASE("stored surface: RPV and Ross-Li roofs keep their hot spot within 1 % of formula (13)", "[stored_surface]") {
  const QueryFixture rossLi(towerScene(kRossLiRoof));
  for (const QueryFixture* f : {&towerFixture(), &rossLi}) {
    const std::string model = f->document["materials"]["roof"]["model"];
    // Materials in the order of their names: grey, roof, soil.
    const std::map<std::uint32_t, bool> roof{{1, true}};
    REQUIRE(f->simulated->scene.materials[1].name == "roof");
    for (const auto& [zenith, azimuth] : std::vector<std::pair<double, double>>{{40, 30}, {0, 0}, {60, 210}}) {
      CAPTURE(model, zenith, azimuth);
      const PixelCounts a = agreement(*f, view(zenith, azimuth, 0.05), &roof);
      CAPTURE(a.pixels, a.within1, a.largest);
      REQUIRE(a.pixels > 300);
      CHECK(a.within1 == a.pixels);
    }
  }
}

TEST_CASE("stored surface: the sheets and triangles read back as written", "[stored_surface][data_format]") {
  const QueryFixture& f = towerFixture();
  const SurfaceSheets& w = f.writtenSheets;
  const SurfaceSheets& r = *f.store->sheets();
  REQUIRE(r.size() == w.size());
  REQUIRE(r.triangles.size() == w.triangles.size());
  CHECK(r.order == w.order);
  CHECK(r.tolerance == w.tolerance);
  for (std::size_t s = 0; s < w.size(); ++s) {
    CHECK(r.voxel[s] == w.voxel[s]);
    CHECK(r.normal[s] == w.normal[s]);
    CHECK(r.area_m2[s] == w.area_m2[s]);
    CHECK(r.material[s] == w.material[s]);
    CHECK(r.litFraction[s] == w.litFraction[s]);
    CHECK((r.centroid_m[s] - w.centroid_m[s]).length() <= 0.5 * QueryFixture::kVoxelSize_m);
  }
  CHECK(r.diffuse == w.diffuse);  // 32-bit floats, bit for bit
  // Triangles come back in the point grid's order: matched by their corners.
  using Corners = std::array<float, 9>;
  const auto corners = [](const std::array<Vec3f, 3>& t) {
    return Corners{t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z};
  };
  std::map<Corners, std::uint32_t> written;
  for (std::size_t t = 0; t < w.triangles.size(); ++t) written[corners(w.triangles[t])] = w.sheetOfTriangle[t];
  std::size_t matched = 0;
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    const auto it = written.find(corners(r.triangles[t]));
    REQUIRE(it != written.end());
    matched += it->second == r.sheetOfTriangle[t];
  }
  CHECK(matched == r.triangles.size());
}

TEST_CASE("stored surface: the grids are OpenVDB point grids with the documented attributes",
          "[stored_surface][data_format]") {
  const QueryFixture& f = towerFixture();
  openvdb::initialize();
  openvdb::io::File file(f.path);
  file.open();
  CHECK(file.getMetadata()->metaValue<std::int32_t>("plenoscene_format_version") == kStoreFormatVersion);
  CHECK(file.getMetadata()->metaValue<std::int32_t>("sheet_order") == 4);
  const std::map<std::string, std::vector<std::string>> expected{
      {kSheetGridName, {"P", "id", "area", "normal", "material", "lit_fraction", "diffuse"}},
      {kTriangleGridName, {"P", "v0", "v1", "v2", "sheet"}}};
  for (const auto& [name, attributes] : expected) {
    CAPTURE(name);
    const auto grid = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid(name));
    REQUIRE(grid);
    CHECK(grid->voxelSize().x() == Approx(QueryFixture::kVoxelSize_m));
    const auto leaf = grid->tree().cbeginLeaf();
    REQUIRE(leaf);
    for (const std::string& a : attributes) {
      CAPTURE(a);
      CHECK(leaf->attributeSet().find(a) != openvdb::points::AttributeSet::INVALID_POS);
    }
  }
  file.close();
}

TEST_CASE("stored surface: a store without sheets, or with a damaged sheet grid, is refused by name",
          "[stored_surface]") {
  const QueryFixture& f = towerFixture();
  TempDirectory folder;
  // A store of voxel lobes alone (as format 2 held): the query says what to do.
  StoreDescription d = f.store->description();
  const std::string lobesOnly = (folder.path() / "lobes.vdb").string();
  writeLightField(lobesOnly, f.written, d);
  const LightFieldStore store = LightFieldStore::open(lobesOnly);
  CHECK(store.sheets() == nullptr);
  CHECK_THROWS_WITH(StoredSurface(store, lobesOnly), Contains("lobes.vdb") && Contains("keeps no surface sheets"));
  // A triangle that names a sheet the store does not hold.
  SurfaceSheets broken = f.writtenSheets;
  broken.sheetOfTriangle.front() = static_cast<std::uint32_t>(broken.size() + 7);
  const std::string badTriangle = (folder.path() / "bad.vdb").string();
  writeLightField(badTriangle, f.written, d, &broken);
  CHECK_THROWS_WITH(LightFieldStore::open(badTriangle),
                    Contains("bad.vdb") && Contains("surface_triangles") && Contains("names sheet"));
  // Materials that do not cover the sheets.
  SurfaceSheets unknownMaterial = f.writtenSheets;
  unknownMaterial.material.front() = 9;
  const std::string badMaterial = (folder.path() / "material.vdb").string();
  writeLightField(badMaterial, f.written, d, &unknownMaterial);
  const LightFieldStore withBadMaterial = LightFieldStore::open(badMaterial);
  CHECK_THROWS_WITH(StoredSurface(withBadMaterial, badMaterial), Contains("material.vdb") && Contains("material 9"));
}

TEST_CASE("stored surface: a spectral basis is kept in documented grids and metadata; damaged ones are refused by name",
          "[stored_surface][spectral_basis][data_format]") {
  const QueryFixture& f = manyChannelFixture();
  const StoreDescription& d = f.store->description();
  const std::size_t R = d.spectral.rank, N = f.written.coefficients;
  REQUIRE(R > 0);
  openvdb::initialize();
  openvdb::io::File file(f.path);
  file.open();
  const openvdb::MetaMap::Ptr meta = file.getMetadata();
  CHECK(meta->metaValue<std::int32_t>("spectral_rank") == static_cast<std::int32_t>(R));
  CHECK(meta->metaValue<double>("spectral_tolerance") == 1e-3);
  CHECK(meta->metaValue<double>("spectral_error_voxels_largest") == d.spectralErrorVoxels.largest);
  CHECK(meta->metaValue<double>("spectral_error_sheets_rms") == d.spectralErrorSheets.rms);
  std::size_t basisGrids = 0, channelGrids = 0;
  for (auto g = file.beginName(); g != file.endName(); ++g) {
    basisGrids += g.gridName().rfind("L_b", 0) == 0;
    channelGrids += g.gridName().rfind("L_", 0) == 0 && g.gridName().rfind("L_b", 0) != 0;
  }
  CHECK(basisGrids == R * N);
  CHECK(channelGrids == 0);
  const auto weights = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid(fmt::format("L_b{:02d}_{:03d}", R - 1, N - 1)));
  REQUIRE(weights);
  CHECK(weights->metaValue<std::string>("unit") == "W m-2 sr-1 nm-1 per unit basis spectrum");
  const auto sheets = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid(kSheetGridName));
  const auto leaf = sheets->tree().cbeginLeaf();
  CHECK(leaf->constAttributeArray("diffuse").stride() == R * f.writtenSheets.coefficients);
  file.close();

  TempDirectory folder;
  // The store rewritten through OpenVDB with its file metadata edited.
  const auto refusal = [&](const std::string& name, const std::function<void(openvdb::MetaMap&)>& edit) {
    openvdb::io::File in(f.path);
    in.open(false);
    const openvdb::GridPtrVec grids = *in.getGrids();
    const openvdb::MetaMap::Ptr edited = in.getMetadata();
    in.close();
    edit(*edited);
    const std::string path = (folder.path() / name).string();
    openvdb::io::File(path).write(grids, *edited);
    return inputErrorOf([&] { LightFieldStore::open(path); });
  };
  const std::string basis = meta->metaValue<std::string>("spectral_basis");
  CHECK_THAT(refusal("short.vdb",
                     [&](openvdb::MetaMap& m) {
                       m.removeMeta("spectral_basis");
                       m.insertMeta("spectral_basis", openvdb::StringMetadata(basis.substr(0, basis.rfind(','))));
                     }),
             Contains("short.vdb") && Contains("'spectral_basis'") && Contains("spectral_rank × wavelengths"));
  CHECK_THAT(refusal("large.vdb",
                     [&](openvdb::MetaMap& m) {
                       m.removeMeta("spectral_basis");
                       m.insertMeta("spectral_basis", openvdb::StringMetadata("1e300" + basis.substr(basis.find(','))));
                     }),
             Contains("large.vdb") && Contains("within [-1, 1]"));
  CHECK_THAT(refusal("rank.vdb",
                     [&](openvdb::MetaMap& m) {
                       m.removeMeta("spectral_rank");
                       m.insertMeta("spectral_rank", openvdb::Int32Metadata(static_cast<std::int32_t>(R + 1)));
                     }),
             Contains("rank.vdb") && Contains("spectral_rank"));
  // A store cut short anywhere in its grids.
  const std::string whole = (folder.path() / "whole.vdb").string();
  StoreDescription full = d;
  full.grid = f.simulated->scene.grid;
  writeLightField(whole, f.written, full, &f.writtenSheets);
  const auto size = std::filesystem::file_size(whole);
  for (double share : {0.3, 0.7, 0.999}) {
    const std::string cut = (folder.path() / "cut.vdb").string();
    std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, static_cast<std::uintmax_t>(share * double(size)));
    CAPTURE(share);
    CHECK_THAT(inputErrorOf([&] { LightFieldStore::open(cut); }), Contains("cut.vdb") && Contains("truncated"));
  }
}
