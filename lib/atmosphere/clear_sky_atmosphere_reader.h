// Reads the scene file's built-in atmosphere ("model": "clear_sky"); docs/scene-format.md §7.
#pragma once

#include "atmosphere/clear_sky_atmosphere.h"
#include "core/json_reader.h"

namespace plenoscene {

// Keys and defaults: docs/scene-format.md §7b. The sun supplies the date and latitude
// defaults when it was given by date, time and location.
std::unique_ptr<ClearSkyAtmosphere> readClearSkyAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                           const Sun& sun);

}  // namespace plenoscene
