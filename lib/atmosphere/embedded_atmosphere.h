// The scene's "sun" and "atmosphere" objects made self-contained, so that the same
// atmosphere can be rebuilt later without the scene's folder (the light-field store keeps
// this; `plenoscene query` rebuilds the atmosphere from it). Every file the atmosphere
// names ("file" and "libradtran" keys: E0, tau_d, sky_radiance, path tables) is read and
// carried along as text under a file name of its own; the rebuilt atmosphere reads those
// texts from memory through the ordinary readers (atmosphere_reader.h with a MemoryFiles
// source, io/file_source.h), so it is the same model, bit for bit, and no file is written.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/spectral_grid.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace plenoscene {

// {"sun": {...}, "atmosphere": {...}, "files": {"<name>": "<text>", ...}}, with the
// atmosphere's file keys renamed to those names. `sceneFile` resolves relative paths.
nlohmann::json embedAtmosphere(const nlohmann::json& sun, const nlohmann::json& atmosphere,
                               const std::string& sceneFile);

struct RebuiltAtmosphere {
  Sun sun;
  std::shared_ptr<const Atmosphere> atmosphere;
};

// The sun and the atmosphere sampled on `grid`; InputError prefixed with `source` (e.g.
// the store's path) when the model does not read back.
RebuiltAtmosphere rebuildAtmosphere(const nlohmann::json& embedded, const SpectralGrid& grid,
                                    const std::string& source);

}  // namespace plenoscene
