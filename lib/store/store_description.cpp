#include "store/store_description.h"

#include "core/units.h"
#include "irradiance/direct_irradiance.h"

namespace plenoscene {

StoreDescription storeDescriptionOf(const Scene& scene, const LobeBasis& basis, nlohmann::json settings) {
  StoreDescription d;
  d.grid = scene.grid;
  d.basis = basis.name();
  d.order = basis.order();
  d.origin_m = scene.mesh.origin_m;
  d.crs = scene.crs;
  d.sunZenith_deg = degreesFromRadians(scene.sun.zenith_rad);
  d.sunAzimuth_deg = degreesFromRadians(scene.sun.azimuth_rad);
  d.atmosphere = scene.atmosphere->description();
  if (scene.atmosphereModel) d.atmosphereModel = *scene.atmosphereModel;
  if (scene.materialsModel) d.materialsModel = *scene.materialsModel;
  d.sunBeam = sunBeamIrradiance(scene);
  d.settings = std::move(settings);
  d.halfFloats = scene.store.halfFloats;
  return d;
}

void withSpectralBasis(StoreDescription& d, const SpectralFit& fit, double tolerance) {
  d.spectral = fit.basis;
  if (fit.basis.rank == 0) return;
  d.spectralTolerance = tolerance;
  d.spectralErrorVoxels = fit.residual.at(0);
  d.spectralErrorSheets = fit.residual.at(1);
}

nlohmann::json spectralBasisReport(const StoreDescription& d) {
  if (d.spectral.rank == 0) return {{"rank", 0}, {"meaning", "one lobe per channel"}};
  const auto residual = [](const SpectralResidual& r) {
    return nlohmann::json{{"largest_relative", r.largest}, {"rms_relative", r.rms}, {"lobe_sets", r.items}};
  };
  return {{"rank", d.spectral.rank},
          {"channels", d.spectral.channels},
          {"tolerance", d.spectralTolerance},
          {"meaning", "residual |M - B B^T M|_F / |M|_F of each lobe set M (channels x coefficients)"},
          {"voxels", residual(d.spectralErrorVoxels)},
          {"sheets", residual(d.spectralErrorSheets)}};
}

}  // namespace plenoscene
