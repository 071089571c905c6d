#include "study/observed_order.h"

#include <cmath>

namespace plenoscene {

std::optional<double> observedOrder(const std::vector<std::pair<double, double>>& costAndError) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [cost, error] : costAndError) {
    if (!(cost > 0) || !(std::abs(error) > 0) || !std::isfinite(error)) continue;
    const double x = std::log(cost), y = std::log(std::abs(error));
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double spread = n * sxx - sx * sx;
  if (n < 2 || spread <= 1e-12 * n * sxx) return std::nullopt;
  return -(n * sxy - sx * sy) / spread;
}

}  // namespace plenoscene
