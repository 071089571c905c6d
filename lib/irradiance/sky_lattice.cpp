#include "irradiance/sky_lattice.h"

#include "core/error.h"
#include "core/units.h"
#include "irradiance/cosine_weighted_lattice.h"

#include <string>

namespace plenoscene {

SkyQuadrature makeFibonacciSkyQuadrature(int directions) {
  if (directions < 1)
    throw InputError("Fibonacci sky rule: expected at least 1 direction, got " + std::to_string(directions));
  const CosineWeightedLattice lattice(directions);
  SkyQuadrature q;
  for (int k = 0; k < directions; ++k) {
    q.localDirections.push_back(lattice.direction(k, 0.0, 1.0, 0.0));
    q.weights.push_back(kPi / directions);  // (5): ∫ cos θ dω = π in equal shares
  }
  return q;
}

}  // namespace plenoscene
