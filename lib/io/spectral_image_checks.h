// What every image writer checks before it opens a file: the buffers match the stated
// size and channel count, and no radiance is NaN or infinite (an output never holds NaN).
#pragma once

#include "io/spectral_image.h"

#include <string>

namespace plenoscene {

// Throws std::invalid_argument for inconsistent sizes (a caller's bug) and NumericalError
// naming the pixel and wavelength of the first non-finite radiance; `path` is the file the
// image was going to.
void checkSpectralImage(const SpectralImage& image, const std::string& path);

}  // namespace plenoscene
