#include "lightfield/healpix_basis.h"

#include "core/error.h"

#include <healpix_base.h>
#include <pointing.h>

namespace plenoscene {

struct HealpixBasis::Impl {
  Healpix_Base base;
};

std::vector<Vec3d> HealpixBasis::pixelCentres(int nside) {
  const Healpix_Base base(nside, RING, SET_NSIDE);
  std::vector<Vec3d> centres;
  for (int p = 0; p < base.Npix(); ++p) {
    const vec3 v = base.pix2vec(p);
    centres.emplace_back(v.x, v.y, v.z);
  }
  return centres;
}

HealpixBasis::HealpixBasis(int nside) : nside_(nside), impl_(std::make_unique<Impl>()) {
  if (nside < 1 || Healpix_Base::nside2order(nside) < 0 || nside > 64) {
    throw InputError("healpix lobes need N_side a power of two in [1, 64], got " + std::to_string(nside));
  }
  impl_->base.SetNside(nside, RING);
  directions_ = pixelCentres(nside);
}

HealpixBasis::~HealpixBasis() = default;

void HealpixBasis::fit(const float* values, std::size_t channels, const float* weights, float* coefficients) const {
  const std::size_t n = directions_.size();
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t c = 0; c < channels; ++c)
      coefficients[c * n + p] = weights[p] > 0 ? values[p * channels + c] : 0.f;
  }
}

void HealpixBasis::evaluate(const float* coefficients, std::size_t channels, const float* areaCoefficients,
                            const Vec3d& d, double* out) const {
  fix_arr<int, 4> pixel;
  fix_arr<double, 4> weight;
  impl_->base.get_interpol(pointing(vec3(d.x, d.y, d.z)), pixel, weight);
  double total = 0;
  for (int k = 0; k < 4; ++k) {
    weight[k] *= areaCoefficients ? areaCoefficients[pixel[k]] : 1.0f;
    total += weight[k];
  }
  const std::size_t n = directions_.size();
  for (std::size_t c = 0; c < channels; ++c) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += weight[k] * coefficients[c * n + pixel[k]];
    out[c] = total > 0 ? sum / total : 0.0;
  }
}

}  // namespace plenoscene

namespace plenoscene {

void HealpixBasis::formToward(const Vec3d& d, LobeForm& form) const {
  fix_arr<int, 4> pixel;
  fix_arr<double, 4> weight;
  impl_->base.get_interpol(pointing(vec3(d.x, d.y, d.z)), pixel, weight);
  form.index.resize(4);
  form.weight.resize(4);
  for (int k = 0; k < 4; ++k) {
    form.index[k] = static_cast<std::uint32_t>(pixel[k]);
    form.weight[k] = weight[k];
  }
}

}  // namespace plenoscene
