#include "store/spherical_harmonics_basis.h"

#include "core/error.h"
#include "core/units.h"
#include "store/healpix_basis.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

// The smallest N_side (a power of two) whose 12·N_side² pixels are at least four
// samples per coefficient.
int samplingNside(std::size_t coefficients) {
  int nside = 1;
  while (12u * nside * nside < 4 * coefficients) nside *= 2;
  return nside;
}

// Solves the symmetric positive-definite system A x = b in place (Cholesky, A row-major n × n).
void solveCholesky(std::vector<double>& A, std::vector<double>& b, std::size_t n) {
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
  for (std::size_t i = 0; i < n; ++i) {  // L y = b
    for (std::size_t k = 0; k < i; ++k) b[i] -= A[i * n + k] * b[k];
    b[i] /= A[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {  // Lᵀ x = y
    for (std::size_t k = i + 1; k < n; ++k) b[i] -= A[k * n + i] * b[k];
    b[i] /= A[i * n + i];
  }
}

}  // namespace

SphericalHarmonicsBasis::SphericalHarmonicsBasis(int degree) : degree_(degree) {
  if (degree < 0 || degree > 16) {
    throw InputError("spherical-harmonic lobes need a degree in [0, 16], got " + std::to_string(degree));
  }
  directions_ = HealpixBasis::pixelCentres(samplingNside(size()));
  basisAtSamples_.resize(directions_.size() * size());
  for (std::size_t j = 0; j < directions_.size(); ++j) evaluateBasis(directions_[j], &basisAtSamples_[j * size()]);
}

// Associated Legendre functions by the standard recurrences (Press et al., Numerical
// Recipes §6.7), normalised so that Y_ℓm are orthonormal real harmonics.
void SphericalHarmonicsBasis::evaluateBasis(const Vec3d& d, double* y) const {
  const double x = std::clamp(d.z, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  const double phi = std::atan2(d.y, d.x);
  const int L = degree_;
  std::vector<double> P((L + 1) * (L + 1), 0.0);  // P[ℓ(ℓ+1)/... ] stored as [ℓ * (L+1) + m]
  const auto p = [&](int l, int m) -> double& { return P[l * (L + 1) + m]; };
  p(0, 0) = 1;
  for (int m = 1; m <= L; ++m) p(m, m) = -(2 * m - 1) * s * p(m - 1, m - 1);
  for (int m = 0; m < L; ++m) p(m + 1, m) = x * (2 * m + 1) * p(m, m);
  for (int m = 0; m <= L; ++m) {
    for (int l = m + 2; l <= L; ++l) p(l, m) = ((2 * l - 1) * x * p(l - 1, m) - (l + m - 1) * p(l - 2, m)) / (l - m);
  }
  for (int l = 0; l <= L; ++l) {
    for (int m = 0; m <= l; ++m) {
      double ratio = 1;  // (ℓ − m)! / (ℓ + m)!
      for (int k = l - m + 1; k <= l + m; ++k) ratio /= k;
      const double K = std::sqrt((2 * l + 1) / (4 * kPi) * ratio);
      if (m == 0) {
        y[l * (l + 1)] = K * p(l, 0);
      } else {
        y[l * (l + 1) + m] = std::sqrt(2.0) * K * std::cos(m * phi) * p(l, m);
        y[l * (l + 1) - m] = std::sqrt(2.0) * K * std::sin(m * phi) * p(l, m);
      }
    }
  }
}

void SphericalHarmonicsBasis::fit(const float* values, const float* weights, float* coefficients) const {
  const std::size_t n = size();
  std::vector<double> A(n * n, 0.0), b(n, 0.0);
  std::size_t used = 0;
  for (std::size_t j = 0; j < directions_.size(); ++j) {
    if (!(weights[j] > 0)) continue;
    ++used;
    const double* y = &basisAtSamples_[j * n];
    for (std::size_t r = 0; r < n; ++r) {
      b[r] += y[r] * values[j];
      for (std::size_t c = 0; c <= r; ++c) A[r * n + c] += y[r] * y[c];
    }
  }
  if (used == 0) {
    std::fill_n(coefficients, n, 0.f);
    return;
  }
  // Ridge: 1e-3 of the mean diagonal on every ℓ ≥ 1 coefficient keeps directions no sample
  // constrains near zero. Y00 is left free, so a lobe constant over the visible directions
  // (a Lambertian voxel) is fitted exactly: a ridge on it too pulls the fit toward the
  // smaller-norm "constant above the horizon, zero below" and biased such lobes by up to 5 %.
  double trace = 0;
  for (std::size_t r = 0; r < n; ++r) trace += A[r * n + r];
  for (std::size_t r = 0; r < n; ++r) {
    if (r > 0) A[r * n + r] += 1e-3 * trace / n;
    for (std::size_t c = r + 1; c < n; ++c) A[r * n + c] = A[c * n + r];
  }
  solveCholesky(A, b, n);
  for (std::size_t r = 0; r < n; ++r) coefficients[r] = static_cast<float>(b[r]);
}

double SphericalHarmonicsBasis::evaluate(const float* coefficients, const float*, const Vec3d& d) const {
  std::vector<double> y(size());
  evaluateBasis(d, y.data());
  double sum = 0;
  for (std::size_t k = 0; k < y.size(); ++k) sum += coefficients[k] * y[k];
  return sum;
}

std::unique_ptr<LobeBasis> makeLobeBasis(const std::string& name, int order) {
  if (name == "sh") return std::make_unique<SphericalHarmonicsBasis>(order);
  if (name == "healpix") return std::make_unique<HealpixBasis>(order);
  throw InputError("unknown lobe basis '" + name + "': expected \"sh\" or \"healpix\"");
}

}  // namespace plenoscene

namespace plenoscene {
namespace {

// K_ℓm·(√2 for m > 0) for every ℓ, m ≤ 16, computed once.
const std::vector<double>& harmonicNorms() {
  static const std::vector<double> norms = [] {
    std::vector<double> n(17 * 17, 0.0);
    for (int l = 0; l <= 16; ++l) {
      for (int m = 0; m <= l; ++m) {
        double ratio = 1;  // (ℓ − m)! / (ℓ + m)!
        for (int k = l - m + 1; k <= l + m; ++k) ratio /= k;
        n[l * 17 + m] = std::sqrt((2 * l + 1) / (4 * kPi) * ratio) * (m > 0 ? std::sqrt(2.0) : 1.0);
      }
    }
    return n;
  }();
  return norms;
}

}  // namespace

// The same harmonics as evaluateBasis, without allocation: cos mφ and sin mφ by the
// angle-addition recurrence from cos φ = x/s, sin φ = y/s (φ = 0 at the poles, as atan2).
void SphericalHarmonicsBasis::formToward(const Vec3d& d, LobeForm& form) const {
  const int L = degree_;
  const std::vector<double>& norm = harmonicNorms();
  const double x = std::clamp(d.z, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  const double cosPhi = s > 0 ? d.x / s : 1.0, sinPhi = s > 0 ? d.y / s : 0.0;
  double P[17 * 17];
  const auto p = [&](int l, int m) -> double& { return P[l * 17 + m]; };
  p(0, 0) = 1;
  for (int m = 1; m <= L; ++m) p(m, m) = -(2 * m - 1) * s * p(m - 1, m - 1);
  for (int m = 0; m < L; ++m) p(m + 1, m) = x * (2 * m + 1) * p(m, m);
  for (int m = 0; m <= L; ++m) {
    for (int l = m + 2; l <= L; ++l) p(l, m) = ((2 * l - 1) * x * p(l - 1, m) - (l + m - 1) * p(l - 2, m)) / (l - m);
  }
  form.index.resize(size());
  form.weight.resize(size());
  double cosM = 1, sinM = 0;
  for (int m = 0; m <= L; ++m) {
    for (int l = m; l <= L; ++l) {
      const double base = norm[l * 17 + m] * p(l, m);
      if (m == 0) {
        form.weight[l * (l + 1)] = base;
      } else {
        form.weight[l * (l + 1) + m] = base * cosM;
        form.weight[l * (l + 1) - m] = base * sinM;
      }
    }
    const double nextCos = cosM * cosPhi - sinM * sinPhi;
    sinM = sinM * cosPhi + cosM * sinPhi;
    cosM = nextCos;
  }
  for (std::size_t k = 0; k < size(); ++k) form.index[k] = static_cast<std::uint32_t>(k);
}

}  // namespace plenoscene
