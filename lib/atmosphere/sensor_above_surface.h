#pragma once
// One rule for every command that takes a sensor position: the sensor is at or above the
// surface it looks at. A path from below the ground has no τu or L_path (formula 14).
#include <string>

namespace plenoscene {

// Throws InputError "<where>: the sensor at z = … m is below <surface> at z = … m; …" when
// sensorZ_m < surfaceZ_m (both world metres).
void requireSensorAboveSurface(const std::string& where, double sensorZ_m, double surfaceZ_m,
                               const std::string& surface);

}  // namespace plenoscene
