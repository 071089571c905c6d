// Reads the scene file's "materials" object (docs/scene-format.md §5, docs/reflectance.md).
#pragma once

#include "core/json_reader.h"
#include "core/spectral_grid.h"
#include "io/file_source.h"
#include "reflectance/material.h"

#include <string>
#include <vector>

namespace plenoscene {

// Materials in the order of their names (the JSON object's order). Files a material
// names (the tabulated model's CSV) are read through `files`.
std::vector<Material> readMaterials(const JsonReader& materials, const SpectralGrid& grid, const FileSource& files);

// The same with files resolved against the folder of the file `materials` was read from.
std::vector<Material> readMaterials(const JsonReader& materials, const SpectralGrid& grid);

// One material object ({"model": ..., parameters}).
std::shared_ptr<const ReflectanceModel> readReflectanceModel(const JsonReader& material, const SpectralGrid& grid,
                                                             const FileSource& files);

// A spectrum given as a number (constant) or {"wavelengths_nm": [...], "values": [...]},
// each value in [lo, hi], sampled on the grid.
std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid, double lo,
                                 double hi);

// The same, optional: `fallback` on every channel when the key is absent.
std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid, double lo,
                                 double hi, double fallback);

}  // namespace plenoscene
