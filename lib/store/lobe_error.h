// How well a voxel's lobes reproduce the radiance they were fitted to: at check
// directions away from the fitting samples (a golden-spiral set), the lobe against a
// direct evaluation of formula (13) on the voxel's facets.
#pragma once

#include "store/voxel_lobe_builder.h"

namespace plenoscene {

struct LobeError {
  double rms = 0;      // RMS of (lobe − direct) / (largest direct value of the voxel and channel)
  double largest = 0;  // the largest such relative error
  std::size_t voxelsChecked = 0;
  std::size_t samples = 0;
};

// Checks every `stride`-th voxel at `checkDirections` golden-spiral directions where the
// voxel can be seen.
LobeError measureLobeError(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                           const VoxelLobes& lobes, std::size_t stride, std::size_t checkDirections);

// N directions of the golden spiral on the sphere (Swinbank & Purser 2006): nearly uniform.
std::vector<Vec3d> goldenSpiralDirections(std::size_t n);

}  // namespace plenoscene
