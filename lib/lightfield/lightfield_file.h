// lightfield.vdb: the light-field store as one OpenVDB file of standard FloatGrids that
// stock tools (vdb_print, Houdini, Blender) open. docs/store-format.md describes it:
//   surface_area             m², facet area in each active voxel (the topology)
//   A_<k>                    m², coefficient k of the projected-area lobe
//   L_<label>_<k>            W m-2 sr-1 nm-1, coefficient k of the radiance lobe of channel <label>
//   L_b<r>_<k>               instead, with a spectral basis of rank R: coefficient k of the
//                            weight of basis spectrum r (L_<label>_k = Σ_r B_r,label L_b<r>_k)
// and file metadata: plenoscene_format_version, units, wavelengths, basis and order,
// voxel size, the geo-referencing origin, sun, atmosphere and the producing settings.
#pragma once

#include "core/direction.h"
#include "core/spectral_grid.h"
#include "lightfield/spectral_basis.h"
#include "lightfield/surface_sheets.h"
#include "lightfield/voxel_lobes.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace plenoscene {

// 2: adds `atmosphere_model`, what rebuilds the scene's sun and atmosphere (a query needs it).
// 3: adds the surface inside the voxels (grids `sheets`, `surface_triangles`, metadata
//    `materials_model`, `sun_beam_irradiance`, `sheet_order`, `sheet_tolerance`).
// 4: adds the spectral basis (metadata `spectral_rank`, `spectral_basis`,
//    `spectral_tolerance`, `spectral_error_*`); with rank R > 0 the radiance grids are
//    L_b<r>_<k> and the sheets' diffuse attribute holds R × coefficients basis weights.
inline constexpr int kStoreFormatVersion = 4;

struct StoreDescription {
  SpectralGrid grid;
  std::string basis;
  int order = 0;
  Vec3d origin_m;
  std::string crs;
  double sunZenith_deg = 0;
  double sunAzimuth_deg = 0;
  std::string atmosphere;
  // {"sun": …, "atmosphere": …, "files": {name: text}}: the scene's objects with the files
  // they name carried along (atmosphere/embedded_atmosphere.h); null in format-1 stores.
  nlohmann::json atmosphereModel;
  nlohmann::json settings;  // what produced it (scene file, accuracy settings), as JSON text in the file
  bool halfFloats = false;
  // Format 3 on: {"materials": …, "files": …} (reflectance/embedded_materials.h), and the
  // sun's τd·E0 per channel (W m-2 nm-1 normal to the beam) the sheets' sun term scales.
  nlohmann::json materialsModel;
  std::vector<double> sunBeam;
  // Format 4 on, many channels: the spectral basis every radiance lobe is kept in (rank 0:
  // one lobe per channel), the tolerance it was chosen for, and its residuals on the voxel
  // lobes and on the sheets' diffuse lobes.
  SpectralBasis spectral;
  double spectralTolerance = 0;
  SpectralResidual spectralErrorVoxels, spectralErrorSheets;
};

// Writes through a temporary file renamed when complete. `sheets` may be null (a store of
// voxel lobes alone, as format 2 held). With description.spectral.rank > 0 the voxel
// lobes and the sheets' diffuse lobes are written as weights of its basis spectra.
void writeLightField(const std::string& path, const VoxelLobes& lobes, const StoreDescription& description,
                     const SurfaceSheets* sheets = nullptr);

// The version of OpenVDB the store is written and read with, e.g. "10.0.1".
const char* openvdbVersion();

}  // namespace plenoscene
