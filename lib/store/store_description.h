// What lightfield.vdb says of the run that wrote it (lightfield/lightfield_file.h): the
// scene's spectral grid, geo-reference, sun, atmosphere and materials (both carried whole,
// so that a query evaluates formulas 13 and 14 with the same models), and the basis.
#pragma once

#include "lightfield/lightfield_file.h"
#include "lightfield/lobe_basis.h"
#include "scene/scene.h"

namespace plenoscene {

// `settings`: what produced the store (scene file, accuracy settings), kept as given.
StoreDescription storeDescriptionOf(const Scene& scene, const LobeBasis& basis, nlohmann::json settings);

}  // namespace plenoscene
