// An at-sensor image as `plenoscene query` produces it and the image writers take it:
// radiance per pixel and wavelength, which pixels saw a surface, and, for north-up grids
// on the ground (orthographic views only), the geo-reference of the pixel grid.
#pragma once

#include "core/spectral_grid.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace plenoscene {

// North-up pixel grid in world coordinates (x East, y North, metres, the store's
// origin_m already added): the centre of pixel (column, row) is at
// (left_m + (column + 0.5)·pixelWidth_m, top_m − (row + 0.5)·pixelHeight_m), GDAL's
// geo-transform (left_m, pixelWidth_m, 0, top_m, 0, −pixelHeight_m).
struct GeoReference {
  double left_m = 0;
  double top_m = 0;
  double pixelWidth_m = 0;
  double pixelHeight_m = 0;
  std::string crs;  // as the scene states it (e.g. "EPSG:32631"); empty when unknown
};

struct SpectralImage {
  int width = 0;
  int height = 0;
  SpectralGrid grid;            // the wavelengths of the channels
  std::vector<float> radiance;  // [(row · width + column) · channels + channel], W m-2 sr-1 nm-1; row 0 at the top
  std::vector<std::uint8_t>
      surfaceSeen;  // [row · width + column]: 1 where the pixel's ray (or a sub-ray) met a surface
  std::optional<GeoReference> geo;
  nlohmann::json metadata;  // camera, store and settings, copied into the files' headers

  std::size_t channels() const { return grid.size(); }
  float& at(int column, int row, std::size_t channel) {
    return radiance[(static_cast<std::size_t>(row) * width + column) * channels() + channel];
  }
  float at(int column, int row, std::size_t channel) const {
    return radiance[(static_cast<std::size_t>(row) * width + column) * channels() + channel];
  }
};

}  // namespace plenoscene
