#include "irradiance/open_sky_integral.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

OpenSkyIntegral::OpenSkyIntegral(const SkyRadiance& sky, std::size_t channels, int points)
    : channels_(channels), weight_(4 * kPi / points) {
  constexpr double kGoldenAngle = 2.399963229728653;  // π(3 − √5)
  const auto accumulator = sky.makeAccumulator();
  const double one = 1;
  const std::uint8_t open = 0;
  std::vector<float> Ls(channels);
  for (int k = 0; k < points; ++k) {
    const double z = 1 - (2 * k + 1.0) / points, r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3d d(r * std::cos(kGoldenAngle * k), r * std::sin(kGoldenAngle * k), z);
    if (!sky.covers(d)) continue;
    accumulator->addVisible(&d, &one, &open, 1);
    accumulator->finish(Ls.data());
    directions_.push_back(d);
    radiance_.insert(radiance_.end(), Ls.begin(), Ls.end());
  }
}

void OpenSkyIntegral::irradiance(const Vec3d& normal, double* out) const {
  std::fill_n(out, channels_, 0.0);
  for (std::size_t k = 0; k < directions_.size(); ++k) {
    const double cosine = directions_[k] ^ normal;
    if (cosine <= 0) continue;
    const double w = weight_ * cosine;  // (5): Ls cos θ dω
    const double* L = &radiance_[k * channels_];
    for (std::size_t c = 0; c < channels_; ++c) out[c] += w * L[c];
  }
}

}  // namespace plenoscene
