#include "store/lightfield_file.h"

#include "output/atomic_file.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <sstream>

namespace plenoscene {
namespace {

openvdb::FloatGrid::Ptr newGrid(const std::string& name, const std::string& unit,
                                const openvdb::math::Transform::Ptr& transform, bool halfFloats) {
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.f);
  grid->setName(name);
  grid->setTransform(transform);
  grid->insertMeta("unit", openvdb::StringMetadata(unit));
  grid->setSaveFloatAsHalf(halfFloats);
  return grid;
}

std::string joined(const SpectralGrid& grid, bool fwhm) {
  std::string s;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    // "{}" is the shortest text that reads back to the same double: the round trip is exact.
    s += (c ? "," : "") + fmt::format("{}", fwhm ? grid[c].fwhm_nm : grid[c].centre_nm);
  }
  return s;
}

}  // namespace

void writeLightField(const std::string& path, const VoxelLobes& lobes, const StoreDescription& d) {
  openvdb::initialize();
  const auto transform = openvdb::math::Transform::createLinearTransform(lobes.voxelSize_m);
  const std::size_t N = lobes.coefficients, C = lobes.channels;
  openvdb::GridPtrVec grids;
  openvdb::FloatGrid::Ptr surface = newGrid("surface_area", "m2", transform, false);
  std::vector<openvdb::FloatGrid::Ptr> area, radiance;
  for (std::size_t k = 0; k < N; ++k) area.push_back(newGrid(fmt::format("A_{:03d}", k), "m2", transform, d.halfFloats));
  for (std::size_t c = 0; c < C; ++c) {
    for (std::size_t k = 0; k < N; ++k) {
      radiance.push_back(newGrid(fmt::format("L_{}_{:03d}", d.grid.label(c), k), "W m-2 sr-1 nm-1", transform,
                                 d.halfFloats));
    }
  }
  {
    auto surfaceAccess = surface->getAccessor();
    for (std::size_t v = 0; v < lobes.voxels.size(); ++v) {
      const openvdb::Coord ijk(lobes.voxels[v][0], lobes.voxels[v][1], lobes.voxels[v][2]);
      surfaceAccess.setValue(ijk, lobes.surfaceArea[v]);
    }
  }
  // Every lobe grid has the topology of surface_area: the same active voxels.
  const auto fill = [&](openvdb::FloatGrid& grid, const auto& valueOf) {
    grid.setTree(std::make_shared<openvdb::FloatTree>(surface->tree(), 0.f, openvdb::TopologyCopy()));
    auto access = grid.getAccessor();
    for (std::size_t v = 0; v < lobes.voxels.size(); ++v) {
      access.setValue(openvdb::Coord(lobes.voxels[v][0], lobes.voxels[v][1], lobes.voxels[v][2]), valueOf(v));
    }
  };
  for (std::size_t k = 0; k < N; ++k) fill(*area[k], [&](std::size_t v) { return lobes.areaLobe(v)[k]; });
  for (std::size_t c = 0; c < C; ++c) {
    for (std::size_t k = 0; k < N; ++k) fill(*radiance[c * N + k], [&](std::size_t v) { return lobes.lobe(v, c)[k]; });
  }
  grids.push_back(surface);
  grids.insert(grids.end(), area.begin(), area.end());
  grids.insert(grids.end(), radiance.begin(), radiance.end());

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
  meta.insertMeta("coefficients", openvdb::Int32Metadata(static_cast<int>(N)));
  meta.insertMeta("voxel_size_m", openvdb::DoubleMetadata(lobes.voxelSize_m));
  meta.insertMeta("origin_m", openvdb::Vec3DMetadata(openvdb::Vec3d(d.origin_m.x, d.origin_m.y, d.origin_m.z)));
  meta.insertMeta("crs", openvdb::StringMetadata(d.crs));
  meta.insertMeta("sun_zenith_deg", openvdb::DoubleMetadata(d.sunZenith_deg));
  meta.insertMeta("sun_azimuth_deg", openvdb::DoubleMetadata(d.sunAzimuth_deg));
  meta.insertMeta("atmosphere", openvdb::StringMetadata(d.atmosphere));
  meta.insertMeta("atmosphere_model", openvdb::StringMetadata(d.atmosphereModel.dump()));
  meta.insertMeta("settings", openvdb::StringMetadata(d.settings.dump()));

  AtomicFile file(path);
  openvdb::io::File out(file.temporaryPath());
  // ACTIVE_MASK (OpenVDB's default, which setCompression replaces) writes only the active
  // values of each leaf: without it every leaf's 512 values went to Blosc and the default
  // scene's store was 2 500 bytes per voxel instead of a few hundred.
  out.setCompression(openvdb::io::COMPRESS_ACTIVE_MASK | (openvdb::io::Archive::hasBloscCompression()
                                                              ? openvdb::io::COMPRESS_BLOSC
                                                              : openvdb::io::COMPRESS_ZIP));
  out.write(grids, meta);
  out.close();
  file.commit();
}

}  // namespace plenoscene
