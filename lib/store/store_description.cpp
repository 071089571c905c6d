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

}  // namespace plenoscene
