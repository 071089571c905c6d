#include "lightfield/spherical_harmonics_basis.h"

#include "core/error.h"
#include "core/units.h"
#include "lightfield/healpix_basis.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace plenoscene {
namespace {

// The smallest N_side (a power of two) whose 12·N_side² pixels are at least four
// samples per coefficient.
int samplingNside(std::size_t coefficients) {
  int nside = 1;
  while (12u * nside * nside < 4 * coefficients) nside *= 2;
  return nside;
}

// Factors the symmetric positive-definite A = L Lᵀ in place (Cholesky; A row-major n × n,
// L left in its lower triangle).
void factorCholesky(std::vector<double>& A, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    d = std::sqrt(std::max(d, 1e-300));
    A[j * n + j] = d;
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = A[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = s / d;
    }
  }
}

// Solves L Lᵀ X = B in place for every column of B (row-major n × columns), L from
// factorCholesky; the columns are innermost, so that they go through the substitutions
// side by side.
void solveFactored(const std::vector<double>& L, double* B, std::size_t n, std::size_t columns) {
  for (std::size_t i = 0; i < n; ++i) {  // L Y = B
    double* b_i = &B[i * columns];
    for (std::size_t k = 0; k < i; ++k) {
      const double l = L[i * n + k];
      const double* b_k = &B[k * columns];
      for (std::size_t c = 0; c < columns; ++c) b_i[c] -= l * b_k[c];
    }
    for (std::size_t c = 0; c < columns; ++c) b_i[c] /= L[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {  // Lᵀ X = Y
    double* b_i = &B[i * columns];
    for (std::size_t k = i + 1; k < n; ++k) {
      const double l = L[k * n + i];
      const double* b_k = &B[k * columns];
      for (std::size_t c = 0; c < columns; ++c) b_i[c] -= l * b_k[c];
    }
    for (std::size_t c = 0; c < columns; ++c) b_i[c] /= L[i * n + i];
  }
}

// The least-squares fit over one set of used samples: the normal equations
// (Yᵀ Y + ridge) x_c = Yᵀ v_c, factored, and the projection P = (Yᵀ Y + ridge)⁻¹ Yᵀ that
// gives x_c = P v_c. Both depend only on which samples a voxel is seen from, and every
// voxel of a flat ground is seen from the same ones. A few recent sets are kept per thread
// (the projected-area lobe, which uses every sample, alternates with the radiance lobes).
struct LeastSquares {
  int degree = -1;
  std::vector<std::uint64_t> usedBits;
  std::vector<std::uint32_t> used;
  std::vector<double> factor;   // Cholesky factor of the normal equations
  std::vector<float> columns;   // [i · n + r]: P's column for sample used[i]; empty until formed
};
constexpr std::size_t kKeptFits = 4;

constexpr int kHighestDegree = 16;
constexpr std::size_t kMostCoefficients = (kHighestDegree + 1) * (kHighestDegree + 1);

// K_ℓm·(√2 for m > 0) for every ℓ, m ≤ kHighestDegree, computed once: the factors that make
// the real harmonics orthonormal.
const std::vector<double>& harmonicNorms() {
  static const std::vector<double> norms = [] {
    std::vector<double> n(kMostCoefficients, 0.0);
    for (int l = 0; l <= kHighestDegree; ++l) {
      for (int m = 0; m <= l; ++m) {
        double ratio = 1;  // (ℓ − m)! / (ℓ + m)!
        for (int k = l - m + 1; k <= l + m; ++k) ratio /= k;
        n[l * (kHighestDegree + 1) + m] = std::sqrt((2 * l + 1) / (4 * kPi) * ratio) * (m > 0 ? std::sqrt(2.0) : 1.0);
      }
    }
    return n;
  }();
  return norms;
}

}  // namespace

SphericalHarmonicsBasis::SphericalHarmonicsBasis(int degree) : degree_(degree) {
  if (degree < 0 || degree > kHighestDegree) {
    throw InputError("spherical-harmonic lobes need a degree in [0, " + std::to_string(kHighestDegree) + "], got " +
                     std::to_string(degree));
  }
  directions_ = HealpixBasis::pixelCentres(samplingNside(size()));
  basisAtSamples_.resize(directions_.size() * size());
  for (std::size_t j = 0; j < directions_.size(); ++j) evaluateBasis(directions_[j], &basisAtSamples_[j * size()]);
}

// Associated Legendre functions by the standard recurrences (Press et al., Numerical
// Recipes §6.7), normalised so that Y_ℓm are orthonormal real harmonics; cos mφ and sin mφ
// by the angle-addition recurrence from cos φ = x/s, sin φ = y/s (φ = 0 at the poles, as
// atan2 gives). No allocation: the store's queries evaluate it per ray (formToward).
void SphericalHarmonicsBasis::evaluateBasis(const Vec3d& d, double* y) const {
  constexpr int stride = kHighestDegree + 1;
  const int L = degree_;
  const std::vector<double>& norm = harmonicNorms();
  const double x = std::clamp(d.z, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  const double cosPhi = s > 0 ? d.x / s : 1.0, sinPhi = s > 0 ? d.y / s : 0.0;
  double P[kMostCoefficients];  // P_ℓm at [ℓ · stride + m]
  const auto p = [&](int l, int m) -> double& { return P[l * stride + m]; };
  p(0, 0) = 1;
  for (int m = 1; m <= L; ++m) p(m, m) = -(2 * m - 1) * s * p(m - 1, m - 1);
  for (int m = 0; m < L; ++m) p(m + 1, m) = x * (2 * m + 1) * p(m, m);
  for (int m = 0; m <= L; ++m) {
    for (int l = m + 2; l <= L; ++l) p(l, m) = ((2 * l - 1) * x * p(l - 1, m) - (l + m - 1) * p(l - 2, m)) / (l - m);
  }
  double cosM = 1, sinM = 0;
  for (int m = 0; m <= L; ++m) {
    for (int l = m; l <= L; ++l) {
      const double base = norm[l * stride + m] * p(l, m);
      if (m == 0) {
        y[l * (l + 1)] = base;
      } else {
        y[l * (l + 1) + m] = base * cosM;
        y[l * (l + 1) - m] = base * sinM;
      }
    }
    const double nextCos = cosM * cosPhi - sinM * sinPhi;
    sinM = sinM * cosPhi + cosM * sinPhi;
    cosM = nextCos;
  }
}

// Least squares over the used samples for every channel at once: X = P V as one product,
// or, for a set of samples not met before, Yᵀ V and the substitutions with all channels side
// by side. P costs n²·U to form (U samples used) and saves n²·channels per use, so it is
// formed when a set is met again, or at once when the channels outnumber the samples.
void SphericalHarmonicsBasis::fit(const float* values, std::size_t channels, const float* weights,
                                  float* coefficients) const {
  const std::size_t n = size(), S = directions_.size();
  std::vector<std::uint64_t> usedBits((S + 63) / 64, 0);
  for (std::size_t j = 0; j < S; ++j) {
    if (weights[j] > 0) usedBits[j / 64] |= std::uint64_t{1} << (j % 64);
  }
  thread_local std::vector<LeastSquares> kept;  // most recently used first
  auto found = std::find_if(kept.begin(), kept.end(),
                            [&](const LeastSquares& f) { return f.degree == degree_ && f.usedBits == usedBits; });
  const bool metBefore = found != kept.end();
  if (!metBefore) {
    if (kept.size() == kKeptFits) kept.pop_back();
    LeastSquares f{degree_, usedBits, {}, {}, {}};
    for (std::size_t j = 0; j < S; ++j) {
      if (weights[j] > 0) f.used.push_back(static_cast<std::uint32_t>(j));
    }
    f.factor = normalEquations(f.used);
    kept.insert(kept.begin(), std::move(f));
  } else if (found != kept.begin()) {
    std::rotate(kept.begin(), found, found + 1);
  }
  LeastSquares& f = kept.front();
  const std::size_t U = f.used.size();
  if (U == 0) {
    std::fill_n(coefficients, channels * n, 0.f);
    return;
  }
  if (f.columns.empty() && (metBefore || channels >= U)) f.columns = projectionColumns(f.factor, f.used);
  if (!f.columns.empty()) {
    // X = P V as one matrix product (Eigen): P is n × U, the used samples' values U × channels.
    thread_local std::vector<float> picked;  // [i · channels + c]: the values of sample used[i]
    picked.resize(U * channels);
    for (std::size_t i = 0; i < U; ++i) std::copy_n(&values[f.used[i] * channels], channels, &picked[i * channels]);
    const Eigen::Map<const Eigen::MatrixXf> P(f.columns.data(), Eigen::Index(n), Eigen::Index(U));
    const Eigen::Map<const Eigen::MatrixXf> V(picked.data(), Eigen::Index(channels), Eigen::Index(U));
    Eigen::Map<Eigen::MatrixXf> X(coefficients, Eigen::Index(n), Eigen::Index(channels));  // [c · n + r]
    X.noalias() = P * V.transpose();
    return;
  }
  std::vector<double> B(n * channels, 0.0);  // Yᵀ V, [r · channels + c]
  for (std::uint32_t j : f.used) {
    const double* y = &basisAtSamples_[j * n];
    const float* v = &values[j * channels];
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < channels; ++c) B[r * channels + c] += y[r] * v[c];
    }
  }
  solveFactored(f.factor, B.data(), n, channels);
  for (std::size_t c = 0; c < channels; ++c) {
    for (std::size_t r = 0; r < n; ++r) coefficients[c * n + r] = static_cast<float>(B[r * channels + c]);
  }
}

// Yᵀ Y over the used samples, with the ridge, factored.
std::vector<double> SphericalHarmonicsBasis::normalEquations(const std::vector<std::uint32_t>& used) const {
  const std::size_t n = size();
  std::vector<double> A(n * n, 0.0);
  for (std::uint32_t j : used) {
    const double* y = &basisAtSamples_[j * n];
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c <= r; ++c) A[r * n + c] += y[r] * y[c];
    }
  }
  // Ridge: 1e-3 of the mean diagonal on every ℓ ≥ 1 coefficient keeps directions no sample
  // constrains near zero. Y00 is left free, so a lobe constant over the visible directions
  // (a Lambertian voxel) is fitted exactly: a ridge on it too pulls the fit toward the
  // smaller-norm "constant above the horizon, zero below" and biased such lobes by up to 5 %.
  double trace = 0;
  for (std::size_t r = 0; r < n; ++r) trace += A[r * n + r];
  for (std::size_t r = 1; r < n; ++r) A[r * n + r] += 1e-3 * trace / n;
  factorCholesky(A, n);
  return A;
}

// P = (Yᵀ Y + ridge)⁻¹ Yᵀ over the used samples, one column per sample.
std::vector<float> SphericalHarmonicsBasis::projectionColumns(const std::vector<double>& factor,
                                                               const std::vector<std::uint32_t>& used) const {
  const std::size_t n = size(), U = used.size();
  std::vector<double> Yt(n * U);  // Yᵀ, [r · U + i], solved in place into P
  for (std::size_t i = 0; i < U; ++i) {
    for (std::size_t r = 0; r < n; ++r) Yt[r * U + i] = basisAtSamples_[used[i] * n + r];
  }
  solveFactored(factor, Yt.data(), n, U);
  std::vector<float> columns(U * n);
  for (std::size_t i = 0; i < U; ++i) {
    for (std::size_t r = 0; r < n; ++r) columns[i * n + r] = static_cast<float>(Yt[r * U + i]);
  }
  return columns;
}

void SphericalHarmonicsBasis::evaluate(const float* coefficients, std::size_t channels, const float*, const Vec3d& d,
                                       double* out) const {
  const std::size_t n = size();
  double y[kMostCoefficients];
  evaluateBasis(d, y);
  for (std::size_t c = 0; c < channels; ++c) {
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) sum += coefficients[c * n + k] * y[k];
    out[c] = sum;
  }
}

void SphericalHarmonicsBasis::formToward(const Vec3d& d, LobeForm& form) const {
  form.index.resize(size());
  form.weight.resize(size());
  evaluateBasis(d, form.weight.data());
  for (std::size_t k = 0; k < size(); ++k) form.index[k] = static_cast<std::uint32_t>(k);
}

}  // namespace plenoscene
