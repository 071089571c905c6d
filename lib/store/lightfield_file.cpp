#include "store/lightfield_file.h"

#include "output/atomic_file.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <fstream>
#include <stdexcept>

namespace plenoscene {
namespace {

// OpenVDB's own file layout (io::File::write: header, file metadata, grid count, then each
// grid with its descriptor and offsets), written one grid at a time. Every grid of the
// store has the topology of surface_area, so one tree is filled with each grid's values in
// turn and written, rather than a tree per grid held at once: each tree costs 1.4 MB on the
// default scene (the upper internal nodes), and touching 101 of them (5 300 for 211 bands)
// for the first time was most of the write time.
class GridStreamWriter : public openvdb::io::Archive {
 public:
  GridStreamWriter(const std::string& path, std::uint32_t compression) : file_(path, std::ios::binary | std::ios::trunc) {
    if (!file_) throw std::runtime_error("cannot open " + path + " for writing");
    setCompression(compression);
  }

  void begin(const openvdb::MetaMap& meta, std::int32_t gridCount) {
    streamMetadata_ = std::make_shared<openvdb::io::StreamMetadata>();
    openvdb::io::setStreamMetadataPtr(file_, streamMetadata_, /*transfer=*/false);
    openvdb::io::setDataCompression(file_, compression());
    openvdb::io::setWriteGridStatsMetadata(file_, isGridStatsMetadataEnabled());
    writeHeader(file_, /*seekable=*/true);
    meta.writeMeta(file_);
    file_.write(reinterpret_cast<const char*>(&gridCount), sizeof gridCount);
  }

  void write(const openvdb::GridBase::ConstPtr& grid) {
    openvdb::io::GridDescriptor descriptor(grid->getName(), grid->type(), grid->saveFloatAsHalf());
    writeGrid(descriptor, grid, file_, /*seekable=*/true);
    openvdb::io::setDataCompression(file_, compression());  // mask compression is set per grid
  }

  void end(const std::string& path) {
    file_.close();
    if (!file_) throw std::runtime_error("cannot write " + path);
  }

 private:
  std::ofstream file_;
  openvdb::io::StreamMetadata::Ptr streamMetadata_;
};

std::string joined(const SpectralGrid& grid, bool fwhm) {
  std::string s;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    // "{}" is the shortest text that reads back to the same double: the round trip is exact.
    s += (c ? "," : "") + fmt::format("{}", fwhm ? grid[c].fwhm_nm : grid[c].centre_nm);
  }
  return s;
}

openvdb::MetaMap fileMetadata(const VoxelLobes& lobes, const StoreDescription& d) {
  openvdb::MetaMap meta;
  meta.insertMeta("plenoscene_format_version", openvdb::Int32Metadata(kStoreFormatVersion));
  meta.insertMeta("plenoscene_version", openvdb::StringMetadata(PLENOSCENE_VERSION));
  meta.insertMeta("content", openvdb::StringMetadata("outgoing radiance lobes per voxel and wavelength"));
  meta.insertMeta("unit_radiance", openvdb::StringMetadata("W m-2 sr-1 nm-1"));
  meta.insertMeta("unit_length", openvdb::StringMetadata("m"));
  meta.insertMeta("frame", openvdb::StringMetadata("x East, y North, z Up, metres, relative to origin_m; "
                                                   "directions are world directions toward the viewer"));
  meta.insertMeta("wavelengths_nm", openvdb::StringMetadata(joined(d.grid, false)));
  meta.insertMeta("fwhm_nm", openvdb::StringMetadata(joined(d.grid, true)));
  meta.insertMeta("basis", openvdb::StringMetadata(d.basis));
  meta.insertMeta("order", openvdb::Int32Metadata(d.order));
  meta.insertMeta("coefficients", openvdb::Int32Metadata(static_cast<int>(lobes.coefficients)));
  meta.insertMeta("voxel_size_m", openvdb::DoubleMetadata(lobes.voxelSize_m));
  meta.insertMeta("origin_m", openvdb::Vec3DMetadata(openvdb::Vec3d(d.origin_m.x, d.origin_m.y, d.origin_m.z)));
  meta.insertMeta("crs", openvdb::StringMetadata(d.crs));
  meta.insertMeta("sun_zenith_deg", openvdb::DoubleMetadata(d.sunZenith_deg));
  meta.insertMeta("sun_azimuth_deg", openvdb::DoubleMetadata(d.sunAzimuth_deg));
  meta.insertMeta("atmosphere", openvdb::StringMetadata(d.atmosphere));
  meta.insertMeta("settings", openvdb::StringMetadata(d.settings.dump()));
  return meta;
}

// Where each voxel's value lives in a tree of the store's topology: its leaf and offset.
struct VoxelSlots {
  std::vector<openvdb::FloatTree::LeafNodeType*> leaf;
  std::vector<openvdb::Index> offset;

  VoxelSlots(openvdb::FloatTree& tree, const VoxelLobes& lobes) {
    for (const auto& v : lobes.voxels) {
      const openvdb::Coord ijk(v[0], v[1], v[2]);
      leaf.push_back(tree.probeLeaf(ijk));
      offset.push_back(openvdb::FloatTree::LeafNodeType::coordToOffset(ijk));
    }
  }
};

}  // namespace

void writeLightField(const std::string& path, const VoxelLobes& lobes, const StoreDescription& d) {
  openvdb::initialize();
  const std::size_t N = lobes.coefficients, C = lobes.channels, V = lobes.voxels.size();
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.f);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(lobes.voxelSize_m));
  {
    auto access = grid->getAccessor();
    for (std::size_t v = 0; v < V; ++v) {
      access.setValueOn(openvdb::Coord(lobes.voxels[v][0], lobes.voxels[v][1], lobes.voxels[v][2]), 0.f);
    }
  }
  const VoxelSlots slots(grid->tree(), lobes);
  // Every grid has the topology of surface_area: the same active voxels, the values of `valueOf`.
  const auto fill = [&](const std::string& name, const std::string& unit, bool half, const auto& valueOf) {
    for (std::size_t v = 0; v < V; ++v) slots.leaf[v]->setValueOnly(slots.offset[v], valueOf(v));
    grid->setName(name);
    grid->insertMeta("unit", openvdb::StringMetadata(unit));
    grid->setSaveFloatAsHalf(half);
  };

  AtomicFile file(path);
  // ACTIVE_MASK (OpenVDB's default, which setCompression replaces) writes only the active
  // values of each leaf: without it every leaf's 512 values went to Blosc and the default
  // scene's store was 2 500 bytes per voxel instead of a few hundred.
  GridStreamWriter out(file.temporaryPath(), openvdb::io::COMPRESS_ACTIVE_MASK |
                                                 (openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC
                                                                                              : openvdb::io::COMPRESS_ZIP));
  out.begin(fileMetadata(lobes, d), static_cast<std::int32_t>(1 + N + C * N));
  fill("surface_area", "m2", false, [&](std::size_t v) { return lobes.surfaceArea[v]; });
  out.write(grid);
  for (std::size_t k = 0; k < N; ++k) {
    fill(fmt::format("A_{:03d}", k), "m2", d.halfFloats, [&](std::size_t v) { return lobes.areaLobe(v)[k]; });
    out.write(grid);
  }
  for (std::size_t c = 0; c < C; ++c) {
    for (std::size_t k = 0; k < N; ++k) {
      fill(fmt::format("L_{}_{:03d}", d.grid.label(c), k), "W m-2 sr-1 nm-1", d.halfFloats,
           [&](std::size_t v) { return lobes.lobe(v, c)[k]; });
      out.write(grid);
    }
  }
  out.end(file.temporaryPath());
  file.commit();
}

}  // namespace plenoscene
