#include "reflectance/ross_li.h"

#include "core/units.h"
#include "reflectance/material_reader.h"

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

std::shared_ptr<const ReflectanceModel> readRossLi(const JsonReader& item, const SpectralGrid& grid,
                                                   const FileSource&) {
  const std::vector<double> fIso = readSpectrum(item, "f_iso", grid, 0, 1);
  const std::vector<double> fVol = readSpectrum(item, "f_vol", grid, 0, 1, 0.0);
  const std::vector<double> fGeo = readSpectrum(item, "f_geo", grid, 0, 1, 0.0);
  RossLiShape shape;
  shape.hotSpot = item.boolean("hotspot", false);
  shape.hotSpotWidth_rad = radiansFromDegrees(item.numberInRange("hotspot_width_deg", 0.01, 90, 1.5));
  shape.heightOverWidth = item.numberInRange("h_over_b", 0.01, 100, 2.0);
  shape.widthOverRadius = item.numberInRange("b_over_r", 0.01, 100, 1.0);
  std::vector<RossLiParameters> p(grid.size());
  for (std::size_t c = 0; c < grid.size(); ++c) p[c] = {fIso[c], fVol[c], fGeo[c]};
  return std::make_shared<RossLi>(std::move(p), shape);
}

}  // namespace plenoscene
