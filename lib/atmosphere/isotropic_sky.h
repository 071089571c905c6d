// A sky of the same radiance Ls(λ) in every direction above the horizon (or, for a
// furnace test, over the full sphere).
#pragma once

#include "atmosphere/atmosphere.h"

namespace plenoscene {

class IsotropicSky final : public SkyRadiance {
 public:
  IsotropicSky(std::vector<double> radiance, bool belowHorizonToo);

  std::unique_ptr<SkyAccumulator> makeAccumulator() const override;
  std::vector<double> radiance(const Vec3d& towardSky_world) const override;

 private:
  std::vector<double> radiance_;
};

}  // namespace plenoscene
