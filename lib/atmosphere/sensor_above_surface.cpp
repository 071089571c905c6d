#include "atmosphere/sensor_above_surface.h"

#include "core/error.h"

#include <fmt/format.h>

namespace plenoscene {

void requireSensorAboveSurface(const std::string& where, double sensorZ_m, double surfaceZ_m,
                               const std::string& surface) {
  if (sensorZ_m >= surfaceZ_m) return;
  throw InputError(fmt::format(
      "{}: the sensor at z = {:.6g} m is below {} at z = {:.6g} m; a sensor must be at or above the surface it "
      "looks at (nothing is seen from below the ground)",
      where, sensorZ_m, surface, surfaceZ_m));
}

}  // namespace plenoscene
