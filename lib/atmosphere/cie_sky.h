// The CIE standard general sky (ISO 15469:2004 / CIE S 011/E:2003) as the angular shape of
// the diffuse sky, scaled per wavelength to a diffuse horizontal irradiance and tabulated on
// a GriddedSky (NOTES.md §3.1):
//   L(Z, χ) ∝ f(χ) φ(Z),  φ(Z) = 1 + a exp(b / cos Z),  f(χ) = 1 + c [exp(dχ) − exp(dπ/2)] + e cos²χ,
// Z the element's zenith angle, χ its angular distance from the sun.
#pragma once

#include "atmosphere/builtin_tables.h"
#include "atmosphere/gridded_sky.h"
#include "atmosphere/sun.h"

#include <memory>
#include <vector>

namespace plenoscene {

const builtin::CieSkyParameters& cieSkyType(int type);  // 1 … 15; throws std::out_of_range

double cieRelativeLuminance(const builtin::CieSkyParameters& p, double zenith_rad, double chi_rad);

// Weights W_n with Σ_n W_n L_n = ∫₀^{2π}∫ L̃ cos θ sin θ dθ dφ exactly, L̃ the bilinear
// interpolant GriddedSky uses over the grid's zenith range (periodic azimuth).
std::vector<double> griddedSkyCosineWeights(const std::vector<double>& zenith_rad,
                                            const std::vector<double>& azimuth_rad);

// A sky of CIE type `p` for this sun, on a grid of about zenithStep × azimuthStep over the
// upper hemisphere (the sun's zenith and azimuth are grid lines), with the cosine-weighted
// integral of its interpolant equal to diffuseHorizontal[c] in every channel c.
std::unique_ptr<GriddedSky> makeCieSky(const builtin::CieSkyParameters& p, const Sun& sun,
                                       const std::vector<double>& diffuseHorizontal, double zenithStep_rad,
                                       double azimuthStep_rad);

}  // namespace plenoscene
