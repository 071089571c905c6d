// The directions of the gathering estimator (formulas 8–12): K cosine-weighted directions
// per facet from the Fibonacci lattice ((k + ½)/K, k/φ mod 1), shifted per facet by a
// random (s1, s2) mod 1 (Cranley–Patterson rotation from a hash of seed and facet) and
// mapped to the hemisphere by Malley's method: r = √u1, azimuth 2π·u2. The shift in u2
// is a rotation in azimuth, so the lattice's cosines and sines are computed once.
// Shared read-only; directionsFor() may be called from many threads.
#pragma once

#include "core/direction.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

class CosineWeightedLattice {
 public:
  explicit CosineWeightedLattice(int K);

  int size() const { return K_; }

  // The K world directions of facet `facet` with unit normal `normal`, into out[0..K).
  void directionsFor(const Vec3f& normal, std::uint64_t seed, std::size_t facet, Vec3f* out) const;

 private:
  int K_;
  std::vector<double> cos_, sin_;
};

}  // namespace plenoscene
