// A spectral basis for a store's lobes. The lobes of one voxel or sheet are a matrix
// M (channels C × directional coefficients N, M[c·N + k]); with a basis of R orthonormal
// spectra B (C × R) the store keeps the weights W = Bᵀ M (R × N) and reads M ≈ B W back.
// One basis serves every voxel and sheet of a store (docs/store-format.md);
// store/spectral_basis_fit.h chooses it so that each lobe set's relative residual
// ‖M − B Bᵀ M‖_F / ‖M‖_F stays within a tolerance.
#pragma once

#include <cstddef>
#include <vector>

namespace plenoscene {

struct SpectralBasis {
  std::size_t channels = 0;
  std::size_t rank = 0;
  std::vector<float> spectra;  // [r · channels + c], orthonormal: Σ_c B_rc B_sc = δ_rs

  // W[r·N + k] = Σ_c B_rc M[c·N + k] for the C × N lobes M.
  void project(const float* lobes, std::size_t coefficients, float* weights) const;
  // M[i·N + k] = Σ_r B_r,channels[i] W[r·N + k] for the listed channels, in their order.
  void reconstruct(const float* weights, std::size_t coefficients, const std::vector<std::size_t>& channels,
                   float* lobes) const;
};

// The relative residuals ‖M − B Bᵀ M‖_F / ‖M‖_F of a family of lobe sets (the voxels' or
// the sheets'); lobe sets of norm 0 are exact and counted.
struct SpectralResidual {
  double largest = 0;
  double rms = 0;
  std::size_t items = 0;
};

}  // namespace plenoscene
