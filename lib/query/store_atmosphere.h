// The sun and atmosphere a light-field store was simulated under, rebuilt from the store's
// `atmosphere_model` metadata (store format 2; docs/store-format.md), sampled on the
// store's wavelengths.
#pragma once

#include "atmosphere/embedded_atmosphere.h"
#include "lightfield/lightfield_store.h"

#include <string>

namespace plenoscene {

// Throws InputError naming `path` for a format-1 store, which carries no atmosphere model.
RebuiltAtmosphere atmosphereOfStore(const LightFieldStore& store, const std::string& path);

}  // namespace plenoscene
