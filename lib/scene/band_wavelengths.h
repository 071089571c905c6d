// The simulated wavelengths for a sensor's bands (sensor_bands.h), and the error with which
// a grid integrates them.
//
// The error is measured on reference spectra that carry the structure the simulated
// radiance has: S_m(λ) = E0(λ) τd(λ, θs) · a_m(λ, θs), the sun's beam at the ground
// (without cos θs, the same factor at every wavelength) reflected by each material m of
// the scene (a_m its directional albedo toward the sun), and the beam itself (a = 1).
// Solar lines, absorption bands and the materials' own spectra are in them. A band's
// reference wavelengths are its response's rows and every whole nanometre of its support;
// the reference integral is taken on them. The error of a grid is the largest relative
// difference of a band integral on that grid (linear between its wavelengths) from the
// reference, over the spectra.
//
// Chosen wavelengths: per band, 3, 5, 9, … of its reference wavelengths, evenly spread by
// index (both ends of its response among them); the grid is their union, and the bands
// whose error on it exceeds the tolerance get twice the intervals, until none does or they
// take every reference wavelength. A band that overlaps another may then stay above the
// tolerance: the run warns.
#pragma once

#include "core/spectral_grid.h"
#include "scene/sensor_bands.h"

#include <functional>
#include <vector>

namespace plenoscene {

// The reference spectra S_m sampled at the channels of a grid: [spectrum][channel].
using ReferenceSpectra = std::function<std::vector<std::vector<double>>(const SpectralGrid&)>;

struct BandIntegrationError {
  std::vector<double> perBand;  // largest relative error over the reference spectra
  SpectralGrid reference;       // where the reference integrals were taken
};

// The error of integrating `bands` on `grid`. Throws InputError as bandWeights does.
BandIntegrationError bandIntegrationError(const SensorBands& bands, const SpectralGrid& grid,
                                          const ReferenceSpectra& spectra);

// The chosen wavelengths (monochromatic) for a tolerance in (0, 0.5], and the error they reach.
struct ChosenWavelengths {
  SpectralGrid grid;
  BandIntegrationError error;
};
ChosenWavelengths wavelengthsForBands(const SensorBands& bands, const ReferenceSpectra& spectra, double tolerance);

// The bands (sorted by centroid, sortedByCentroid) as channels for outputs: centre at the
// response's centroid, named. Throws InputError when two bands share a centroid.
SpectralGrid bandChannels(const SensorBands& bands);

}  // namespace plenoscene
