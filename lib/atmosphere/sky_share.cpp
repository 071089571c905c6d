#include "atmosphere/sky_share.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

double uniformSourceSkyShare(double T_below, double T_total) {
  const double tauTotal = -std::log(std::clamp(T_total, 1e-300, 1.0));
  const double tauBelow = std::min(-std::log(std::clamp(T_below, 1e-300, 1.0)), tauTotal);
  if (!(tauTotal > 1e-12)) return 1;
  // (1 − e^{−τ_above}) / (1 − e^{−τ_total}), with τ_above = τ_total − τ_below, without cancellation.
  return -std::expm1(-(tauTotal - tauBelow)) / -std::expm1(-tauTotal);
}

}  // namespace plenoscene
