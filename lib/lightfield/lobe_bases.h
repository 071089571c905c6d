// The lobe bases of the light-field store by name (the scene's output.store.basis,
// docs/scene-format.md §11; the store's `basis` metadata, docs/store-format.md). A new
// basis is its file and one line in lobeBases() (lobe_bases.cpp).
#pragma once

#include "core/registry.h"
#include "lightfield/lobe_basis.h"

#include <memory>

namespace plenoscene {

// The basis of the given order (SH degree, HEALPix N_side); InputError for an order it
// does not have.
using LobeBasisFactory = std::unique_ptr<LobeBasis> (*)(int order);

// "sh", "healpix".
const Registry<LobeBasisFactory>& lobeBases();

}  // namespace plenoscene
