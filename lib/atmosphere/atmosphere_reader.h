// Reads the scene file's "sun" and "atmosphere" objects (docs/scene-format.md §6, §7).
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/json_reader.h"
#include "core/spectral_grid.h"

#include <memory>

namespace plenoscene {

Sun readSun(const JsonReader& sun);

// The atmosphere sampled on the grid; checks that it covers the sun's position.
std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                 const Sun& sun);

}  // namespace plenoscene
