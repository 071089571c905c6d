// A sensor's spectral bands: the relative spectral response R_b(λ) of each band, read from
// CSV with the header `band,wavelength_nm,response` (one row per band and wavelength, a
// band's rows together with increasing wavelengths, responses ≥ 0 and not all 0; linear
// between rows, 0 outside them), as published for instruments such as Sentinel-2 MSI or
// Landsat 8 OLI.
//
// A band-integrated quantity is the response-weighted mean of a spectral one,
//   X_b = ∫ X(λ) R_b(λ) dλ / ∫ R_b(λ) dλ,
// in the unit of X (W m⁻² sr⁻¹ nm⁻¹ for radiance). It is integrated from the final spectral
// values at the simulated wavelengths, taken linear in between, so that absorption bands
// inside a band weigh as they do in the radiance (averaging each input over the band first
// does not: the mean of a product is not the product of the means).
#pragma once

#include "core/spectral_grid.h"

#include <string>
#include <vector>

namespace plenoscene {

struct SensorBand {
  std::string name;
  std::vector<double> wavelength_nm, response;  // the rows as read
  int firstLine = 0;                            // of the file, for messages
  // Where the response is above 0: the outermost rows next to a non-zero response.
  double lowest_nm() const;
  double highest_nm() const;
  // The response-weighted mean wavelength, nm.
  double centroid_nm() const;
};

struct SensorBands {
  std::string file;  // names the bands in messages and outputs
  std::vector<SensorBand> bands;
};

// Throws InputError naming the file and line: a wrong header, a field that is not a
// number, a negative or non-finite response or wavelength, wavelengths that do not
// increase within a band, a band's rows not together, a band without response over an
// interval (all 0, or a single row), a name that is not letters, digits, '_' and '-' or
// that reads as a wavelength label (550nm), a file without bands.
SensorBands readSensorBands(const std::string& path);
SensorBands parseSensorBands(const std::string& text, const std::string& file);

// The bands ordered by their centroid wavelength.
SensorBands sortedByCentroid(SensorBands bands);

// weights[b][c]: X_b = Σ_c weights[b][c] · X(λ_c) for X linear between the channel centres
// of `grid` (monochromatic channels). Throws InputError naming the band, its file and line
// when its response reaches outside the grid's first and last channel, or when the grid has
// band channels (their inputs are averaged over a Gaussian response already).
std::vector<std::vector<double>> bandWeights(const SensorBands& bands, const SpectralGrid& grid);

}  // namespace plenoscene
