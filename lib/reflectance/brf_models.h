// The BRF models of the scene file's materials by name ("model", docs/scene-format.md §5,
// docs/reflectance.md §3). Each model's file holds its reader (the material object's
// parameters sampled on the spectral grid); a new model is that file and one line in
// brfModels() (brf_models.cpp).
#pragma once

#include "core/json_reader.h"
#include "core/registry.h"
#include "core/spectral_grid.h"
#include "reflectance/reflectance_model.h"

#include <memory>
#include <string>

namespace plenoscene {

// Reads the model's keys of one material object (not "model"; the caller finishes the
// object); files it names resolve against `baseDirectory`.
using BrfReader = std::shared_ptr<const ReflectanceModel> (*)(const JsonReader& material, const SpectralGrid& grid,
                                                              const std::string& baseDirectory);

// "lambertian", "rpv", "ross_li", "tabulated".
const Registry<BrfReader>& brfModels();

}  // namespace plenoscene
