// The light-field file (lightfield/lightfield_file.h) and its reader (lightfield/lightfield_store.h):
// a write → read round trip is bit-identical; damaged or foreign files give an InputError
// naming the file, never a crash; a geo-referenced scene stores the same lobes as the
// centred one. References: the values written (round trip), translation invariance (offset).
#include "input_error_message.h"
#include "lightfield/lightfield_store.h"
#include "openvdb_direct.h"

#include <openvdb/io/Stream.h>
#include "radiance/outgoing_radiance.h"
#include "simulate/simulation.h"
#include "simulated_scene.h"
#include "store/voxel_lobe_builder.h"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// A ground plate and a sphere above it, two bands whose centres and widths are not short
// decimals (so a writer that rounds the metadata text would be caught).
json plateAndSphere(double dx = 0, double dy = 0, double dz = 0) {
  json d = baseScene();
  d["wavelengths"] = {
      {"bands", {{{"centre_nm", 450}, {"fwhm_nm", 10}}, {{"centre_nm", 532.1234567891234}, {"fwhm_nm", 1.0 / 3}}}}};
  d["sun"] = {{"zenith_deg", 25}, {"azimuth_deg", 130}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 64}, {"bounces", 2}};
  d["geometry"] = {rectangle(4, 4, 32, {dx, dy, dz}), sphere(1, 200, {dx + 0.3, dy - 0.2, dz + 2.5})};
  return d;
}

StoreDescription describe(const Scene& scene, const LobeBasis& basis) {
  StoreDescription d;
  d.grid = scene.grid;
  d.basis = basis.name();
  d.order = basis.order();
  d.origin_m = Vec3d(500000.25, 4000000.5, 7.125);
  d.crs = "EPSG:32633";
  d.sunZenith_deg = 25.000000000000004;
  d.sunAzimuth_deg = 130;
  d.atmosphere = "table: test values";
  d.settings = {{"scene", "test.json"}, {"voxel_size_m", 0.1}, {"sky", {{"rule", "gauss"}, {"zenith_samples", 6}}}};
  return d;
}

std::string writeStore(const std::filesystem::path& path, const Simulated& s, const std::string& basisName, int order,
                       bool halfFloats = false) {
  const auto basis = makeLobeBasis(basisName, order);
  const VoxelLobes lobes = buildVoxelLobes(s.scene, *s.radiance, *basis, 0.5);
  StoreDescription d = describe(s.scene, *basis);
  d.halfFloats = halfFloats;
  writeLightField(path.string(), lobes, d);
  return path.string();
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

using VoxelIndex = std::map<std::array<std::int32_t, 3>, std::size_t>;
VoxelIndex indexOf(const VoxelLobes& lobes) {
  VoxelIndex index;
  for (std::size_t v = 0; v < lobes.voxels.size(); ++v) index[lobes.voxels[v]] = v;
  return index;
}

// Rewrites a store through OpenVDB with its grids and file metadata edited.
void rewrite(const std::string& from, const std::string& to,
             const std::function<void(openvdb::GridPtrVec&, openvdb::MetaMap&)>& edit) {
  openvdb::initialize();
  openvdb::io::File in(from);
  in.open(false);
  openvdb::GridPtrVec grids = *in.getGrids();
  openvdb::MetaMap::Ptr meta = in.getMetadata();
  in.close();
  edit(grids, *meta);
  openvdb::io::File out(to);
  out.write(grids, *meta);
  out.close();
}

// The message of the InputError that opening `path` throws ("" if it opens).
std::string openError(const std::string& path) {
  return inputErrorOf([&] { LightFieldStore::open(path); });
}

}  // namespace

TEST_CASE("lightfield store: round trip: coefficients and metadata read back bit-identical", "[lightfield]") {
  // Reference: the VoxelLobes and StoreDescription handed to writeLightField.
  const auto s = simulate(plateAndSphere());
  const TempDirectory dir;
  for (const auto& [name, order] : std::vector<std::pair<std::string, int>>{{"sh", 3}, {"healpix", 2}}) {
    CAPTURE(name, order);
    const auto basis = makeLobeBasis(name, order);
    const VoxelLobes written = buildVoxelLobes(s->scene, *s->radiance, *basis, 0.5);
    const StoreDescription d = describe(s->scene, *basis);
    const std::string path = (dir.path() / (name + ".vdb")).string();
    writeLightField(path, written, d);

    const LightFieldStore store = LightFieldStore::open(path);
    const StoreDescription& r = store.description();
    REQUIRE(r.grid.size() == d.grid.size());
    for (std::size_t c = 0; c < d.grid.size(); ++c) {
      CHECK(r.grid[c].centre_nm == d.grid[c].centre_nm);  // exact: 532.1234567891234 survives the text
      CHECK(r.grid[c].fwhm_nm == d.grid[c].fwhm_nm);
    }
    CHECK(r.basis == d.basis);
    CHECK(r.order == d.order);
    CHECK(r.origin_m == d.origin_m);
    CHECK(r.crs == d.crs);
    CHECK(r.sunZenith_deg == d.sunZenith_deg);
    CHECK(r.sunAzimuth_deg == d.sunAzimuth_deg);
    CHECK(r.atmosphere == d.atmosphere);
    CHECK(r.settings == d.settings);
    CHECK(r.halfFloats == d.halfFloats);
    CHECK(store.voxelSize_m() == written.voxelSize_m);
    CHECK(store.formatVersion() == kStoreFormatVersion);
    CHECK(store.basis().size() == basis->size());

    const VoxelLobes read = store.lobes();
    REQUIRE(read.channels == written.channels);
    REQUIRE(read.coefficients == written.coefficients);
    REQUIRE(read.voxels.size() == written.voxels.size());
    CHECK(store.activeVoxels() == written.voxels.size());
    const VoxelIndex at = indexOf(read);
    const std::size_t N = written.coefficients, C = written.channels;
    std::size_t differing = 0;
    for (std::size_t v = 0; v < written.voxels.size(); ++v) {
      const auto it = at.find(written.voxels[v]);
      REQUIRE(it != at.end());
      const std::size_t u = it->second;
      differing += !sameBits(read.surfaceArea[u], written.surfaceArea[v]);
      for (std::size_t k = 0; k < N; ++k) differing += !sameBits(read.areaLobe(u)[k], written.areaLobe(v)[k]);
      for (std::size_t c = 0; c < C; ++c) {
        for (std::size_t k = 0; k < N; ++k) differing += !sameBits(read.lobe(u, c)[k], written.lobe(v, c)[k]);
      }
    }
    CHECK(differing == 0);

    // Grids: surface_area, N area coefficients, C·N radiance coefficients, all of one topology.
    const auto grids = store.grids();
    REQUIRE(grids.size() == 1 + N + C * N);
    CHECK(grids[0].name == "surface_area");
    CHECK(grids[1].name == "A_000");
    CHECK(grids.back().name == fmt::format("L_{}_{:03d}", d.grid.label(C - 1), N - 1));
    CHECK(grids.back().unit == "W m-2 sr-1 nm-1");
    for (const auto& g : grids) CHECK(g.activeVoxels == written.voxels.size());

    // The accessor evaluates the same lobes at a voxel centre, (i, j, k)·voxel size.
    const auto access = store.accessor();
    const Vec3d toViewer = Vec3d(0.2, -0.1, 1).normalized();
    for (std::size_t v = 0; v < written.voxels.size(); v += 7) {
      const auto& ijk = written.voxels[v];
      const Vec3d centre = Vec3d(ijk[0], ijk[1], ijk[2]) * written.voxelSize_m;
      REQUIRE(access.occupied(centre));
      const std::optional<double> L = access.radiance(centre, toViewer, 1);
      // Seen: a projected area above 1 % of the voxel's facet area (LightFieldStore::Accessor).
      if (basis->evaluate(written.areaLobe(v), nullptr, toViewer) <= 1e-2 * written.surfaceArea[v]) {
        CHECK(!L);
      } else {
        REQUIRE(L);
        // The accessor sums through the basis's LobeForm: the same terms in another order.
        CHECK(*L == Approx(std::max(0.0, basis->evaluate(written.lobe(v, 1), written.areaLobe(v), toViewer)))
                        .epsilon(1e-12)
                        .margin(1e-15));
      }
    }
  }
}

TEST_CASE("lightfield store: half floats: the store holds the coefficients rounded to half precision", "[lightfield]") {
  // Reference: IEEE half keeps an 11-bit significand, relative rounding ≤ 2^-11 for normal numbers.
  const auto s = simulate(plateAndSphere());
  const TempDirectory dir;
  const std::string full = writeStore(dir.path() / "full.vdb", *s, "sh", 4);
  const std::string halved = writeStore(dir.path() / "half.vdb", *s, "sh", 4, true);
  // Blosc packs the float grids well already: halves save little on disk (measured 6 %).
  CHECK(std::filesystem::file_size(halved) < std::filesystem::file_size(full));
  const VoxelLobes a = LightFieldStore::open(full).lobes(), b = LightFieldStore::open(halved).lobes();
  REQUIRE(a.voxels == b.voxels);  // same file order: same topology
  double worst = 0;
  for (std::size_t i = 0; i < a.radiance.size(); ++i) {
    if (std::abs(a.radiance[i]) > 1e-4) worst = std::max(worst, std::abs(b.radiance[i] / a.radiance[i] - 1.0));
  }
  CHECK(worst <= std::ldexp(1.0, -11));
}

TEST_CASE("lightfield store: damaged and foreign files give a clear InputError, never a crash", "[lightfield]") {
  const auto s = simulate(plateAndSphere());
  const TempDirectory dir;
  const std::string good = writeStore(dir.path() / "good.vdb", *s, "sh", 2);
  REQUIRE(openError(good).empty());

  SECTION("a missing file") {
    const std::string path = (dir.path() / "none.vdb").string();
    CHECK_THAT(openError(path), Catch::Contains(path) && Catch::Contains("no such"));
  }
  SECTION("a file that is not OpenVDB") {
    const std::string text = dir.write("text.vdb", "plenoscene light field? no, just text\n").string();
    CHECK_THAT(openError(text), Catch::Contains(text) && Catch::Contains("not an OpenVDB file"));
    const std::string empty = dir.write("empty.vdb", "").string();
    CHECK_THAT(openError(empty), Catch::Contains(empty) && Catch::Contains("not an OpenVDB file"));
  }
  SECTION("an OpenVDB file that is not a store") {
    openvdb::initialize();
    openvdb::FloatGrid::Ptr density = openvdb::FloatGrid::create(0.f);
    density->setName("density");
    density->tree().setValue(openvdb::Coord(1, 2, 3), 1.f);
    const std::string path = (dir.path() / "density.vdb").string();
    openvdb::io::File(path).write({density});
    CHECK_THAT(openError(path), Catch::Contains("not a plenoscene light-field store") && Catch::Contains("density"));
  }
  SECTION("a store written to a stream, without the grid offsets a store is read by") {
    openvdb::io::File in(good);
    in.open(false);
    const openvdb::GridPtrVec grids = *in.getGrids();
    const openvdb::MetaMap::Ptr meta = in.getMetadata();
    in.close();
    const std::string path = (dir.path() / "streamed.vdb").string();
    {
      std::ofstream out(path, std::ios::binary);
      openvdb::io::Stream(out).write(grids, *meta);
    }
    CHECK_THAT(openError(path), Catch::Contains(path) && Catch::Contains("without grid offsets"));
  }
  SECTION("a newer format version") {
    const std::string path = (dir.path() / "future.vdb").string();
    rewrite(good, path, [](openvdb::GridPtrVec&, openvdb::MetaMap& meta) {
      meta.removeMeta("plenoscene_format_version");
      meta.insertMeta("plenoscene_format_version", openvdb::Int32Metadata(kStoreFormatVersion + 1));
    });
    CHECK_THAT(openError(path),
               Catch::Contains(path) && Catch::Contains(fmt::format("version {} is newer", kStoreFormatVersion + 1)));
  }
  SECTION("a grid missing") {
    const std::string path = (dir.path() / "missing.vdb").string();
    const std::string gone = fmt::format("L_{}_003", s->scene.grid.label(1));
    rewrite(good, path, [&](openvdb::GridPtrVec& grids, openvdb::MetaMap&) {
      grids.erase(std::remove_if(grids.begin(), grids.end(), [&](const auto& g) { return g->getName() == gone; }),
                  grids.end());
    });
    CHECK_THAT(openError(path), Catch::Contains("grid '" + gone + "' is missing"));
  }
  SECTION("metadata missing or of the wrong type") {
    const std::string path = (dir.path() / "meta.vdb").string();
    rewrite(good, path, [](openvdb::GridPtrVec&, openvdb::MetaMap& meta) {
      meta.removeMeta("voxel_size_m");
      meta.insertMeta("voxel_size_m", openvdb::StringMetadata("half a metre"));
    });
    CHECK_THAT(openError(path), Catch::Contains("'voxel_size_m' is missing or of the wrong type"));
  }
  SECTION("metadata out of range or at odds with the grids") {
    // Each value a query computes with: a voxel size that is zero (a query marched forever),
    // negative, NaN or unlike the grids' transform; a wavelength list shorter than the
    // radiance grids (a channel silently dropped).
    const auto edited = [&](const std::string& name, const std::string& key, openvdb::Metadata::Ptr value) {
      const std::string path = (dir.path() / name).string();
      rewrite(good, path, [&](openvdb::GridPtrVec&, openvdb::MetaMap& meta) {
        meta.removeMeta(key);
        meta.insertMeta(key, *value);
      });
      return openError(path);
    };
    const double h = LightFieldStore::open(good).voxelSize_m();
    for (const double bad : {0.0, -h, std::nan(""), 2 * h}) {
      CAPTURE(bad);
      CHECK_THAT(edited("voxel.vdb", "voxel_size_m", openvdb::DoubleMetadata(bad).copy()),
                 Catch::Contains("metadata 'voxel_size_m'"));
    }
    CHECK_THAT(edited("short.vdb", "wavelengths_nm", openvdb::StringMetadata("450").copy()),
               Catch::Contains("metadata 'wavelengths_nm' is 1 wavelengths; expected 2 wavelengths"));
    CHECK_THAT(edited("order.vdb", "wavelengths_nm", openvdb::StringMetadata("650,450").copy()),
               Catch::Contains("metadata 'wavelengths_nm': wavelengths must increase"));
  }
  SECTION("a coefficient that is not a finite number") {
    const std::string path = (dir.path() / "nan.vdb").string();
    const std::string poisoned = fmt::format("L_{}_000", s->scene.grid.label(0));
    rewrite(good, path, [&](openvdb::GridPtrVec& grids, openvdb::MetaMap&) {
      for (auto& g : grids) {
        if (g->getName() != poisoned) continue;
        auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(g);
        grid->tree().beginValueOn().setValue(std::nanf(""));
      }
    });
    CHECK_THAT(openError(path), Catch::Contains("grid '" + poisoned + "' holds nan at voxel") &&
                                    Catch::Contains("expected a finite value"));
  }
  SECTION("a truncated file") {
    // Cut at the header, in the metadata, in the grid descriptors and data, and one byte short.
    const auto size = std::filesystem::file_size(good);
    std::string bytes(size, '\0');
    std::ifstream(good, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
    for (const std::size_t keep : {std::size_t{12}, std::size_t{200}, size / 4, size / 2, size * 9 / 10, size - 1}) {
      CAPTURE(keep, size);
      const std::filesystem::path cut = dir.path() / fmt::format("cut_{}.vdb", keep);
      std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(keep));
      CHECK_THAT(openError(cut.string()), Catch::Contains(cut.string()) && Catch::Contains("truncated"));
    }
  }
}

TEST_CASE("lightfield store: a geo-referenced scene stores the same lobes as the centred one", "[lightfield]") {
  // Reference: translation invariance. The scene moved by (500000, 4000000, 0) m with
  // georeference.origin_m at that offset has the same local frame, so every voxel and lobe
  // must match the centred scene's to float rounding; the file records the origin.
  const TempDirectory dir;
  const auto run = [&](const std::string& name, json document) {
    document["output"]["store"] = {{"basis", "sh"}, {"order", 4}, {"voxel_size_m", 0.5}};
    const std::filesystem::path scenePath = dir.write(name + ".json", document.dump());
    runSimulate(scenePath.string(), (dir.path() / name).string(), SimulateOptions{false, false});
    return LightFieldStore::open((dir.path() / name / "lightfield.vdb").string());
  };
  json shifted = plateAndSphere(500000, 4000000, 0);
  shifted["georeference"] = {{"crs", "EPSG:32633"}, {"origin_m", {500000, 4000000, 0}}};
  const LightFieldStore here = run("centred", plateAndSphere()), there = run("shifted", shifted);
  CHECK(here.description().origin_m == Vec3d(0, 0, 0));
  CHECK(there.description().origin_m == Vec3d(500000, 4000000, 0));
  CHECK(there.description().crs == "EPSG:32633");
  const VoxelLobes a = here.lobes(), b = there.lobes();
  REQUIRE(a.voxels.size() > 50);
  REQUIRE(a.voxels == b.voxels);
  double scale = 0, worst = 0;
  for (float x : a.radiance) scale = std::max(scale, double(std::abs(x)));
  for (std::size_t i = 0; i < a.radiance.size(); ++i)
    worst = std::max(worst, double(std::abs(a.radiance[i] - b.radiance[i])));
  double areaWorst = 0;
  for (std::size_t i = 0; i < a.area.size(); ++i)
    areaWorst = std::max(areaWorst, double(std::abs(a.area[i] - b.area[i])));
  CAPTURE(worst, scale, areaWorst);
  CHECK(worst <= 1e-5 * scale);
  CHECK(areaWorst <= 1e-6);
}

TEST_CASE("lightfield store: the first surface voxel along a ray is the one a brute-force search finds",
          "[lightfield]") {
  // Reference: every active voxel's cell [c − h/2, c + h/2]³ intersected with the ray by
  // the slab method; the first is the one entered first (distance 0 if the ray starts in it).
  const auto s = simulate(plateAndSphere());
  const TempDirectory dir;
  const LightFieldStore store = LightFieldStore::open(writeStore(dir.path() / "dda.vdb", *s, "sh", 1));
  const VoxelLobes& lobes = store.lobes();
  const double h = store.voxelSize_m();
  const auto access = store.accessor();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::size_t hits = 0, starts = 0;
  for (int r = 0; r < 2000; ++r) {
    const Vec3d origin(4 * uniform(random), 4 * uniform(random), 2 + 3 * uniform(random));
    const Vec3d direction = Vec3d(uniform(random), uniform(random), uniform(random)).normalized();
    double best = std::numeric_limits<double>::infinity();
    std::size_t first = 0;
    for (std::size_t v = 0; v < lobes.voxels.size(); ++v) {
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        const double lo = (lobes.voxels[v][a] - 0.5) * h, hi = (lobes.voxels[v][a] + 0.5) * h;
        double ta = (lo - origin[a]) / direction[a], tb = (hi - origin[a]) / direction[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 <= t1 && t0 < best) best = t0, first = v;
    }
    const auto hit = access.firstSurface(origin, direction);
    CAPTURE(r, origin.x, origin.y, origin.z, direction.x, direction.y, direction.z);
    REQUIRE(hit.has_value() == std::isfinite(best));
    if (!hit) continue;
    ++hits;
    starts += best == 0;
    CHECK(hit->distance_m == Approx(best).margin(1e-9));
    CHECK(hit->voxel == first);
    CHECK(hit->ijk == lobes.voxels[first]);
    CHECK((hit->point_local_m - (origin + direction * hit->distance_m)).length() < 1e-12);
  }
  CAPTURE(hits, starts);
  CHECK(hits > 300);
  // Limited range: a hit beyond maxDistance is none.
  const Vec3d down(0, 0, -1);
  const auto full = access.firstSurface(Vec3d(0.1, 0.1, 10), down);
  REQUIRE(full);
  CHECK_FALSE(access.firstSurface(Vec3d(0.1, 0.1, 10), down, full->distance_m - 1e-6));
}
