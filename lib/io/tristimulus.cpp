#include "io/tristimulus.h"

#include "io/cie1931_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plenoscene {

namespace {

constexpr double kLastWavelength_nm =
    cie1931::kFirstWavelength_nm + cie1931::kStep_nm * static_cast<double>(cie1931::kSampleCount - 1);

// x̄, ȳ, z̄ at λ in [360, 830] nm, linear between the table's rows.
Xyz colourMatching(double wavelength_nm) {
  const double position = (wavelength_nm - cie1931::kFirstWavelength_nm) / cie1931::kStep_nm;
  const std::size_t row = std::min(static_cast<std::size_t>(std::max(position, 0.0)), cie1931::kSampleCount - 2);
  const double t = std::clamp(position - static_cast<double>(row), 0.0, 1.0);
  Xyz value{};
  for (int k = 0; k < 3; ++k) {
    value[k] = (1 - t) * cie1931::kColourMatching[row][k] + t * cie1931::kColourMatching[row + 1][k];
  }
  return value;
}

// The hat function of channel c: 1 at its own wavelength, 0 at the others, linear between
// neighbours, and constant beyond the first and the last wavelength.
double hat(const std::vector<double>& wavelengths, std::size_t c, double wavelength_nm) {
  const std::size_t n = wavelengths.size();
  if (wavelength_nm <= wavelengths.front()) return c == 0 ? 1 : 0;
  if (wavelength_nm >= wavelengths.back()) return c == n - 1 ? 1 : 0;
  if (c > 0 && wavelength_nm >= wavelengths[c - 1] && wavelength_nm <= wavelengths[c]) {
    return (wavelength_nm - wavelengths[c - 1]) / (wavelengths[c] - wavelengths[c - 1]);
  }
  if (c + 1 < n && wavelength_nm >= wavelengths[c] && wavelength_nm <= wavelengths[c + 1]) {
    return (wavelengths[c + 1] - wavelength_nm) / (wavelengths[c + 1] - wavelengths[c]);
  }
  return 0;
}

// The table's wavelengths and the channels' inside [360, 830] nm, sorted.
std::vector<double> breakpoints(const std::vector<double>& wavelengths) {
  std::vector<double> points;
  for (std::size_t i = 0; i < cie1931::kSampleCount; ++i) {
    points.push_back(cie1931::kFirstWavelength_nm + cie1931::kStep_nm * static_cast<double>(i));
  }
  for (double w : wavelengths) {
    if (w > cie1931::kFirstWavelength_nm && w < kLastWavelength_nm) points.push_back(w);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace

TristimulusWeights::TristimulusWeights(const std::vector<double>& wavelengths_nm) {
  if (wavelengths_nm.empty()) throw std::invalid_argument("tristimulus weights need at least one wavelength");
  for (std::size_t i = 1; i < wavelengths_nm.size(); ++i) {
    if (!(wavelengths_nm[i] > wavelengths_nm[i - 1])) {
      throw std::invalid_argument("tristimulus weights need increasing wavelengths");
    }
  }
  const std::vector<double> points = breakpoints(wavelengths_nm);
  weights_.assign(wavelengths_nm.size(), Xyz{});
  for (std::size_t p = 0; p + 1 < points.size(); ++p) {
    const double a = points[p], b = points[p + 1], m = 0.5 * (a + b);
    const Xyz ca = colourMatching(a), cm = colourMatching(m), cb = colourMatching(b);
    for (std::size_t c = 0; c < wavelengths_nm.size(); ++c) {
      const double ha = hat(wavelengths_nm, c, a), hm = hat(wavelengths_nm, c, m), hb = hat(wavelengths_nm, c, b);
      if (ha == 0 && hm == 0 && hb == 0) continue;
      for (int k = 0; k < 3; ++k) weights_[c][k] += (b - a) / 6 * (ha * ca[k] + 4 * hm * cm[k] + hb * cb[k]);
    }
  }
}

Xyz TristimulusWeights::operator()(const float* spectrum) const {
  Xyz xyz{};
  for (std::size_t c = 0; c < weights_.size(); ++c) {
    for (int k = 0; k < 3; ++k) xyz[k] += weights_[c][k] * spectrum[c];
  }
  return xyz;
}

Xyz TristimulusWeights::operator()(const std::vector<double>& spectrum) const {
  if (spectrum.size() != weights_.size()) throw std::invalid_argument("spectrum and wavelengths differ in length");
  Xyz xyz{};
  for (std::size_t c = 0; c < weights_.size(); ++c) {
    for (int k = 0; k < 3; ++k) xyz[k] += weights_[c][k] * spectrum[c];
  }
  return xyz;
}

}  // namespace plenoscene
