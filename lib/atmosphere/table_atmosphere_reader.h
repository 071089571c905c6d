// Reads the scene file's table atmosphere ("model": "table"); see docs/scene-format.md.
#pragma once

#include "atmosphere/table_atmosphere.h"
#include "core/json_reader.h"
#include "core/spectral_grid.h"

namespace plenoscene {

std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid);

}  // namespace plenoscene
