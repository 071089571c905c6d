// The writers of an at-sensor image by name (docs/image-formats.md): `plenoscene query`
// offers one option --<name> FILE per entry, with its description as the help text, and
// writes them in this order. A new writer is its file and one line in imageWriters()
// (image_writers.cpp).
#pragma once

#include "core/registry.h"
#include "io/spectral_image.h"

#include <string>

namespace plenoscene {

using ImageWriter = void (*)(const std::string& path, const SpectralImage& image);

// "exr", "envi", "geotiff", "png".
const Registry<ImageWriter>& imageWriters();

}  // namespace plenoscene
