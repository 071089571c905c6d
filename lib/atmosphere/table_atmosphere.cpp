#include "atmosphere/table_atmosphere.h"

#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene {

TableAtmosphere::TableAtmosphere(std::string source, std::vector<double> E0, DirectTransmittanceTable tau_d,
                                 std::unique_ptr<SkyRadiance> sky)
    : source_(std::move(source)), E0_(std::move(E0)), tau_d_(std::move(tau_d)), sky_(std::move(sky)) {}

std::vector<double> TableAtmosphere::directTransmittance(double sunZenith_rad) const {
  const auto& z = tau_d_.sunZenith_rad;
  if (z.size() == 1) return tau_d_.perChannel.front();
  if (sunZenith_rad < z.front() - 1e-12 || sunZenith_rad > z.back() + 1e-12) {
    throw InputError(fmt::format("tau_d is tabulated for sun zenith {:.6g}..{:.6g} deg, asked for {:.6g} deg",
                                 degreesFromRadians(z.front()), degreesFromRadians(z.back()),
                                 degreesFromRadians(sunZenith_rad)));
  }
  const std::size_t upper = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), sunZenith_rad) - z.begin()), z.size() - 1);
  const std::size_t lower = upper - 1;
  const double t = std::clamp((sunZenith_rad - z[lower]) / (z[upper] - z[lower]), 0.0, 1.0);
  std::vector<double> tau(tau_d_.perChannel[lower].size());
  for (std::size_t c = 0; c < tau.size(); ++c) {
    tau[c] = (1 - t) * tau_d_.perChannel[lower][c] + t * tau_d_.perChannel[upper][c];
  }
  return tau;
}

}  // namespace plenoscene
