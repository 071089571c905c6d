// The light field as lobes per voxel: for each active voxel (i, j, k), centred at
// (i, j, k)·voxelSize_m in the local frame, the radiance lobe of every channel toward world
// direction ω (W m-2 sr-1 nm-1), the projected-area lobe A(ω) (m²) and the facet area inside
// the voxel, as coefficients of one lobe basis (lightfield/lobe_basis.h). This is what
// lightfield.vdb holds (docs/store-format.md); store/voxel_lobe_builder.h computes it from
// the facets' outgoing radiance (formula 13).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct VoxelLobes {
  double voxelSize_m = 0;
  std::size_t channels = 0;
  std::size_t coefficients = 0;
  // Voxel (i, j, k) is centred at (i, j, k)·voxelSize_m in the local frame (OpenVDB's convention).
  std::vector<std::array<std::int32_t, 3>> voxels;
  std::vector<float> radiance;     // [voxel · channels · coefficients + channel · coefficients + k], W m-2 sr-1 nm-1
  std::vector<float> area;         // [voxel · coefficients + k], m², the projected-area lobe
  std::vector<float> surfaceArea;  // [voxel], m², facet area inside the voxel

  const float* lobe(std::size_t voxel, std::size_t channel) const {
    return &radiance[(voxel * channels + channel) * coefficients];
  }
  const float* areaLobe(std::size_t voxel) const { return &area[voxel * coefficients]; }
};

}  // namespace plenoscene
