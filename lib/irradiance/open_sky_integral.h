// The sky a facet of normal n would receive with nothing above it, formula (5) with V = 1:
//   E_open(n) = ∫ Ls(ω) · max(0, ω·n) dω   over the world directions the sky model covers,
// summed over the 65 536 points of a spherical Fibonacci lattice (González 2010, equal
// solid angle 4π/N each) with Ls evaluated once per point. In world coordinates the
// facet's horizon is a kink of the integrand (max(0, ω·n)), not a step, and the world
// horizon is where the model's coverage ends: both are integrated to about 1e-5 of E_open
// (tests/open_sky_integral_test.cpp against π·L·(1 + cos β)/2 for a plane tilted by β).
// Error control (stratified_sky_irradiance.h) subtracts from it the sky that geometry hides.
#pragma once

#include "atmosphere/atmosphere.h"
#include "core/direction.h"

#include <cstddef>
#include <vector>

namespace plenoscene {

class OpenSkyIntegral {
 public:
  OpenSkyIntegral(const SkyRadiance& sky, std::size_t channels, int points = 65536);

  // E_open per channel (W m-2 nm-1) into out[0..channels).
  void irradiance(const Vec3d& normal, double* out) const;

 private:
  std::size_t channels_;
  double weight_;                  // 4π/N, sr
  std::vector<Vec3d> directions_;  // the covered points
  std::vector<double> radiance_;   // [point · channels + c]
};

}  // namespace plenoscene
