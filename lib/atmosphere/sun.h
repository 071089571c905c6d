// The sun's position in the world frame, and the date when the scene gives one.
#pragma once

#include "core/direction.h"

namespace plenoscene {

struct Sun {
  double zenith_rad = 0;   // world frame; > π/2 is below the horizon
  double azimuth_rad = 0;  // from East (+x) counter-clockwise toward North (+y)
  // From "sun": "date_time_utc", "latitude_deg", "longitude_deg" when given; day 0 = no date.
  int dayOfYear = 0;
  bool hasLocation = false;
  double latitude_deg = 0, longitude_deg = 0;
  // Grid north's bearing from true north (georeference.crs), added to the computed azimuth.
  double meridianConvergence_deg = 0;
  Vec3d towardSun() const { return directionFromAngles(zenith_rad, azimuth_rad); }
};

}  // namespace plenoscene
