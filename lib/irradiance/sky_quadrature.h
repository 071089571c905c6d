// The product rule for the sky integral (5) over a facet's upper hemisphere:
//   E_sky = ∫₀^{2π} ∫₀^{π/2} V · Ls · cos θ sin θ dθ dφ ≈ Σ_k w_k V_k Ls(ω_k),
// with the zenith rule of the scene (rectangle, trapezoid, Gauss–Legendre, Table 1 of
// the paper) and the periodic rule in azimuth (for a periodic integrand the trapezoid
// rule, which converges spectrally). w_k includes cos θ sin θ and the node weights.
#pragma once

#include "core/direction.h"
#include "scene/scene.h"

#include <vector>

namespace plenoscene {

struct SkyQuadrature {
  std::vector<Vec3d> localDirections;   // in the facet frame (z = normal)
  std::vector<double> weights;          // sr, cosine-weighted
  std::vector<double> zenithNodes_rad;  // node k = zenith index · azimuthCount + azimuth index
  int azimuthCount = 0;

  static SkyQuadrature make(const SkySampling& sampling);
  std::size_t size() const { return weights.size(); }

  // The node nearest to a direction of the facet's upper hemisphere (facet frame).
  std::size_t nearestNode(const Vec3d& local) const;
};

}  // namespace plenoscene
