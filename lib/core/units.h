// Angles are degrees at the interface (scene files, outputs) and radians inside.
#pragma once

namespace plenoscene {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double radiansFromDegrees(double deg) { return deg * (kPi / 180.0); }
constexpr double degreesFromRadians(double rad) { return rad * (180.0 / kPi); }

}  // namespace plenoscene
