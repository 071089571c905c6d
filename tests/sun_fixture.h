// A sun at a zenith and azimuth given in degrees (azimuth from East, counter-clockwise).
#pragma once

#include "atmosphere/sun.h"
#include "core/units.h"

namespace plenoscene::test {

inline Sun sunAt(double zenith_deg, double azimuth_deg = 0) {
  Sun s;
  s.zenith_rad = radiansFromDegrees(zenith_deg);
  s.azimuth_rad = radiansFromDegrees(azimuth_deg);
  return s;
}

}  // namespace plenoscene::test
