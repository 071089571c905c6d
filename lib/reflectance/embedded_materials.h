// The scene's "materials" object made self-contained (io/embedded_files.h), so that the
// light-field store can evaluate formula (13) with the scene's own reflectance models at
// query time: {"materials": {...}, "files": {"<name>": "<text>"}}, each material's "file"
// (a tabulated BRF) renamed to a carried text.
#pragma once

#include "core/spectral_grid.h"
#include "reflectance/material.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace plenoscene {

// `sceneFile` resolves relative paths (its folder).
nlohmann::json embedMaterials(const nlohmann::json& materials, const std::string& sceneFile);

// The materials sampled on `grid`, in the scene's order; InputError prefixed with `source`
// (e.g. the store's path) when they do not read back.
std::vector<Material> rebuildMaterials(const nlohmann::json& embedded, const SpectralGrid& grid,
                                       const std::string& source);

}  // namespace plenoscene
