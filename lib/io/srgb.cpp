#include "io/srgb.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

LinearRgb linearSrgbFromXyz(const Xyz& xyz) {
  // IEC 61966-2-1:1999, equation (8) (XYZ with Y of white = 1).
  static constexpr double kRgbFromXyz[3][3] = {{3.2406, -1.5372, -0.4986},
                                               {-0.9689, 1.8758, 0.0415},
                                               {0.0557, -0.2040, 1.0570}};
  LinearRgb rgb{};
  for (int i = 0; i < 3; ++i)
    rgb[i] = kRgbFromXyz[i][0] * xyz[0] + kRgbFromXyz[i][1] * xyz[1] + kRgbFromXyz[i][2] * xyz[2];
  return rgb;
}

double srgbEncode(double linear) {
  const double c = std::isfinite(linear) ? std::clamp(linear, 0.0, 1.0) : 0.0;
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

std::uint8_t srgbByte(double linear) { return static_cast<std::uint8_t>(std::lround(255 * srgbEncode(linear))); }

}  // namespace plenoscene
