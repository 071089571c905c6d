// The spectral basis of the store's lobes (lightfield/spectral_basis.h,
// store/spectral_basis_fit.h). References: lobe sets built from a known number of spectra
// (their rank is known exactly, and so is the residual of any fewer), and the residual
// recomputed here, directly as ‖M − B Bᵀ M‖_F / ‖M‖_F, against the one the fit reports.
#include "store/spectral_basis_fit.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace plenoscene;

namespace {

constexpr std::size_t kChannels = 40, kCoefficients = 9;

// Smooth, linearly independent spectra over the channels: a slope, a bump and a dip.
double spectrum(std::size_t shape, std::size_t c) {
  const double x = double(c) / (kChannels - 1);
  switch (shape) {
    case 0: return 1 + x;
    case 1: return std::exp(-std::pow((x - 0.3) / 0.1, 2));
    case 2: return std::cos(6 * x);
    default: return x * x * x - 0.5 * x;
  }
}

// Lobe sets of `shapes` spectra with random directional weights, one per item, scaled by
// `scale[i]` ([i · C · N + c · N + k], as the store lays them out).
std::vector<float> lobeSets(std::size_t items, std::size_t shapes, const std::vector<double>& scale,
                            std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(-1, 1);
  std::vector<float> lobes(items * kChannels * kCoefficients, 0.f);
  for (std::size_t i = 0; i < items; ++i) {
    for (std::size_t s = 0; s < shapes; ++s) {
      for (std::size_t k = 0; k < kCoefficients; ++k) {
        const double a = weight(random) * scale[i];
        for (std::size_t c = 0; c < kChannels; ++c)
          lobes[(i * kChannels + c) * kCoefficients + k] += static_cast<float>(a * spectrum(s, c));
      }
    }
  }
  return lobes;
}

// ‖M − B Bᵀ M‖_F / ‖M‖_F of lobe set i, through project and reconstruct.
double directResidual(const SpectralBasis& basis, const std::vector<float>& lobes, std::size_t i) {
  const float* M = &lobes[i * kChannels * kCoefficients];
  std::vector<float> weights(basis.rank * kCoefficients), back(kChannels * kCoefficients);
  basis.project(M, kCoefficients, weights.data());
  std::vector<std::size_t> every(kChannels);
  for (std::size_t c = 0; c < kChannels; ++c) every[c] = c;
  basis.reconstruct(weights.data(), kCoefficients, every, back.data());
  double error = 0, norm = 0;
  for (std::size_t j = 0; j < kChannels * kCoefficients; ++j) {
    error += std::pow(double(M[j]) - back[j], 2);
    norm += double(M[j]) * M[j];
  }
  return std::sqrt(error / norm);
}

}  // namespace

TEST_CASE("spectral basis: lobe sets of three spectra need rank 3, and rank 3 rebuilds them", "[spectral_basis]") {
  const std::size_t items = 300;
  const std::vector<float> lobes = lobeSets(items, 3, std::vector<double>(items, 1.0), 1);
  const auto fit = fitSpectralBasis({{lobes.data(), items, kCoefficients}}, kChannels, 1e-5, kChannels / 2);
  REQUIRE(fit);
  CHECK(fit->basis.rank == 3);
  CHECK(fit->residual.at(0).items == items);
  CHECK(fit->residual.at(0).largest < 1e-5);
  double largest = 0;
  for (std::size_t i = 0; i < items; ++i) largest = std::max(largest, directResidual(fit->basis, lobes, i));
  CHECK(largest < 1e-5);
  // Orthonormal spectra.
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t s = 0; s < 3; ++s) {
      double dot = 0;
      for (std::size_t c = 0; c < kChannels; ++c) dot += double(fit->basis.spectra[r * kChannels + c]) * fit->basis.spectra[s * kChannels + c];
      CHECK(dot == Approx(r == s ? 1.0 : 0.0).margin(1e-6));
    }
  }
  // Fewer spectra than the data has: no rank up to 2 holds 1e-5.
  CHECK_FALSE(fitSpectralBasis({{lobes.data(), items, kCoefficients}}, kChannels, 1e-5, 2));
}

TEST_CASE("spectral basis: the bound is relative to each lobe set, so a dim set with its own spectrum counts",
          "[spectral_basis]") {
  // 200 bright sets of two spectra and one set a million times dimmer of a third: a basis
  // fitted to the summed energy would drop the dim set's spectrum (relative residual 1).
  const std::size_t items = 201;
  std::vector<double> scale(items, 1.0);
  std::vector<float> lobes = lobeSets(items, 2, scale, 2);
  for (std::size_t c = 0; c < kChannels; ++c) {
    for (std::size_t k = 0; k < kCoefficients; ++k)
      lobes[((items - 1) * kChannels + c) * kCoefficients + k] = static_cast<float>(1e-6 * spectrum(3, c) * (k + 1));
  }
  const auto fit = fitSpectralBasis({{lobes.data(), items, kCoefficients}}, kChannels, 1e-4, kChannels / 2);
  REQUIRE(fit);
  CHECK(fit->basis.rank == 3);
  CHECK(directResidual(fit->basis, lobes, items - 1) < 1e-4);
  // The reported residual is the direct one: largest over the sets.
  double largest = 0;
  for (std::size_t i = 0; i < items; ++i) largest = std::max(largest, directResidual(fit->basis, lobes, i));
  CHECK(fit->residual.at(0).largest == Approx(largest).epsilon(0.05).margin(1e-7));
}

TEST_CASE("spectral basis: residuals per family, sets of zero are exact, and channels can be rebuilt alone",
          "[spectral_basis]") {
  const std::size_t items = 50;
  std::vector<float> a = lobeSets(items, 2, std::vector<double>(items, 1.0), 3);
  std::vector<float> b = lobeSets(items, 3, std::vector<double>(items, 2.0), 4);
  std::fill_n(b.begin(), kChannels * kCoefficients, 0.f);  // set 0 of the second family is dark
  const auto fit = fitSpectralBasis({{a.data(), items, kCoefficients}, {b.data(), items, kCoefficients}}, kChannels,
                                    1e-5, kChannels / 2);
  REQUIRE(fit);
  CHECK(fit->basis.rank == 3);
  REQUIRE(fit->residual.size() == 2);
  CHECK(fit->residual[1].items == items);
  // The second family's reported residuals against the direct ones; the dark set is exact.
  double largest = 0;
  for (std::size_t i = 1; i < items; ++i) largest = std::max(largest, directResidual(fit->basis, b, i));
  CHECK(fit->residual[1].largest == Approx(largest).epsilon(0.05).margin(1e-7));
  CHECK(fit->residual[1].largest < 1e-5);
  // Channels 5 and 31 rebuilt alone equal those rows of the full reconstruction.
  std::vector<float> weights(fit->basis.rank * kCoefficients), full(kChannels * kCoefficients), two(2 * kCoefficients);
  fit->basis.project(&a[7 * kChannels * kCoefficients], kCoefficients, weights.data());
  std::vector<std::size_t> every(kChannels);
  for (std::size_t c = 0; c < kChannels; ++c) every[c] = c;
  fit->basis.reconstruct(weights.data(), kCoefficients, every, full.data());
  fit->basis.reconstruct(weights.data(), kCoefficients, {5, 31}, two.data());
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    CHECK(two[k] == full[5 * kCoefficients + k]);
    CHECK(two[kCoefficients + k] == full[31 * kCoefficients + k]);
  }
}

TEST_CASE("spectral basis: a spectrum that the fit's sample misses is found by the check on every set",
          "[spectral_basis]") {
  // 3 000 sets of two spectra, one of which (index 7, between the evenly spaced sample's
  // sets) also carries a third: the first basis lacks it, the check on all sets finds set 7
  // above the tolerance, and the refit with it holds every set at rank 3.
  const std::size_t items = 3000;
  std::vector<float> lobes = lobeSets(items, 2, std::vector<double>(items, 1.0), 5);
  for (std::size_t c = 0; c < kChannels; ++c) {
    for (std::size_t k = 0; k < kCoefficients; ++k) lobes[(7 * kChannels + c) * kCoefficients + k] += static_cast<float>(spectrum(2, c));
  }
  const auto fit = fitSpectralBasis({{lobes.data(), items, kCoefficients}}, kChannels, 1e-4, kChannels / 2);
  REQUIRE(fit);
  CHECK(fit->basis.rank == 3);
  CHECK(directResidual(fit->basis, lobes, 7) < 1e-4);
  CHECK(fit->residual.at(0).largest < 1e-4);
}
