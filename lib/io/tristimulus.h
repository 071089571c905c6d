// CIE 1931 XYZ tristimulus values of a spectrum known at a few wavelengths (CIE 015:2018 §7):
//   X = ∫ S(λ) x̄(λ) dλ,  Y = ∫ S(λ) ȳ(λ) dλ,  Z = ∫ S(λ) z̄(λ) dλ  over 360–830 nm,
// with S piecewise linear between the samples and constant beyond the first and the last
// (a spectrum known on 400–700 nm is extended flat, not cut to zero), and x̄, ȳ, z̄ linear
// between the 5 nm values of the CIE table (io/cie1931_table.h). On each interval
// between the merged breakpoints the integrand is a quadratic, which Simpson's rule
// integrates exactly. XYZ is linear in S, so the weights per channel are computed once.
// For radiance in W m⁻² sr⁻¹ nm⁻¹, X, Y, Z are in W m⁻² sr⁻¹ (683 lm/W · Y is the luminance).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace plenoscene {

using Xyz = std::array<double, 3>;

class TristimulusWeights {
 public:
  // `wavelengths_nm` increasing, at least one; throws std::invalid_argument otherwise.
  explicit TristimulusWeights(const std::vector<double>& wavelengths_nm);

  // spectrum[c] is the value at wavelengths_nm[c].
  Xyz operator()(const float* spectrum) const;
  Xyz operator()(const std::vector<double>& spectrum) const;

 private:
  std::vector<Xyz> weights_;  // [channel]: ∂(X, Y, Z)/∂S_c, nm
};

}  // namespace plenoscene
