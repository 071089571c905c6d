#include "atmosphere/isotropic_sky.h"

namespace plenoscene {
namespace {

// With one radiance for every direction, Σ w·Ls = Ls · Σ w: one scalar sum per facet.
class IsotropicAccumulator final : public SkyAccumulator {
 public:
  explicit IsotropicAccumulator(const std::vector<double>& radiance) : radiance_(radiance) {}
  void addVisible(const Vec3d*, const double* weights, const std::uint8_t* occluded, std::size_t count) override {
    for (std::size_t k = 0; k < count; ++k) weightSum_ += occluded[k] ? 0.0 : weights[k];
  }
  void finish(float* out) override {
    for (std::size_t c = 0; c < radiance_.size(); ++c) out[c] = static_cast<float>(weightSum_ * radiance_[c]);
    weightSum_ = 0;
  }

 private:
  const std::vector<double>& radiance_;
  double weightSum_ = 0;
};

}  // namespace

IsotropicSky::IsotropicSky(std::vector<double> radiance, bool belowHorizonToo)
    : SkyRadiance(belowHorizonToo ? -2.0 : 0.0), radiance_(std::move(radiance)) {}

std::unique_ptr<SkyAccumulator> IsotropicSky::makeAccumulator() const {
  return std::make_unique<IsotropicAccumulator>(radiance_);
}

std::vector<double> IsotropicSky::radiance(const Vec3d& towardSky_world) const {
  if (!covers(towardSky_world)) return std::vector<double>(radiance_.size(), 0.0);
  return radiance_;
}

}  // namespace plenoscene
