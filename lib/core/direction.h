// Directions from zenith and azimuth angles. Azimuth is measured from the frame's
// first tangent axis (East) counter-clockwise seen from above (toward North), as in
// METHOD.md §1; zenith is measured from the frame's normal (Up).
#pragma once

#include <Imath/ImathVec.h>

#include <cmath>

namespace plenoscene {

using Vec3d = Imath::V3d;
using Vec3f = Imath::V3f;

inline Vec3d toDouble(const Vec3f& v) { return {v.x, v.y, v.z}; }
inline Vec3f toFloat(const Vec3d& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

inline Vec3d directionFromAngles(double zenith_rad, double azimuth_rad) {
  const double s = std::sin(zenith_rad);
  return {s * std::cos(azimuth_rad), s * std::sin(azimuth_rad), std::cos(zenith_rad)};
}

}  // namespace plenoscene
