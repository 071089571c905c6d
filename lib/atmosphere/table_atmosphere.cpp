#include "atmosphere/table_atmosphere.h"

#include "atmosphere/clear_sky_physics.h"
#include "atmosphere/sky_share.h"
#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {

TableAtmosphere::TableAtmosphere(std::string source, std::vector<double> E0, DirectTransmittanceTable tau_d,
                                 std::unique_ptr<SkyRadiance> sky, std::unique_ptr<PathTable> path,
                                 double sunZenith_rad)
    : source_(std::move(source)), E0_(std::move(E0)), tau_d_(std::move(tau_d)), sky_(std::move(sky)),
      path_(std::move(path)), sunZenith_rad_(sunZenith_rad) {}

std::string TableAtmosphere::description() const {
  return "table: " + source_ +
         (path_ ? "; tau_u and L_path from " + path_->source() : "; no path terms (tau_u = 1, L_path = 0)");
}

// (14) from the path table by view zenith and sensor height above the surface point.
PathTerms TableAtmosphere::path(const Vec3d& surface, const Vec3d& sensor) const {
  const Vec3d d = sensor - surface;
  const double length = d.length();
  if (!path_ || !(length > 0)) {
    return PathTerms{std::vector<double>(E0_.size(), 1.0), std::vector<double>(E0_.size(), 0.0)};
  }
  return path_->at(std::acos(std::clamp(d.z / length, -1.0, 1.0)), d.z);
}

std::vector<double> TableAtmosphere::skyShareAbove(const Vec3d& sensor, const Vec3d& towardSky) const {
  if (!(towardSky.z > 0)) return std::vector<double>(E0_.size(), 0.0);
  std::vector<double> share(E0_.size(), 1.0);
  if (!path_ || !(sensor.z > 0) || !(sunZenith_rad_ < kPi / 2)) return share;
  const double zenith = std::acos(std::clamp(towardSky.z, -1.0, 1.0));
  const auto [lowest, highest] = path_->zenithRange_rad();
  const double tableZenith = std::clamp(zenith, lowest, highest);
  PathTerms below;
  try {
    below = path_->at(tableZenith, sensor.z);
  } catch (const InputError& e) {
    throw InputError(fmt::format("the sky seen from a sensor {:.6g} m above the ground needs tau_u up to that height: {}",
                                 sensor.z, e.what()));
  }
  const std::vector<double> tauSun = directTransmittance(sunZenith_rad_);
  const double airMass = clearsky::kastenYoungAirMass(zenith);
  const double toBelow = airMass / clearsky::kastenYoungAirMass(tableZenith);
  const double toTotal = airMass / clearsky::kastenYoungAirMass(sunZenith_rad_);
  for (std::size_t c = 0; c < share.size(); ++c) {
    share[c] = uniformSourceSkyShare(std::pow(below.transmittance[c], toBelow), std::pow(tauSun[c], toTotal));
  }
  return share;
}

std::vector<double> TableAtmosphere::directTransmittance(double sunZenith_rad) const {
  const auto& z = tau_d_.sunZenith_rad;
  if (z.size() == 1) return tau_d_.perChannel.front();
  if (sunZenith_rad < z.front() - 1e-12 || sunZenith_rad > z.back() + 1e-12) {
    throw InputError(fmt::format("tau_d is tabulated for sun zenith {:.6g}..{:.6g} deg, asked for {:.6g} deg",
                                 degreesFromRadians(z.front()), degreesFromRadians(z.back()),
                                 degreesFromRadians(sunZenith_rad)));
  }
  const std::size_t upper =
      std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), sunZenith_rad) - z.begin()),
                            z.size() - 1);
  const std::size_t lower = upper - 1;
  const double t = std::clamp((sunZenith_rad - z[lower]) / (z[upper] - z[lower]), 0.0, 1.0);
  std::vector<double> tau(tau_d_.perChannel[lower].size());
  for (std::size_t c = 0; c < tau.size(); ++c) {
    tau[c] = (1 - t) * tau_d_.perChannel[lower][c] + t * tau_d_.perChannel[upper][c];
  }
  return tau;
}

}  // namespace plenoscene
