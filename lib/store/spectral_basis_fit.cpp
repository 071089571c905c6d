#include "store/spectral_basis_fit.h"

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

using Matrix = Eigen::MatrixXd;
using FloatLobes = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

FloatLobes lobesOf(const LobeSets& sets, std::size_t channels, std::size_t i) {
  const auto C = static_cast<Eigen::Index>(channels), N = static_cast<Eigen::Index>(sets.coefficients);
  return FloatLobes(sets.lobes + i * channels * sets.coefficients, C, N);
}

// Lobe sets per family that the Gram matrix is built from, evenly spaced through the
// family: the basis comes from a sample, its residual is then measured on every lobe set.
constexpr std::size_t kGramSample = 512;

// Each listed lobe set's relative residual ‖M − Bᵀ B M‖_F / ‖M‖_F under the rows of B,
// computed directly (not as 1 − ‖B M‖²/‖M‖², which loses the small residuals to rounding);
// 0 for a lobe set of norm 0.
std::vector<double> relativeResidual(const Matrix& B, const LobeSets& sets, std::size_t channels,
                                     const std::vector<std::size_t>& items) {
  std::vector<double> residual(items.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, items.size(), 64), [&](const auto& range) {
    Matrix M;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      M = lobesOf(sets, channels, items[i]).cast<double>();
      const double norm = M.norm();
      if (norm > 0) residual[i] = (M - B.transpose() * (B * M)).norm() / norm;
    }
  });
  return residual;
}

// Every `stride`-th lobe set of a family.
std::vector<std::size_t> everyNth(std::size_t items, std::size_t stride) {
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < items; i += stride) chosen.push_back(i);
  return chosen;
}

std::size_t sampleStride(std::size_t items) { return std::max<std::size_t>(1, (items + kGramSample - 1) / kGramSample); }

// G = Σ_i M_i M_iᵀ / ‖M_i‖²_F over the sampled lobe sets of every family, packed side by
// side in blocks so that each update is one symmetric rank-k product.
Matrix scaledGram(const std::vector<LobeSets>& families, const std::vector<std::vector<std::size_t>>& sample,
                  std::size_t channels) {
  const auto C = static_cast<Eigen::Index>(channels);
  tbb::enumerable_thread_specific<Matrix> partial([&] { return Matrix::Zero(C, C); });
  for (std::size_t f = 0; f < families.size(); ++f) {
    const LobeSets& sets = families[f];
    const std::vector<std::size_t>& items = sample[f];
    const std::size_t block = std::max<std::size_t>(1, 512 / std::max<std::size_t>(1, sets.coefficients));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, items.size(), block), [&](const auto& range) {
      const auto N = static_cast<Eigen::Index>(sets.coefficients);
      Matrix packed(C, N * static_cast<Eigen::Index>(range.size()));
      Eigen::Index used = 0;
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const Matrix M = lobesOf(sets, channels, items[i]).cast<double>();
        const double norm = M.norm();
        if (!(norm > 0)) continue;
        packed.middleCols(used, N) = M / norm;
        used += N;
      }
      partial.local().selfadjointView<Eigen::Lower>().rankUpdate(packed.leftCols(used));
    });
  }
  Matrix G = Matrix::Zero(C, C);
  for (const Matrix& p : partial) G += p;
  return G.selfadjointView<Eigen::Lower>();
}

// The eigenvectors of G as rows, by decreasing eigenvalue (the solver sorts them increasing).
Matrix principalSpectra(const Matrix& G) {
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(G);
  return eigen.eigenvectors().rowwise().reverse().transpose();
}

SpectralResidual residualOf(const std::vector<double>& residual) {
  SpectralResidual r;
  r.items = residual.size();
  double sum2 = 0;
  for (double e : residual) {
    r.largest = std::max(r.largest, e);
    sum2 += e * e;
  }
  r.rms = residual.empty() ? 0 : std::sqrt(sum2 / double(residual.size()));
  return r;
}

SpectralBasis basisOf(const Matrix& spectra, std::size_t rank, std::size_t channels) {
  SpectralBasis b;
  b.channels = channels;
  b.rank = rank;
  for (std::size_t r = 0; r < rank; ++r) {
    for (std::size_t c = 0; c < channels; ++c) b.spectra.push_back(static_cast<float>(spectra(r, c)));
  }
  return b;
}

}  // namespace

// Rounds: the basis from the sample, the smallest rank that holds every sampled lobe set,
// then the check on every lobe set; the sets that fail it join the sample (a material or
// light seen in few voxels) and the basis is fitted again. The last round raises the rank
// until every set holds.
std::optional<SpectralFit> fitSpectralBasis(const std::vector<LobeSets>& families, std::size_t channels,
                                            double tolerance, std::size_t largestRank) {
  constexpr int kRounds = 4;
  if (channels == 0 || largestRank == 0) return std::nullopt;
  const std::size_t last = std::min(largestRank, channels);
  std::vector<std::vector<std::size_t>> sample;
  for (const LobeSets& sets : families) sample.push_back(everyNth(sets.items, sampleStride(sets.items)));
  // Residuals of the listed lobe sets under the first `rank` spectra as the store keeps them
  // (single precision); per family, and whether all are within the tolerance.
  const auto check = [&](const Matrix& spectra, std::size_t rank, const std::vector<std::vector<std::size_t>>& items,
                         std::vector<std::vector<double>>& residual) {
    const Matrix B = spectra.topRows(static_cast<Eigen::Index>(rank)).cast<float>().cast<double>();
    bool within = true;
    for (std::size_t f = 0; f < families.size(); ++f) {
      residual[f] = relativeResidual(B, families[f], channels, items[f]);
      for (double e : residual[f]) within = within && e <= tolerance;
    }
    return within;
  };
  std::vector<std::vector<std::size_t>> every;
  for (const LobeSets& sets : families) every.push_back(everyNth(sets.items, 1));
  std::vector<std::vector<double>> residual(families.size());
  for (int round = 0; round < kRounds; ++round) {
    const Matrix spectra = principalSpectra(scaledGram(families, sample, channels));
    std::size_t rank = 1;
    while (rank < last && !check(spectra, rank, sample, residual)) ++rank;
    for (; rank <= last; ++rank) {
      if (check(spectra, rank, every, residual)) {
        SpectralFit fit{basisOf(spectra, rank, channels), {}};
        for (const auto& r : residual) fit.residual.push_back(residualOf(r));
        return fit;
      }
      if (round + 1 < kRounds) break;  // refit with the failing sets before raising the rank
    }
    if (rank > last) return std::nullopt;
    for (std::size_t f = 0; f < families.size(); ++f) {
      for (std::size_t i = 0; i < residual[f].size() && sample[f].size() < 4 * kGramSample; ++i) {
        if (residual[f][i] > tolerance) sample[f].push_back(i);
      }
    }
  }
  return std::nullopt;
}

SpectralFit storeSpectralBasis(const VoxelLobes& lobes, const SurfaceSheets& sheets, double tolerance) {
  const std::size_t C = lobes.channels;
  SpectralFit none;
  none.basis.channels = C;
  none.residual.resize(2);
  if (!(tolerance > 0) || C < 2) return none;
  const std::vector<LobeSets> families{{lobes.radiance.data(), lobes.voxels.size(), lobes.coefficients},
                                       {sheets.diffuse.data(), sheets.size(), sheets.coefficients}};
  std::optional<SpectralFit> fit = fitSpectralBasis(families, C, tolerance, C / 2);
  return fit ? *fit : none;
}

}  // namespace plenoscene
