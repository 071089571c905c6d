#include "irradiance/sky_quadrature.h"

#include "core/units.h"

#include <cmath>

namespace plenoscene {

SkyQuadrature SkyQuadrature::make(const SkySampling& sampling) {
  const Quadrature1D zenith = makeQuadrature(sampling.zenithRule, sampling.zenithSamples, 0.0, kPi / 2);
  const Quadrature1D azimuth = makePeriodicQuadrature(sampling.azimuthSamples, 0.0, 2 * kPi);
  SkyQuadrature q;
  for (std::size_t i = 0; i < zenith.nodes.size(); ++i) {
    const double theta = zenith.nodes[i];
    // Trapezoid end points at θ = 0 and π/2 carry no weight (cos θ sin θ = 0): no rays.
    if (theta < 1e-12 || theta > kPi / 2 - 1e-12) continue;
    const double w_theta = zenith.weights[i] * std::cos(theta) * std::sin(theta);  // (3), (5)
    for (std::size_t j = 0; j < azimuth.nodes.size(); ++j) {
      q.localDirections.push_back(directionFromAngles(theta, azimuth.nodes[j]));
      q.weights.push_back(w_theta * azimuth.weights[j]);
    }
  }
  return q;
}

}  // namespace plenoscene
