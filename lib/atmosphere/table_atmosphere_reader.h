// Reads the scene file's table atmosphere ("model": "table"); see docs/scene-format.md §7.
// Each part (E0, tau_d, sky_radiance, path) is inline JSON, a CSV file or, for tau_d and
// sky_radiance, a libRadtran uvspec output file (docs/atmosphere.md §5).
#pragma once

#include "atmosphere/sun.h"
#include "atmosphere/table_atmosphere.h"
#include "core/json_reader.h"
#include "core/spectral_grid.h"
#include "io/file_source.h"

namespace plenoscene {

// Files the tables name resolve against the folder of the atmosphere's file.
std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                     const Sun& sun = Sun{});

// The same with every file read through `files`.
std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                     const Sun& sun, const FileSource& files);

// The "table" entry of atmosphereModels(): the table, checked to cover the sun's zenith.
std::shared_ptr<const Atmosphere> readTableAtmosphereModel(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                           const Sun& sun, const FileSource& files);

}  // namespace plenoscene
