#include "reflectance/rpv.h"

#include <cmath>

namespace plenoscene {

Rpv::Rpv(std::vector<RpvParameters> perChannel) : DirectionalModel(perChannel.size()), parameters_(std::move(perChannel)) {
  tabulate();
}

// Formula (7) for the RPV model (Rahman et al. 1993, eqs 4–7; ρ_c as in DISORT 3).
double Rpv::evaluate(const BrfGeometry& g, std::size_t channel) const {
  const RpvParameters& p = parameters_[channel];
  const double minnaert = std::pow(g.cos_in * g.cos_out * (g.cos_in + g.cos_out), p.k - 1);
  const double cosPhase = g.cos_in * g.cos_out + g.sin_in * g.sin_out * g.cos_phi;
  const double henyeyGreenstein =
      (1 - p.theta * p.theta) / std::pow(1 + 2 * p.theta * cosPhase + p.theta * p.theta, 1.5);
  const double tanIn = g.sin_in / g.cos_in, tanOut = g.sin_out / g.cos_out;
  const double G = std::sqrt(std::max(0.0, tanIn * tanIn + tanOut * tanOut - 2 * tanIn * tanOut * g.cos_phi));
  const double hotSpot = 1 + (1 - p.rho_c) / (1 + G);
  return p.rho0 * minnaert * henyeyGreenstein * hotSpot;
}

std::vector<double> Rpv::parameterKey(std::size_t c) const {
  const RpvParameters& p = parameters_[c];
  return {p.rho0, p.k, p.theta, p.rho_c};
}

}  // namespace plenoscene
