// The BRF models of the scene file's materials by name ("model", docs/scene-format.md §5,
// docs/reflectance.md §3). Each model's file holds its reader (the material object's
// parameters sampled on the spectral grid); a new model is that file and one line in
// brfModels() (brf_models.cpp).
#pragma once

#include "core/json_reader.h"
#include "core/registry.h"
#include "core/spectral_grid.h"
#include "io/file_source.h"
#include "reflectance/reflectance_model.h"

#include <memory>
#include <string>

namespace plenoscene {

// Reads the model's keys of one material object (not "model"; the caller finishes the
// object); files it names are read through `files` (from disk beside the scene file, or
// the texts a light-field store carries).
using BrfReader = std::shared_ptr<const ReflectanceModel> (*)(const JsonReader& material, const SpectralGrid& grid,
                                                              const FileSource& files);

// "lambertian", "rpv", "ross_li", "tabulated".
const Registry<BrfReader>& brfModels();

}  // namespace plenoscene
