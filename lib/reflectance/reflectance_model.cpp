#include "reflectance/reflectance_model.h"

#include "core/quadrature.h"
#include "core/units.h"

#include <cmath>

namespace plenoscene {

double ReflectanceModel::directionalAlbedo(const Vec3d& toIncident_local, std::size_t channel) const {
  if (!(toIncident_local.z > 0)) return 0.0;
  const Quadrature1D mu = makeQuadrature(QuadratureRule::GaussLegendre, 48, 0.0, 1.0);
  const Quadrature1D phi = makePeriodicQuadrature(96, 0.0, 2 * kPi);
  double sum = 0;
  for (std::size_t a = 0; a < mu.nodes.size(); ++a) {
    const double cosTheta = mu.nodes[a], sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    for (std::size_t b = 0; b < phi.nodes.size(); ++b) {
      const Vec3d out(sinTheta * std::cos(phi.nodes[b]), sinTheta * std::sin(phi.nodes[b]), cosTheta);
      sum += mu.weights[a] * phi.weights[b] * cosTheta * brf(toIncident_local, out, channel);
    }
  }
  return sum / kPi;  // ∫ρ cos θ dω/π with dω = dμ dφ
}

}  // namespace plenoscene
