#include "reflectance/ross_li.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

RossLi::RossLi(std::vector<RossLiParameters> perChannel, RossLiShape shape)
    : DirectionalModel(perChannel.size()), parameters_(std::move(perChannel)), shape_(shape) {
  tabulate();
}

// Ross-Thick (Roujean et al. 1992), optionally with the Maignan et al. 2004 hot spot.
double RossLi::volumetricKernel(const BrfGeometry& g) const {
  const double cosXi = std::clamp(g.cos_in * g.cos_out + g.sin_in * g.sin_out * g.cos_phi, -1.0, 1.0);
  const double xi = std::acos(cosXi);
  const double hotSpot = shape_.hotSpot ? 1 + 1 / (1 + xi / shape_.hotSpotWidth_rad) : 1.0;
  return ((0.5 * kPi - xi) * cosXi + std::sin(xi)) * hotSpot / (g.cos_in + g.cos_out) - 0.25 * kPi;
}

// Li-Sparse-Reciprocal (Wanner et al. 1995; Lucht et al. 2000 eq. 39).
double RossLi::geometricKernel(const BrfGeometry& g) const {
  const double br = shape_.widthOverRadius;
  const double tanIn = br * g.sin_in / g.cos_in, tanOut = br * g.sin_out / g.cos_out;
  const double secIn = std::sqrt(1 + tanIn * tanIn), secOut = std::sqrt(1 + tanOut * tanOut);
  const double cosIn = 1 / secIn, cosOut = 1 / secOut;
  const double cosXi = cosIn * cosOut + tanIn * cosIn * tanOut * cosOut * g.cos_phi;
  const double D2 = std::max(0.0, tanIn * tanIn + tanOut * tanOut - 2 * tanIn * tanOut * g.cos_phi);
  const double cross = tanIn * tanOut * g.sin_phi;
  const double cosT = shape_.heightOverWidth * std::sqrt(D2 + cross * cross) / (secIn + secOut);
  const double t = std::abs(cosT) <= 1 ? std::acos(cosT) : 0.0;
  const double overlap = (t - std::sin(t) * std::cos(t)) * (secIn + secOut) / kPi;
  return overlap - secIn - secOut + 0.5 * (1 + cosXi) * secIn * secOut;
}

// Formula (7) for the kernel-driven model.
double RossLi::evaluate(const BrfGeometry& g, std::size_t channel) const {
  const RossLiParameters& p = parameters_[channel];
  return p.f_iso + p.f_vol * volumetricKernel(g) + p.f_geo * geometricKernel(g);
}

std::vector<double> RossLi::parameterKey(std::size_t c) const {
  const RossLiParameters& p = parameters_[c];
  return {p.f_iso, p.f_vol, p.f_geo};
}

}  // namespace plenoscene
