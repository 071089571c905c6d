// The store's surface sheets (lightfield/surface_sheets.h) as two OpenVDB PointDataGrids
// in lightfield.vdb, with the store's voxel transform (docs/store-format.md):
//   sheets              one point per sheet at its centroid; attributes id (int32),
//                       area (m²), normal (unit Vec3f), material (int32), lit_fraction,
//                       diffuse (float, stride channels × coefficients, W m-2 sr-1 nm-1;
//                       with a spectral basis, stride rank × coefficients of basis weights)
//   surface_triangles   one point per mesh triangle at its centroid; attributes v0, v1, v2
//                       (Vec3f corners, local frame, m) and sheet (int32, a sheet's id)
// Stock OpenVDB tools list and open them; Debian's pyopenvdb reads only Float, Bool and
// Vec3S grids, so these need plenoscene's reader.
#pragma once

#include "lightfield/spectral_basis.h"
#include "lightfield/surface_sheets.h"

#include <openvdb/points/PointDataGrid.h>

#include <string>

namespace plenoscene {

inline constexpr const char* kSheetGridName = "sheets";
inline constexpr const char* kTriangleGridName = "surface_triangles";

// The two grids; the diffuse lobes in half floats with `halfFloats`, and as weights of the
// basis spectra (stride rank × coefficients) with a spectral basis of rank > 0.
openvdb::points::PointDataGrid::Ptr sheetGrid(const SurfaceSheets& sheets, double voxelSize_m, bool halfFloats,
                                              const SpectralBasis& spectral);
openvdb::points::PointDataGrid::Ptr triangleGrid(const SurfaceSheets& sheets, double voxelSize_m);

// What the reader keeps of the diffuse lobes: the file's channel count, its spectral basis
// (rank 0: one lobe per channel) and the channels wanted, in increasing order.
struct SheetChannels {
  std::size_t inFile = 0;
  const SpectralBasis* spectral = nullptr;
  std::vector<std::size_t> kept;
};

// Back from them, with `order` and `tolerance` of the file's metadata; the sheets hold the
// kept channels only. InputError naming `path` and the grid for a missing attribute, a
// stride that does not match, ids that are not 0 … sheets − 1 once each, a triangle naming
// no sheet, or a non-finite value.
SurfaceSheets readSheetGrids(const openvdb::points::PointDataGrid& sheets,
                             const openvdb::points::PointDataGrid& triangles, const SheetChannels& channels,
                             int order, double tolerance, const std::string& path);

}  // namespace plenoscene
