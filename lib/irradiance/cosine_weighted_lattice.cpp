#include "irradiance/cosine_weighted_lattice.h"

#include "core/local_frame.h"
#include "core/split_mix.h"

namespace plenoscene {
namespace {

double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

void CosineWeightedLattice::directionsFor(const Vec3f& normal, std::uint64_t seed, std::size_t facet,
                                          Vec3f* out) const {
  const LocalFrame frame = LocalFrame::fromNormal(Vec3d(normal.x, normal.y, normal.z));
  const std::uint64_t h = splitMix64Hash(seed ^ splitMix64Hash(facet));
  const double s1 = unitInterval(h), shift = 2 * kPi * unitInterval(splitMix64Hash(h));
  const double cosShift = std::cos(shift), sinShift = std::sin(shift);
  for (int k = 0; k < K_; ++k) {
    const Vec3d d = frame.worldFromLocal(direction(k, s1, cosShift, sinShift));
    out[k] = Vec3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  }
}

}  // namespace plenoscene
