// The rays of the sky integral (5) for one facet: the world directions of the sky
// quadrature's nodes (placed in the facet frame) that the sky model covers, with their
// weights and node numbers. The sky stage traces them; benchmarks trace the same rays.
#pragma once

#include "atmosphere/atmosphere.h"
#include "irradiance/sky_quadrature.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

struct FacetSkyRays {
  std::vector<Vec3d> directions_d;  // world, unit
  std::vector<Vec3f> directions;    // the same in float, for the tracer
  std::vector<double> weights;      // sr, cosine-weighted
  std::vector<std::uint32_t> node;  // quadrature node of each direction
  std::size_t count = 0;

  explicit FacetSkyRays(std::size_t nodes) : directions_d(nodes), directions(nodes), weights(nodes), node(nodes) {}

  // Fills the arrays for a facet of unit normal `normal`; returns count.
  std::size_t fill(const SkyQuadrature& quadrature, const SkyRadiance& sky, const Vec3f& normal);
};

}  // namespace plenoscene
