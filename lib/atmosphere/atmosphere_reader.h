// Reads the scene file's "sun" and "atmosphere" objects (docs/scene-format.md §6, §7).
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/json_reader.h"
#include "core/spectral_grid.h"
#include "io/file_source.h"

#include <memory>

namespace plenoscene {

Sun readSun(const JsonReader& sun);

// The atmosphere sampled on the grid, by its "model" (atmosphere_models.h); checks that it
// covers the sun's position. Files it names resolve against the folder of the
// atmosphere's file.
std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                 const Sun& sun);

// The same with every file read through `files`.
std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid, const Sun& sun,
                                                 const FileSource& files);

}  // namespace plenoscene
