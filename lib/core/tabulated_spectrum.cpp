#include "core/tabulated_spectrum.h"

#include "core/error.h"
#include "core/quadrature.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {

TabulatedSpectrum::TabulatedSpectrum(std::string name, std::vector<double> wavelengths_nm, std::vector<double> values)
    : name_(std::move(name)), wavelengths_nm_(std::move(wavelengths_nm)), values_(std::move(values)) {
  if (wavelengths_nm_.size() != values_.size()) {
    throw InputError(fmt::format("{}: {} wavelengths but {} values", name_, wavelengths_nm_.size(), values_.size()));
  }
  if (values_.empty()) throw InputError(name_ + ": the table is empty");
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) throw InputError(fmt::format("{}: value {} is not a finite number", name_, i));
    if (!std::isfinite(wavelengths_nm_[i]) || wavelengths_nm_[i] <= 0) {
      throw InputError(
          fmt::format("{}: wavelength {} is {}: expected a positive number of nm", name_, i, wavelengths_nm_[i]));
    }
    if (i > 0 && wavelengths_nm_[i] <= wavelengths_nm_[i - 1]) {
      throw InputError(fmt::format("{}: wavelengths must increase ({} nm follows {} nm)", name_, wavelengths_nm_[i],
                                   wavelengths_nm_[i - 1]));
    }
  }
}

TabulatedSpectrum TabulatedSpectrum::constant(std::string name, double value) {
  return TabulatedSpectrum(std::move(name), {1.0}, {value});
}

void TabulatedSpectrum::requireCovered(double from_nm, double to_nm, const std::string& what) const {
  if (wavelengths_nm_.size() == 1) return;  // a constant
  if (from_nm < wavelengths_nm_.front() - 1e-9 || to_nm > wavelengths_nm_.back() + 1e-9) {
    throw InputError(fmt::format("{}: {} is outside the table's range {}..{} nm", name_, what, wavelengths_nm_.front(),
                                 wavelengths_nm_.back()));
  }
}

double TabulatedSpectrum::at(double w) const {
  if (wavelengths_nm_.size() == 1) return values_.front();
  if (w < wavelengths_nm_.front() - 1e-9 || w > wavelengths_nm_.back() + 1e-9) {
    requireCovered(w, w, fmt::format("wavelength {} nm", w));
  }
  const auto upper = std::upper_bound(wavelengths_nm_.begin(), wavelengths_nm_.end(), w);
  if (upper == wavelengths_nm_.end()) return values_.back();
  if (upper == wavelengths_nm_.begin()) return values_.front();
  const std::size_t i = static_cast<std::size_t>(upper - wavelengths_nm_.begin()) - 1;
  const double t = (w - wavelengths_nm_[i]) / (wavelengths_nm_[i + 1] - wavelengths_nm_[i]);
  return values_[i] + t * (values_[i + 1] - values_[i]);
}

// ∫ f G dλ / ∫ G dλ over [c − 3σ, c + 3σ], with f linear on each table segment; each
// segment is integrated by 8-point Gauss–Legendre, exact to well below table precision.
double TabulatedSpectrum::bandAverage(double centre_nm, double fwhm_nm) const {
  const double sigma = fwhm_nm / (2 * std::sqrt(2 * std::log(2.0)));
  const double from = centre_nm - 3 * sigma, to = centre_nm + 3 * sigma;
  requireCovered(from, to,
                 fmt::format("band {} nm (FWHM {} nm, ±3σ = {:.4g}..{:.4g} nm)", centre_nm, fwhm_nm, from, to));
  std::vector<double> edges{from};
  for (double w : wavelengths_nm_) {
    if (w > from && w < to) edges.push_back(w);
  }
  edges.push_back(to);
  double weighted = 0, total = 0;
  for (std::size_t s = 0; s + 1 < edges.size(); ++s) {
    const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, 8, edges[s], edges[s + 1]);
    for (std::size_t k = 0; k < q.nodes.size(); ++k) {
      const double g = q.weights[k] * std::exp(-0.5 * std::pow((q.nodes[k] - centre_nm) / sigma, 2));
      weighted += g * at(q.nodes[k]);
      total += g;
    }
  }
  return weighted / total;
}

std::vector<double> TabulatedSpectrum::sampledOn(const SpectralGrid& grid) const {
  std::vector<double> sampled;
  sampled.reserve(grid.size());
  for (const SpectralChannel& c : grid.channels()) {
    sampled.push_back(c.fwhm_nm > 0 ? bandAverage(c.centre_nm, c.fwhm_nm) : at(c.centre_nm));
  }
  return sampled;
}

}  // namespace plenoscene
