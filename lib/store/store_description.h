// What lightfield.vdb says of the run that wrote it (lightfield/lightfield_file.h): the
// scene's spectral grid, geo-reference, sun, atmosphere and materials (both carried whole,
// so that a query evaluates formulas 13 and 14 with the same models), and the basis.
#pragma once

#include "lightfield/lightfield_file.h"
#include "lightfield/lobe_basis.h"
#include "scene/scene.h"
#include "store/spectral_basis_fit.h"

namespace plenoscene {

// `settings`: what produced the store (scene file, accuracy settings), kept as given.
StoreDescription storeDescriptionOf(const Scene& scene, const LobeBasis& basis, nlohmann::json settings);

// The store's spectral basis (rank 0: none) and its residuals into `d`.
void withSpectralBasis(StoreDescription& d, const SpectralFit& fit, double tolerance);

// report.json's and inspect's account of it: rank, tolerance, residuals.
nlohmann::json spectralBasisReport(const StoreDescription& d);

}  // namespace plenoscene
