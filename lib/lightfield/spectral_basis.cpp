#include "lightfield/spectral_basis.h"

#include <algorithm>

namespace plenoscene {

void SpectralBasis::project(const float* lobes, std::size_t N, float* weights) const {
  thread_local std::vector<double> sum;
  sum.assign(N, 0.0);
  for (std::size_t r = 0; r < rank; ++r) {
    std::fill(sum.begin(), sum.end(), 0.0);
    const float* b = &spectra[r * channels];
    for (std::size_t c = 0; c < channels; ++c) {
      const double bc = b[c];
      const float* m = &lobes[c * N];
      for (std::size_t k = 0; k < N; ++k) sum[k] += bc * m[k];
    }
    for (std::size_t k = 0; k < N; ++k) weights[r * N + k] = static_cast<float>(sum[k]);
  }
}

void SpectralBasis::reconstruct(const float* weights, std::size_t N, const std::vector<std::size_t>& wanted,
                                float* lobes) const {
  thread_local std::vector<double> sum;
  sum.assign(N, 0.0);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (std::size_t r = 0; r < rank; ++r) {
      const double b = spectra[r * channels + wanted[i]];
      const float* w = &weights[r * N];
      for (std::size_t k = 0; k < N; ++k) sum[k] += b * w[k];
    }
    for (std::size_t k = 0; k < N; ++k) lobes[i * N + k] = static_cast<float>(sum[k]);
  }
}

}  // namespace plenoscene
