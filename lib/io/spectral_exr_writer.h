// The at-sensor image as a spectral OpenEXR following Fichet, Pacanowski & Wilkie (2021),
// "An OpenEXR Layout for Spectral Images", JCGT 10(3): one FLOAT channel per wavelength
// named S0.<wavelength>nm (comma as the decimal separator, since a dot separates layers),
// the layout's attributes spectralLayoutVersion and emissiveUnits, and plenoscene's own:
// the surface-seen mask as a channel, the units per nanometre, the channels, the metadata
// and the geo-reference (GDAL's EXR attribute names). Details in docs/image-formats.md.
#pragma once

#include "io/spectral_image.h"

#include <string>

namespace plenoscene {

// The layout's emissive channel name (Stokes component S0): 550 nm → "S0.550,000000nm".
std::string spectralExrChannelName(double wavelength_nm);

// Written through an AtomicFile. Throws InputError for a crs GDAL does not know,
// std::runtime_error naming the file when it cannot be written.
void writeSpectralExr(const std::string& path, const SpectralImage& image);

}  // namespace plenoscene
