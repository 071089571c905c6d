// The light field as lobes per voxel, built from the facets: the scene's facets are binned
// into voxels of a chosen size, and each voxel's outgoing radiance toward world direction
// ω is the projected-area-weighted mean of its facets' (formula 13),
//   L_vox(ω, λ) = Σ a_i max(0, n_i·ω) Lo_i(ω, λ) / Σ a_i max(0, n_i·ω),
// which is what a sensor pixel covering the voxel sees. The projected area
// A(ω) = Σ a_i max(0, n_i·ω) is kept as a lobe too, so that a pixel covering several
// voxels can weight them. a_i is the part of facet i's area inside the voxel.
#pragma once

#include "core/work_range.h"
#include "lightfield/lobe_basis.h"
#include "lightfield/voxel_lobes.h"
#include "radiance/outgoing_radiance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace plenoscene {

// A voxel size from the facets: twice the median facet edge (√(2·area) of a right
// triangle), to three significant digits.
double defaultVoxelSize(const FacetTable& facets);

// Binning, then the lobes of every voxel.
VoxelLobes buildVoxelLobes(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                           double voxelSize_m);

// L_vox and A toward `directions` for one voxel by direct evaluation of formula (13) on its
// facets — the reference the lobes are fitted to and checked against.
struct VoxelSamples {
  std::vector<float> radiance;  // [direction · channels + channel]
  std::vector<float> area;      // [direction]
};

struct VoxelMembers {
  std::vector<std::array<std::int32_t, 3>> voxels;
  std::vector<std::uint64_t> start;  // voxels + 1 entries into facet / weight
  std::vector<std::uint32_t> facet;
  std::vector<float> areaInVoxel;  // m²
};

VoxelMembers binFacets(const Scene& scene, double voxelSize_m);

// Lobes of zero for the voxels of `members`.
VoxelLobes emptyVoxelLobes(const VoxelMembers& members, std::size_t channels, const LobeBasis& basis,
                           double voxelSize_m);

// The lobes of the voxels of `voxels` (indices into members.voxels), fitted into `lobes`.
void fitVoxelLobes(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                   const VoxelMembers& members, WorkRange voxels, VoxelLobes& lobes);

VoxelSamples sampleVoxel(const Scene& scene, const OutgoingRadiance& radiance, const VoxelMembers& members,
                         std::size_t voxel, const std::vector<Vec3d>& directions);

}  // namespace plenoscene
