// A small at-sensor image for the image-writer tests: 4 × 3 pixels at three wavelengths
// (two Gaussian bands and one monochromatic channel), radiance values spread over many
// binary exponents (a subnormal included) so that a lossy or reordering writer shows,
// two pixels that saw no surface, a geo-reference with unequal pixel sides, and metadata
// holding the characters ENVI headers cannot ('{', '}', '='). Not a test file itself.
#pragma once

#include "io/spectral_image.h"

#include <cmath>
#include <limits>

namespace plenoscene::test {

inline SpectralImage makeWriterTestImage() {
  SpectralImage image;
  image.width = 4;
  image.height = 3;
  image.grid = SpectralGrid({{450, 10}, {550.5, 0}, {700, 20}});
  const std::size_t pixels = static_cast<std::size_t>(image.width * image.height);
  image.radiance.resize(pixels * image.channels());
  for (std::size_t i = 0; i < image.radiance.size(); ++i) {
    image.radiance[i] = std::ldexp(1.0f + 0.1234567f * static_cast<float>(i), static_cast<int>(i % 9) - 4);
  }
  image.radiance[5] = std::numeric_limits<float>::denorm_min();
  image.radiance[6] = 0.0f;
  image.surfaceSeen.assign(pixels, 1);
  image.surfaceSeen[0] = 0;           // column 0, row 0
  image.surfaceSeen[pixels - 1] = 0;  // column 3, row 2
  image.geo = GeoReference{500000, 4649776, 0.5, 0.25, "EPSG:32631"};
  image.metadata = {{"camera", {{"type", "orthographic"}, {"gsd_m", 0.5}, {"view", {0, 0, -1}}}},
                    {"store", "/data/run {a}=b/lightfield.vdb"}};
  return image;
}

}  // namespace plenoscene::test
