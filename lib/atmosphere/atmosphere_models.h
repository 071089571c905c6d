// The atmosphere models of the scene file by name ("model" of "atmosphere",
// docs/scene-format.md §7, §7b). Each model's reader file holds its entry; a new model is
// its reader and one line in atmosphereModels() (atmosphere_models.cpp).
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/json_reader.h"
#include "core/registry.h"
#include "core/spectral_grid.h"
#include "io/file_source.h"

#include <memory>

namespace plenoscene {

// Reads the whole "atmosphere" object (its "model" too; the reader finishes it), sampled on
// the grid for the sun's position; every file it names is read through `files`.
using AtmosphereReader = std::shared_ptr<const Atmosphere> (*)(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                               const Sun& sun, const FileSource& files);

// "clear_sky", "table".
const Registry<AtmosphereReader>& atmosphereModels();

}  // namespace plenoscene
