// The light-field writer (lightfield/lightfield_file.h) fills one tree per thread, serialises
// the grids in parallel and appends them with their stream offsets moved. Reference:
// OpenVDB's own writer — the same grids, read back and written again by io::File::write,
// give the same bytes apart from the file's random UUID.
#include "lightfield/lightfield_file.h"
#include "openvdb_direct.h"
#include "simulated_scene.h"
#include "store/voxel_lobe_builder.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

std::string bytesOf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("lightfield file: the writer's bytes are those of OpenVDB's io::File::write", "[lightfield_file]") {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 25}, {"azimuth_deg", 130}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 32}, {"bounces", 1}};
  // Voxels on both sides of x = 0 and y = 0 (four upper tree nodes) and far above.
  d["geometry"] = {rectangle(6, 6, 72), sphere(1, 120, {0.5, -0.5, 40})};
  const auto s = simulate(d);
  const TempDirectory dir;
  for (const bool halfFloats : {false, true}) {
    CAPTURE(halfFloats);
    const auto basis = makeLobeBasis("sh", 2);
    const VoxelLobes lobes = buildVoxelLobes(s->scene, *s->radiance, *basis, 0.25);
    StoreDescription description;
    description.grid = s->scene.grid;
    description.basis = "sh";
    description.order = 2;
    description.atmosphere = "table: test values";
    description.settings = {{"scene", "test.json"}};
    description.halfFloats = halfFloats;
    const auto ours = dir.path() / "ours.vdb", theirs = dir.path() / "theirs.vdb";
    writeLightField(ours.string(), lobes, description);

    openvdb::initialize();
    openvdb::io::File in(ours.string());
    in.open(false);
    openvdb::GridPtrVec grids;
    for (auto it = in.beginName(); it != in.endName(); ++it) grids.push_back(in.readGrid(it.gridName()));
    const openvdb::MetaMap::Ptr meta = in.getMetadata();
    in.close();
    REQUIRE(grids.size() == 1 + 9 * (1 + s->scene.grid.size()));
    // The order of the file: surface_area, A_*, L_<label>_* (labels sort as the channels here).
    std::stable_partition(grids.begin(), grids.end(),
                          [](const openvdb::GridBase::Ptr& g) { return g->getName() == "surface_area"; });
    for (auto& g : grids) {  // what the writer adds again, from the grid itself
      for (const char* key :
           {"file_bbox_min", "file_bbox_max", "file_mem_bytes", "file_voxel_count", "file_compression"}) {
        g->removeMeta(key);
      }
    }
    openvdb::io::File out(theirs.string());
    out.setCompression(
        openvdb::io::COMPRESS_ACTIVE_MASK |
        (openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC : openvdb::io::COMPRESS_ZIP));
    out.write(grids, *meta);
    out.close();

    const std::string a = bytesOf(ours), b = bytesOf(theirs);
    REQUIRE(a.size() == b.size());
    // Header: magic (8 bytes), file version (4), library version (8), offsets flag (1), then
    // the UUID as 36 characters.
    const std::size_t uuidFrom = 21, uuidTo = 21 + 36;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differing += (i < uuidFrom || i >= uuidTo) && a[i] != b[i];
    CHECK(differing == 0);
  }
}
