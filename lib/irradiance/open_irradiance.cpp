#include "irradiance/open_irradiance.h"

#include "core/units.h"
#include "irradiance/open_sky_integral.h"

#include <cmath>

namespace plenoscene {

std::vector<double> openHorizontalIrradiance(const Scene& scene) {
  const std::size_t channels = scene.grid.size();
  std::vector<double> E(channels, 0.0);
  OpenSkyIntegral(scene.atmosphere->sky(), channels).irradiance(Vec3d(0, 0, 1), E.data());  // (5), V = 1
  if (scene.sun.zenith_rad < kPi / 2) {
    const std::vector<double>& E0 = scene.atmosphere->extraterrestrialIrradiance();
    const std::vector<double> tau_d = scene.atmosphere->directTransmittance(scene.sun.zenith_rad);
    for (std::size_t c = 0; c < channels; ++c) E[c] += tau_d[c] * E0[c] * std::cos(scene.sun.zenith_rad);  // (2)
  }
  return E;
}

}  // namespace plenoscene
