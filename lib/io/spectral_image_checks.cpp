#include "io/spectral_image_checks.h"

#include "core/error.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace plenoscene {

void checkSpectralImage(const SpectralImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.channels() == 0) {
    throw std::invalid_argument(fmt::format("cannot write {}: the image is {} × {} pixels with {} channels", path,
                                            image.width, image.height, image.channels()));
  }
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.radiance.size() != pixels * image.channels() || image.surfaceSeen.size() != pixels) {
    throw std::invalid_argument(fmt::format(
        "cannot write {}: a {} × {} image with {} channels needs {} radiance values and {} mask values, got {} and {}",
        path, image.width, image.height, image.channels(), pixels * image.channels(), pixels, image.radiance.size(),
        image.surfaceSeen.size()));
  }
  for (std::size_t i = 0; i < image.radiance.size(); ++i) {
    if (std::isfinite(image.radiance[i])) continue;
    const std::size_t pixel = i / image.channels();
    throw NumericalError(fmt::format("cannot write {}: radiance at column {}, row {}, {} is {}", path,
                                     pixel % static_cast<std::size_t>(image.width),
                                     pixel / static_cast<std::size_t>(image.width),
                                     image.grid.label(i % image.channels()), image.radiance[i]));
  }
}

}  // namespace plenoscene
