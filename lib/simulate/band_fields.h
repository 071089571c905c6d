// The band-integrated fields of a run with sensor bands (`sensor_bands`, scene.h): each
// spectral output but the error estimates (E_dir, E_sky, E_bkg and its parts, E_in, L_o),
// integrated over each band's relative response from the simulated wavelengths
// (scene/sensor_bands.h): X_b = Σ_c w_bc X(λ_c), in the field's own unit, one named channel
// per band (facets.ply: E_in_B04, L_o_B04_30_120).
#pragma once

#include "core/spectral_field.h"
#include "core/work_range.h"
#include "scene/scene.h"
#include "simulate/run_state.h"

#include <vector>

namespace plenoscene {

// The fields of a run that are integrated: E_dir, E_sky, E_bkg, E_bkg_sun, E_bkg_sky (when
// there is a background), E_in, L_o.
std::vector<const SpectralField*> bandIntegrableFields(const RunState& run);

// The rows of `facets` are integrated; the others stay 0.
std::vector<SpectralField> bandIntegratedFields(const SensorBandSettings& bands,
                                                const std::vector<const SpectralField*>& spectral,
                                                const WorkRange& facets);

}  // namespace plenoscene
