#include "lightfield/lightfield_file.h"

#include "io/atomic_file.h"
#include "lightfield/sheet_grids.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace plenoscene {
namespace {

// A stream tagged as io::Archive tags the file it writes (stream metadata, compression,
// grid statistics), so that grids serialised on it read as if written in the file. `meta`
// must outlive the stream's use.
void tagStream(std::ostream& os, const openvdb::io::Archive& archive, openvdb::io::StreamMetadata::Ptr& meta) {
  openvdb::io::setStreamMetadataPtr(os, meta, /*transfer=*/false);
  openvdb::io::setDataCompression(os, archive.compression());
  openvdb::io::setWriteGridStatsMetadata(os, archive.isGridStatsMetadataEnabled());
}

// One grid as io::Archive writes it (descriptor, three stream offsets, metadata, transform,
// topology, buffers), serialised to memory with offsets counted from the chunk's start.
struct GridChunk {
  std::string bytes;
  std::int64_t offsets[3];  // grid, blocks, end (GridDescriptor::writeStreamPos)
  std::size_t offsetsAt;    // where they are in `bytes`
};

// OpenVDB's own file layout (io::File::write: header, file metadata, grid count, then each
// grid with its descriptor and absolute offsets). Grids are serialised to memory
// independently (so in parallel) and appended in order, their offsets moved by the chunk's
// place in the file.
class GridFileWriter : public openvdb::io::Archive {
 public:
  GridFileWriter(const std::string& path, std::uint32_t compression) : file_(path, std::ios::binary | std::ios::trunc) {
    if (!file_) throw std::runtime_error("cannot open " + path + " for writing");
    setCompression(compression);
  }

  void begin(const openvdb::MetaMap& meta, std::int32_t gridCount) {
    tagStream(file_, *this, streamMetadata_);
    writeHeader(file_, /*seekable=*/true);
    meta.writeMeta(file_);
    file_.write(reinterpret_cast<const char*>(&gridCount), sizeof gridCount);
  }

  // Thread-safe: touches neither the file nor the writer.
  GridChunk serialise(const openvdb::GridBase::ConstPtr& grid) const {
    auto meta = std::make_shared<openvdb::io::StreamMetadata>();
    std::ostringstream os(std::ios::binary);
    tagStream(os, *this, meta);
    openvdb::io::GridDescriptor descriptor(grid->getName(), grid->type(), grid->saveFloatAsHalf());
    writeGrid(descriptor, grid, os, /*seekable=*/true);
    const std::size_t offsetsAt = static_cast<std::size_t>(descriptor.getGridPos()) - 3 * sizeof(std::int64_t);
    return {std::move(os).str(),
            {descriptor.getGridPos(), descriptor.getBlockPos(), descriptor.getEndPos()},
            offsetsAt};
  }

  void append(GridChunk& chunk) {
    const std::int64_t base = file_.tellp();
    for (int i = 0; i < 3; ++i) {
      const std::int64_t absolute = chunk.offsets[i] + base;
      std::memcpy(&chunk.bytes[chunk.offsetsAt + i * sizeof absolute], &absolute, sizeof absolute);
    }
    file_.write(chunk.bytes.data(), static_cast<std::streamsize>(chunk.bytes.size()));
  }

  void end(const std::string& path) {
    file_.close();
    if (!file_) throw writeFailure(path);
  }

 private:
  std::ofstream file_;
  openvdb::io::StreamMetadata::Ptr streamMetadata_ = std::make_shared<openvdb::io::StreamMetadata>();
};

std::string joined(const SpectralGrid& grid, bool fwhm) {
  std::string s;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    // "{}" is the shortest text that reads back to the same double: the round trip is exact.
    s += (c ? "," : "") + fmt::format("{}", fwhm ? grid[c].fwhm_nm : grid[c].centre_nm);
  }
  return s;
}

// Comma-separated, each the shortest text that reads back to the same value.
template <class T>
std::string numbers(const std::vector<T>& values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? "," : "") + fmt::format("{}", values[i]);
  return s;
}

openvdb::MetaMap fileMetadata(const VoxelLobes& lobes, const StoreDescription& d, const SurfaceSheets* sheets) {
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
  meta.insertMeta("atmosphere_model", openvdb::StringMetadata(d.atmosphereModel.dump()));
  meta.insertMeta("settings", openvdb::StringMetadata(d.settings.dump()));
  if (sheets) {
    meta.insertMeta("materials_model", openvdb::StringMetadata(d.materialsModel.dump()));
    meta.insertMeta("sun_beam_irradiance", openvdb::StringMetadata(numbers(d.sunBeam)));
    meta.insertMeta("sheet_order", openvdb::Int32Metadata(sheets->order));
    meta.insertMeta("sheet_tolerance", openvdb::DoubleMetadata(sheets->tolerance));
  }
  const SpectralBasis& basis = d.spectral;
  meta.insertMeta("spectral_rank", openvdb::Int32Metadata(static_cast<int>(basis.rank)));
  if (basis.rank > 0) {
    meta.insertMeta("spectral_basis", openvdb::StringMetadata(numbers(basis.spectra)));
    meta.insertMeta("spectral_tolerance", openvdb::DoubleMetadata(d.spectralTolerance));
    meta.insertMeta("spectral_error_voxels_largest", openvdb::DoubleMetadata(d.spectralErrorVoxels.largest));
    meta.insertMeta("spectral_error_voxels_rms", openvdb::DoubleMetadata(d.spectralErrorVoxels.rms));
    if (sheets) {
      meta.insertMeta("spectral_error_sheets_largest", openvdb::DoubleMetadata(d.spectralErrorSheets.largest));
      meta.insertMeta("spectral_error_sheets_rms", openvdb::DoubleMetadata(d.spectralErrorSheets.rms));
    }
  }
  return meta;
}

// A grid of the store's topology whose values are refilled for each grid written: every
// grid has the active voxels of surface_area, so one tree per thread serves them all
// instead of a tree per grid (1.4 MB each on the default scene, mostly upper internal
// nodes; touching 101 of them, or 5 300 for 211 bands, for the first time was most of the
// write time).
struct ReusedGrid {
  openvdb::FloatGrid::Ptr grid;
  std::vector<openvdb::FloatTree::LeafNodeType*> leaf;  // voxel v's leaf and offset in it
  std::vector<openvdb::Index> offset;

  ReusedGrid(const openvdb::FloatGrid& topology, const VoxelLobes& lobes) : grid(topology.deepCopy()) {
    for (const auto& v : lobes.voxels) {
      const openvdb::Coord ijk(v[0], v[1], v[2]);
      leaf.push_back(grid->tree().probeLeaf(ijk));
      offset.push_back(openvdb::FloatTree::LeafNodeType::coordToOffset(ijk));
    }
  }
};

// Name, unit, precision and values of grid g: surface_area, then A_k, then L_<label>_k.
struct GridContent {
  std::string name, unit;
  bool half;
  const float* values;  // voxel v's value at values[v · stride]
  std::size_t stride;
};

// `weights`: the voxels' basis weights [voxel · R · N + r · N + k] with a spectral basis.
GridContent contentOf(std::size_t g, const VoxelLobes& lobes, const StoreDescription& d,
                      const std::vector<float>& weights) {
  const std::size_t N = lobes.coefficients, C = lobes.channels, R = d.spectral.rank;
  if (g == 0) return {"surface_area", "m2", false, lobes.surfaceArea.data(), 1};
  if (g <= N) return {fmt::format("A_{:03d}", g - 1), "m2", d.halfFloats, &lobes.area[g - 1], N};
  const std::size_t row = (g - 1 - N) / N, k = (g - 1 - N) % N;
  if (R > 0) {
    return {fmt::format("L_b{:02d}_{:03d}", row, k), "W m-2 sr-1 nm-1 per unit basis spectrum", d.halfFloats,
            &weights[row * N + k], R * N};
  }
  return {fmt::format("L_{}_{:03d}", d.grid.label(row), k), "W m-2 sr-1 nm-1", d.halfFloats,
          &lobes.radiance[row * N + k], C * N};
}

// Every voxel's lobes as weights of the basis spectra (nothing without a basis).
std::vector<float> voxelWeights(const VoxelLobes& lobes, const SpectralBasis& basis) {
  const std::size_t N = lobes.coefficients, C = lobes.channels, R = basis.rank, V = lobes.voxels.size();
  std::vector<float> weights(R > 0 ? V * R * N : 0);
  if (R == 0) return weights;
  tbb::parallel_for(std::size_t{0}, V, [&](std::size_t v) {
    basis.project(&lobes.radiance[v * C * N], N, &weights[v * R * N]);
  });
  return weights;
}

}  // namespace

const char* openvdbVersion() { return openvdb::getLibraryVersionString(); }

void writeLightField(const std::string& path, const VoxelLobes& lobes, const StoreDescription& d,
                     const SurfaceSheets* sheets) {
  openvdb::initialize();
  const SpectralBasis& spectral = d.spectral;
  if (spectral.rank > 0 && (spectral.channels != lobes.channels || spectral.spectra.size() != spectral.rank * spectral.channels)) {
    throw std::invalid_argument(fmt::format("writeLightField: a spectral basis of {} values for {} channels and rank {}; "
                                            "the lobes have {} channels",
                                            spectral.spectra.size(), spectral.channels, spectral.rank, lobes.channels));
  }
  if (sheets && sheets->channels != lobes.channels) {
    throw std::invalid_argument("writeLightField: the sheets and the voxel lobes differ in channels");
  }
  const std::size_t N = lobes.coefficients, V = lobes.voxels.size();
  const std::size_t rows = d.spectral.rank > 0 ? d.spectral.rank : lobes.channels, lobeGrids = 1 + N + rows * N;
  const std::vector<float> weights = voxelWeights(lobes, d.spectral);
  std::vector<openvdb::GridBase::ConstPtr> pointGrids;
  if (sheets) {
    pointGrids.push_back(sheetGrid(*sheets, lobes.voxelSize_m, d.halfFloats, d.spectral));
    pointGrids.push_back(triangleGrid(*sheets, lobes.voxelSize_m));
  }
  const std::size_t grids = lobeGrids + pointGrids.size();
  openvdb::FloatGrid topology(0.f);
  topology.setTransform(openvdb::math::Transform::createLinearTransform(lobes.voxelSize_m));
  {
    auto access = topology.getAccessor();
    for (const auto& v : lobes.voxels) access.setValueOn(openvdb::Coord(v[0], v[1], v[2]), 0.f);
  }
  tbb::enumerable_thread_specific<ReusedGrid> reused([&] { return ReusedGrid(topology, lobes); });

  AtomicFile file(path);
  // ACTIVE_MASK (OpenVDB's default, which setCompression replaces) writes only the active
  // values of each leaf: without it every leaf's 512 values went to Blosc and the default
  // scene's store was 2 500 bytes per voxel instead of a few hundred.
  GridFileWriter out(file.temporaryPath(),
                     openvdb::io::COMPRESS_ACTIVE_MASK |
                         (openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC
                                                                      : openvdb::io::COMPRESS_ZIP));
  out.begin(fileMetadata(lobes, d, sheets), static_cast<std::int32_t>(grids));
  // Grids are filled and serialised in parallel and appended in order; a few in flight per
  // thread bound the memory.
  std::size_t next = 0;
  tbb::parallel_pipeline(
      2 * static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()),
      tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& control) {
        if (next == grids) control.stop();
        return next++;
      }) & tbb::make_filter<std::size_t, GridChunk>(tbb::filter_mode::parallel, [&](std::size_t g) {
        if (g >= lobeGrids) return out.serialise(pointGrids[g - lobeGrids]);
        const GridContent content = contentOf(g, lobes, d, weights);
        ReusedGrid& r = reused.local();
        for (std::size_t v = 0; v < V; ++v) {
          r.leaf[v]->setValueOnly(r.offset[v], content.values[v * content.stride]);
        }
        r.grid->setName(content.name);
        r.grid->insertMeta("unit", openvdb::StringMetadata(content.unit));
        r.grid->setSaveFloatAsHalf(content.half);
        return out.serialise(r.grid);
      }) & tbb::make_filter<GridChunk, void>(tbb::filter_mode::serial_in_order, [&](GridChunk chunk) {
        out.append(chunk);
      }));
  out.end(file.temporaryPath());
  file.commit();
}

}  // namespace plenoscene
