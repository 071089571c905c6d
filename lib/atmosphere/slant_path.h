// Geometry of straight paths through a spherical, horizontally uniform atmosphere whose
// constituents fall off with altitude: exponential profiles for air (Rayleigh and mixed
// gases), aerosol and water vapour, a Gaussian layer for ozone. Amounts are counted in
// vertical columns above the surface ("1" = the whole column above the scene's ground), so
// that a spectral optical depth follows as τ_column(λ) × columns.
//
// The scene's local frame is tangent to the Earth (radius 6371 km) at the world origin:
// a world point p has altitude |p − c| − R with c = (0, 0, −(R + surface altitude)).
// Integrals are composite 6-point Gauss–Legendre on breakpoints spaced geometrically from
// each end of the path and from its lowest point, with extra splits across the ozone layer;
// the first spacing is a choice (PathSpacing).
#pragma once

#include "core/direction.h"

#include <functional>
#include <vector>

namespace plenoscene {

struct VerticalProfiles {
  double surfaceAltitude_m = 0;  // altitude of the world's z = 0 above sea level
  double airScaleHeight_m = 8000;
  double aerosolScaleHeight_m = 1500;
  double waterScaleHeight_m = 2000;
  double ozonePeakAltitude_m = 22000;  // above sea level
  double ozoneLayerWidth_m = 5000;     // e-folding half-width of the Gaussian layer
};

struct Columns {
  double air = 0, aerosol = 0, water = 0, ozone = 0;
  Columns& operator+=(const Columns& o) {
    air += o.air, aerosol += o.aerosol, water += o.water, ozone += o.ozone;
    return *this;
  }
};

// The breakpoints nearest each end and the lowest point lie min(firstStep_m, span /
// minimumPieces) from it; the steps then grow by 30 %.
struct PathSpacing {
  double firstStep_m;
  double minimumPieces;
};
// 5 m steps, at least 8 pieces per span: the nested-integral reference (ClearSkyAtmosphere).
inline constexpr PathSpacing kFineSpacing{5.0, 8.0};
// 250 m steps, one piece for a short path: the profiles' shortest scale is 1 500 m (aerosol)
// and the paths' extinction lengths are kilometres, and 6-point Gauss–Legendre integrates
// e^{s/λ} over a piece of length ℓ ≤ 2λ with a relative error below 1e-12.
inline constexpr PathSpacing kCoarseSpacing{250.0, 1.0};
// A 3 km first step (twice the aerosol scale height), one piece for a short path, for the
// rays from a sensor to the top of the atmosphere whose single scattering gives the sky's
// share above it (sky_share.h): a ratio of two integrals on the same rule, which agrees with
// the 250 m rule's to 1e-5.
inline constexpr PathSpacing kSkyShareSpacing{3000.0, 1.0};

class SlantPath {
 public:
  static constexpr double kEarthRadius_m = 6371e3;

  explicit SlantPath(const VerticalProfiles& profiles);

  double altitude_m(const Vec3d& world_m) const;  // above sea level
  // Densities per metre along a path, normalised so that the vertical columns from the
  // surface up are 1.
  Columns density(double altitude_m) const;

  // Columns along start + s·direction for s in [0, length_m]; length_m = infinity runs to
  // the top of the atmosphere. `blocked` is set when the ray meets the ground sphere first
  // (e.g. the sun seen from below the horizon); the columns are then meaningless.
  Columns columns(const Vec3d& start_world_m, const Vec3d& unitDirection, double length_m, bool* blocked,
                  const PathSpacing& spacing = kFineSpacing) const;

  // Nodes and weights of the path quadrature on [0, length_m], with the columns from s = 0
  // to each node (for the attenuation between a scattering point and the path's ends).
  struct Node {
    double s_m, weight_m;
    Columns fromStart;
  };
  std::vector<Node> quadrature(const Vec3d& start_world_m, const Vec3d& unitDirection, double length_m,
                               const PathSpacing& spacing = kFineSpacing) const;

  // The distance along start + s·direction to where the ray leaves the sphere of an
  // altitude (above sea level; top_m(): the top of the atmosphere); negative when it starts
  // above that altitude and does not cross below it.
  double distanceToAltitude_m(const Vec3d& start_world_m, const Vec3d& unitDirection, double altitude_m) const;

  const VerticalProfiles& profiles() const { return p_; }
  double top_m() const { return top_m_; }

 private:
  std::vector<double> breakpoints(const Vec3d& start_world_m, const Vec3d& unitDirection, double length_m,
                                  const PathSpacing& spacing) const;

  VerticalProfiles p_;
  double ozoneNorm_;  // ∫ from the surface up of the unnormalised ozone profile, m
  double top_m_;      // altitude above which nothing is counted
};

}  // namespace plenoscene
