#include "irradiance/cosine_weighted_lattice.h"

#include "core/local_frame.h"

namespace plenoscene {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed hash of (seed, facet) for the shift.
std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

void CosineWeightedLattice::directionsFor(const Vec3f& normal, std::uint64_t seed, std::size_t facet,
                                          Vec3f* out) const {
  const LocalFrame frame = LocalFrame::fromNormal(Vec3d(normal.x, normal.y, normal.z));
  const std::uint64_t h = splitMix64(seed ^ splitMix64(facet));
  const double s1 = unitInterval(h), shift = 2 * kPi * unitInterval(splitMix64(h));
  const double cosShift = std::cos(shift), sinShift = std::sin(shift);
  for (int k = 0; k < K_; ++k) {
    const Vec3d d = frame.worldFromLocal(direction(k, s1, cosShift, sinShift));
    out[k] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  }
}

}  // namespace plenoscene
