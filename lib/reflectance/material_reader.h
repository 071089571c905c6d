// Reads the scene file's "materials" object (docs/scene-format.md §5).
#pragma once

#include "core/json_reader.h"
#include "core/spectral_grid.h"
#include "reflectance/material.h"

#include <string>
#include <vector>

namespace plenoscene {

// Materials in the order of their names (the JSON object's order).
std::vector<Material> readMaterials(const JsonReader& materials, const SpectralGrid& grid);

// A spectrum given as a number (constant) or {"wavelengths_nm": [...], "values": [...]},
// each value in [lo, hi], sampled on the grid.
std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid,
                                 double lo, double hi);

}  // namespace plenoscene
