// At-sensor radiance integrated over a sensor's bands (scene/sensor_bands.h): the final
// L_sensor of formula (14) at the query's wavelengths, linear between them, weighted by each
// band's relative response, L_b = Σ_c w_bc L(λ_c) in W m-2 sr-1 nm-1 (not the path terms
// and the surface's radiance averaged apart).
#pragma once

#include "core/spectral_grid.h"
#include "io/spectral_image.h"
#include "query/at_sensor_radiance.h"
#include "scene/sensor_bands.h"

#include <vector>

namespace plenoscene {

// The weights of `bands` (sorted by centroid) on the query's channels; throws InputError
// when a band reaches outside them (bandWeights).
std::vector<std::vector<double>> queryBandWeights(const SensorBands& bands, const SensorQuery& query);

// [ray · bands + b] from [ray · channels + c], weights [band][channel].
std::vector<float> bandIntegrated(const std::vector<float>& perChannel, std::size_t rays,
                                  const std::vector<std::vector<double>>& weights);

// The image over the bands (sorted by centroid, one named channel each at its centroid), with
// the bands in its metadata. Throws InputError when a band reaches outside the image's
// wavelengths (bandWeights).
SpectralImage bandImage(const SpectralImage& image, const SensorBands& bands);

}  // namespace plenoscene
