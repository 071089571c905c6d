// The spectral basis of a store's lobes (lightfield/spectral_basis.h), by principal
// components: with every lobe set M_i (C × N) scaled to unit Frobenius norm, the R
// eigenvectors of largest eigenvalue of the Gram matrix G = Σ_i M̂_i M̂_iᵀ (C × C) minimise
// Σ_i ‖M̂_i − B Bᵀ M̂_i‖²_F over all rank-R orthonormal B (Eckart–Young–Mirsky). Scaling
// first makes the basis serve dim voxels as well as bright ones, so the bound below is
// relative for each. G is summed over a sample (at most 512 lobe sets per family, evenly
// spaced), the residuals are measured on all, and the sets that fail join the sample for a
// new fit (up to four rounds). The rank is the smallest for which every lobe set's relative
// residual ‖M − B Bᵀ M‖_F / ‖M‖_F (the RMS error over its channels and coefficients,
// relative to its RMS value) is within the tolerance.
#pragma once

#include "lightfield/spectral_basis.h"
#include "lightfield/surface_sheets.h"
#include "lightfield/voxel_lobes.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace plenoscene {

// `items` lobe sets of `coefficients` values per channel, set i at lobes[i · C · N].
struct LobeSets {
  const float* lobes = nullptr;
  std::size_t items = 0;
  std::size_t coefficients = 0;
};

struct SpectralFit {
  SpectralBasis basis;
  std::vector<SpectralResidual> residual;  // per family, in the order given
};

// Nothing when no rank up to `largestRank` holds every lobe set within `tolerance`.
std::optional<SpectralFit> fitSpectralBasis(const std::vector<LobeSets>& families, std::size_t channels,
                                            double tolerance, std::size_t largestRank);

// The basis a store keeps its lobes in: fitted to the voxel lobes and the sheets' diffuse
// lobes together, used only when it halves their bytes or more (rank at most half the
// channels); otherwise rank 0, one lobe per channel. Residuals: voxels, then sheets.
SpectralFit storeSpectralBasis(const VoxelLobes& lobes, const SurfaceSheets& sheets, double tolerance);

}  // namespace plenoscene
