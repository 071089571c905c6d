#include "irradiance/sky_quadrature.h"

#include "core/units.h"
#include "irradiance/sky_lattice.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

SkyQuadrature SkyQuadrature::make(const SkySampling& sampling) {
  if (sampling.method != SkyMethod::ProductRule) return makeFibonacciSkyQuadrature(sampling.latticeDirections);
  const Quadrature1D zenith = makeQuadrature(sampling.zenithRule, sampling.zenithSamples, 0.0, kPi / 2);
  const Quadrature1D azimuth = makePeriodicQuadrature(sampling.azimuthSamples, 0.0, 2 * kPi);
  SkyQuadrature q;
  q.azimuthCount = sampling.azimuthSamples;
  for (std::size_t i = 0; i < zenith.nodes.size(); ++i) {
    const double theta = zenith.nodes[i];
    // Trapezoid end points at θ = 0 and π/2 carry no weight (cos θ sin θ = 0): no rays.
    if (theta < 1e-12 || theta > kPi / 2 - 1e-12) continue;
    const double w_theta = zenith.weights[i] * std::cos(theta) * std::sin(theta);  // (3), (5)
    q.zenithNodes_rad.push_back(theta);
    for (std::size_t j = 0; j < azimuth.nodes.size(); ++j) {
      q.localDirections.push_back(directionFromAngles(theta, azimuth.nodes[j]));
      q.weights.push_back(w_theta * azimuth.weights[j]);
    }
  }
  return q;
}

std::size_t SkyQuadrature::nearestNode(const Vec3d& local) const {
  if (layout == Layout::Lattice) return nearestLatticeNode(*this, local);
  const double theta = std::acos(std::clamp(local.z, -1.0, 1.0));
  std::size_t i = 0;
  for (std::size_t k = 1; k < zenithNodes_rad.size(); ++k) {
    if (std::abs(zenithNodes_rad[k] - theta) < std::abs(zenithNodes_rad[i] - theta)) i = k;
  }
  double phi = std::atan2(local.y, local.x);
  if (phi < 0) phi += 2 * kPi;
  // Periodic nodes at (j + ½)·2π/n: the nearest is j = floor(φ·n/2π), wrapped.
  const auto j = static_cast<std::size_t>(std::floor(phi * azimuthCount / (2 * kPi))) % azimuthCount;
  return i * azimuthCount + j;
}

}  // namespace plenoscene
