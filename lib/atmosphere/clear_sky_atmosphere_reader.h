// Reads the scene file's built-in atmosphere ("model": "clear_sky"); docs/scene-format.md §7.
#pragma once

#include "atmosphere/clear_sky_atmosphere.h"
#include "core/json_reader.h"
#include "io/file_source.h"

namespace plenoscene {

// Keys and defaults: docs/scene-format.md §7b. The sun supplies the date and latitude
// defaults when it was given by date, time and location.
std::unique_ptr<ClearSkyAtmosphere> readClearSkyAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                           const Sun& sun);

// The "clear_sky" entry of atmosphereModels(); the model names no file.
std::shared_ptr<const Atmosphere> readClearSkyAtmosphereModel(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                              const Sun& sun, const FileSource& files);

}  // namespace plenoscene
