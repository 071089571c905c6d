// A sky rule that is not a product: the N directions of the cosine-weighted Fibonacci
// lattice (cosine_weighted_lattice.h), each weighted π/N, so that Σ w_k V_k Ls(ω_k)
// estimates formula (5) with nodes spread evenly in projected solid angle. A visibility
// edge then costs an error that falls faster with N than a product rule's, whose nodes
// line up along rings (docs/accuracy.md). The nearest node of a direction (for formula 13's
// background entries) is read from a table over zenith × azimuth, cells a quarter of the
// node spacing, filled by the lattice's inverse mapping u1 = sin²θ: only nodes close in u1
// are candidates.
#pragma once

#include "irradiance/sky_quadrature.h"

namespace plenoscene {

SkyQuadrature makeFibonacciSkyQuadrature(int directions);

// The lookup table's answer for a direction of the upper hemisphere (facet frame).
std::size_t nearestLatticeNode(const SkyQuadrature& lattice, const Vec3d& local);

}  // namespace plenoscene
