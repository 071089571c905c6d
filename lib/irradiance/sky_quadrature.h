// The direction sets of the sky integral (5) over a facet's upper hemisphere, in the facet
// frame, each with its cosine-weighted solid angle w_k (sr) so that
//   E_sky = ∫₀^{2π} ∫₀^{π/2} V · Ls · cos θ sin θ dθ dφ ≈ Σ_k w_k V_k Ls(ω_k):
// - a product rule: the zenith rule of the scene (rectangle, trapezoid, Gauss–Legendre,
//   Table 1 of the paper) times the periodic rule in azimuth (for a periodic integrand
//   the trapezoid rule, which converges spectrally); w_k includes cos θ sin θ;
// - the cosine-weighted Fibonacci lattice (sky_lattice.h), each node weighted π/N.
// Either serves formula (13), whose visibility bits are kept per node, and nearestNode
// carries other incident directions (the background) to a node.
#pragma once

#include "core/direction.h"
#include "scene/scene.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

struct SkyQuadrature {
  enum class Layout { ProductGrid, Lattice };
  Layout layout = Layout::ProductGrid;
  std::vector<Vec3d> localDirections;   // in the facet frame (z = normal)
  std::vector<double> weights;          // sr, cosine-weighted
  std::vector<double> zenithNodes_rad;  // product grid: node k = zenith index · azimuthCount + azimuth index
  int azimuthCount = 0;
  // Lattice: the node nearest the centre of each cell of a lookupRows × lookupColumns grid
  // over zenith and azimuth, found through the lattice's own coordinates (sky_lattice.cpp).
  std::vector<std::uint32_t> lookup;
  int lookupRows = 0, lookupColumns = 0;

  // The product rule of `sampling`, or the Fibonacci lattice (its N: latticeDirections)
  // for the rule "fibonacci" and for error control, whose visibility bits it defines.
  static SkyQuadrature make(const SkySampling& sampling);
  std::size_t size() const { return weights.size(); }

  // The node nearest to a direction of the facet's upper hemisphere (facet frame).
  std::size_t nearestNode(const Vec3d& local) const;
};

}  // namespace plenoscene
