#include "io/colormap.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

std::array<std::uint8_t, 3> viridis(double t) {
  static constexpr std::uint8_t kStops[11][3] = {{0x44, 0x01, 0x54}, {0x48, 0x24, 0x75}, {0x41, 0x44, 0x87},
                                                 {0x35, 0x5f, 0x8d}, {0x2a, 0x78, 0x8e}, {0x21, 0x91, 0x8c},
                                                 {0x22, 0xa8, 0x84}, {0x44, 0xbf, 0x70}, {0x7a, 0xd1, 0x51},
                                                 {0xbd, 0xdf, 0x26}, {0xfd, 0xe7, 0x25}};
  if (!std::isfinite(t)) t = 0;
  const double x = std::clamp(t, 0.0, 1.0) * 10;
  const int i = std::min(static_cast<int>(x), 9);
  const double f = x - i;
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(std::lround((1 - f) * kStops[i][c] + f * kStops[i + 1][c]));
  }
  return rgb;
}

}  // namespace plenoscene
