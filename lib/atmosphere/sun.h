// The sun's position in the world frame.
#pragma once

#include "core/direction.h"

namespace plenoscene {

struct Sun {
  double zenith_rad = 0;   // world frame; > π/2 is below the horizon
  double azimuth_rad = 0;  // from East (+x) counter-clockwise toward North (+y)
  Vec3d towardSun() const { return directionFromAngles(zenith_rad, azimuth_rad); }
};

}  // namespace plenoscene
