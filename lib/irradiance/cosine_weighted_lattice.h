// The Fibonacci lattice ((k + ½)/K, k/φ mod 1) on the unit square, mapped to the
// cosine-weighted hemisphere by Malley's method: sin²θ = u1, azimuth 2π·u2. Each of the
// K directions stands for an equal share π/K of the projected solid angle ∫ cos θ dω = π.
// Used by gathering (with a Cranley–Patterson shift per facet: a random (s1, s2) mod 1 from
// a hash of seed and facet; the shift in u2 is a rotation in azimuth, so the lattice's
// cosines and sines are computed once) and by the Fibonacci sky rule (unshifted).
// Shared read-only; may be called from many threads.
#pragma once

#include "core/direction.h"
#include "core/units.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace plenoscene {

class CosineWeightedLattice {
 public:
  explicit CosineWeightedLattice(int K) : K_(K) {
    constexpr double kInverseGoldenRatio = 0.6180339887498949;
    for (int k = 0; k < K; ++k) {
      const double u2 = k * kInverseGoldenRatio - std::floor(k * kInverseGoldenRatio);
      cos_.push_back(std::cos(2 * kPi * u2));
      sin_.push_back(std::sin(2 * kPi * u2));
    }
  }

  int size() const { return K_; }

  // Direction k in the facet frame, the lattice shifted by s1 in u1 and rotated in azimuth
  // by the angle whose cosine and sine are given (the shift in u2).
  Vec3d direction(int k, double s1, double cosShift, double sinShift) const {
    double u1 = (k + 0.5) / K_ + s1;
    u1 -= std::floor(u1);
    const double r = std::sqrt(u1);
    const double c = cos_[k] * cosShift - sin_[k] * sinShift, s = sin_[k] * cosShift + cos_[k] * sinShift;
    return {r * c, r * s, std::sqrt(std::max(0.0, 1 - u1))};
  }

  // The K shifted world directions of gathering for facet `facet` of unit normal
  // `normal`, into out[0..K) (cosine_weighted_lattice.cpp).
  void directionsFor(const Vec3f& normal, std::uint64_t seed, std::size_t facet, Vec3f* out) const;

 private:
  int K_;
  std::vector<double> cos_, sin_;
};

}  // namespace plenoscene
