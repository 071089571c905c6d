// Spectral images for remote-sensing tools, written through GDAL: ENVI (.img data + .hdr
// header) or GeoTIFF, one float32 band per wavelength, geo-referenced when the image has a
// GeoReference. Formats, keys and the mask are described in docs/image-formats.md.
#pragma once

#include "io/spectral_image.h"

#include <string>

namespace plenoscene {

enum class RasterFormat { Envi, GeoTiff };

// `path` is the data file (ENVI: the header goes beside it, its extension replaced by .hdr;
// GDAL's mask beside it as <path>.msk). Files appear complete or not at all. Throws
// InputError for a crs GDAL does not know or an ENVI path ending in .hdr, std::runtime_error
// naming the file when it cannot be written.
void writeRaster(const std::string& path, const SpectralImage& image, RasterFormat format);

}  // namespace plenoscene
