// Reads the scene file's table atmosphere ("model": "table"); see docs/scene-format.md §7.
// Each part (E0, tau_d, sky_radiance, path) is inline JSON, a CSV file or, for tau_d and
// sky_radiance, a libRadtran uvspec output file (docs/atmosphere.md §5).
#pragma once

#include "atmosphere/sun.h"
#include "atmosphere/table_atmosphere.h"
#include "core/json_reader.h"
#include "core/spectral_grid.h"

namespace plenoscene {

std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                     const Sun& sun = Sun{});

}  // namespace plenoscene
