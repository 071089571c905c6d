// sRGB (IEC 61966-2-1:1999): linear RGB from CIE XYZ through the standard's matrix
// (primaries R 0.64/0.33, G 0.30/0.60, B 0.15/0.06, white D65 0.3127/0.3290), and the
// transfer function that encodes linear values in [0, 1] for display.
#pragma once

#include "io/tristimulus.h"

#include <array>
#include <cstdint>

namespace plenoscene {

using LinearRgb = std::array<double, 3>;

LinearRgb linearSrgbFromXyz(const Xyz& xyz);

// The encoding: 12.92·c for c ≤ 0.0031308, else 1.055·c^(1/2.4) − 0.055; c clamped to [0, 1].
double srgbEncode(double linear);

// 8-bit code value: round(255 · srgbEncode(linear)).
std::uint8_t srgbByte(double linear);

}  // namespace plenoscene
