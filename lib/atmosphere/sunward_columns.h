// The columns (slant_path.h) between a point and the top of the atmosphere toward the sun,
// tabulated once per atmosphere and sun, so that the single-scattering source of L_path
// (formula 14) needs no sun-ward integral per path node.
//
// In the spherical, horizontally uniform atmosphere these columns depend on two numbers
// only: the point's altitude h and the sun's zenith angle θ at the point, which differs from
// the zenith angle θ0 at the world origin by the angle the point's horizontal offset
// subtends at the Earth's centre (1.6e-4 rad per km). Tabulated: ln of each column, by
// SlantPath::columns (coarse rule: the densities are smooth), at altitudes from 1 km below
// the surface to 30 of the largest scale heights above it (steps of 50 m growing by 4 % per
// node, at most 200 m up to 4 widths above the ozone peak; about 300 altitudes) and at the
// three zenith angles θc − Δ, θc, θc + Δ (θc = max(θ0, Δ), Δ = 2e-3 rad, i.e. 12.7 km of
// horizontal offset). Read by 4-point Lagrange interpolation in h (ln of a column is nearly
// linear in h for the exponential profiles) and by the quadratic through the three angles in
// ln cos θ (in which a plane-parallel column, V(h)/cos θ, is linear).
// Shared read-only once built.
#pragma once

#include "atmosphere/slant_path.h"
#include "core/units.h"

#include <memory>
#include <vector>

namespace plenoscene {

class SunwardColumns {
 public:
  static constexpr double kAngleStep_rad = 2e-3;
  // The table is made when the sun stands at most this far from the zenith (θc + Δ): lower
  // suns graze the ground sphere, and the columns vary too fast with θ for three angles.
  static constexpr double kLowestSunZenith_rad = 85.0 * kPi / 180.0;

  // `towardSun_world`: unit vector toward the sun; the table is empty (empty() true) when
  // the sun is lower than kLowestSunZenith_rad.
  SunwardColumns(const SlantPath& slant, const Vec3d& towardSun_world);

  bool empty() const { return lnColumns_.empty(); }
  // Columns toward the sun from a world point; false (out untouched) when the point lies
  // outside the table's altitudes or angles: the caller then integrates with
  // SlantPath::columns.
  bool at(const Vec3d& world_m, Columns& out) const;

 private:
  const SlantPath& slant_;
  Vec3d towardSun_;
  double centreAngle_rad_ = 0;
  double lnCosine_[3] = {0, 0, 0};  // ln cos of θc − Δ, θc, θc + Δ
  std::vector<double> altitude_m_;  // increasing
  std::vector<double> lnColumns_;   // [(node · 3 + angle) · 4 + constituent], air, aerosol, water, ozone
};

}  // namespace plenoscene
